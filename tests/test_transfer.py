"""Tests of phugoid.linear.transfer and phugoid.core.cramer.

Validation sources:
* python-control 0.10 ``ss2tf`` (independent implementation): every numerator and
  denominator coefficient within 1e-8 of the largest coefficient of the polynomial.
* Gehlot et al. (2019) section 2.1: the closed-form Cramer's-rule coefficients (typo-free)
  against the state-space numerators, 1e-10 relative; its Appendix A script's typos
  reproduced with ``script_typos=True`` give Table 4.1 (short period 1.3201 rad/s,
  0.3555; phugoid 0.0333 rad/s, 0.9625) to the printed digits with theta1 = alpha1.
* Stengel (2012): bizjet G matrix (throttle column [4.6645, 0, 0, 0] m/s^2 per unit) for
  Stengel's "steady-state response to a 10 % thrust increase"; the answer follows
  analytically from the printed F and G: dV = 0, dgamma = 0.1 * 4.6645 / 9.8067 rad.
"""
from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
import pytest

import phugoid
from phugoid.core import cramer as CC
from phugoid.errors import ModelError
from phugoid.linear.steady import steady_state
from phugoid.linear.transfer import (condition_characteristic_equation, condition_model, condition_transfer_function,
                                     cramer_transfer_functions, output_names, output_row, transfer_function,
                                     transfer_functions, with_wind_inputs)

control = pytest.importorskip("control")


@pytest.fixture(scope="module")
def b747():
    return phugoid.load_aircraft("boeing747")


def _right_align(a, n):
    out = np.zeros(n)
    out[n - len(a):] = a
    return out


CASES = [("boeing747", "approach", "longitudinal"), ("boeing747", "cruise_high", "longitudinal"),
         ("bizjet", "cruise", "longitudinal"), ("xv5a", "m08_20k", "longitudinal"),
         ("xv5a", "m06_sl", "lateral")]


@pytest.mark.parametrize("acname,cname,axes", CASES)
def test_against_python_control(acname, cname, axes):
    """Every output/input pair (controls and wind) against control.ss2tf, 1e-8 of the largest coefficient."""
    m = condition_model(phugoid.load_aircraft(acname), cname, axes)
    tfs = transfer_functions(m)
    assert len(tfs) == len(output_names(m)) * len(m.inputs)
    for tf in tfs:
        c, d, _ = output_row(m, tf.output)
        j = m.input_index(tf.input)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            g = control.ss2tf(m.A, m.B[:, [j]], c[None, :], d[None, [j]])
        num = np.atleast_1d(np.asarray(g.num[0][0], float))
        den = np.asarray(g.den[0][0], float)
        num, den = num / den[0], den / den[0]
        n = max(len(num), len(tf.numerator))
        a, b = _right_align(tf.numerator, n), _right_align(num, n)
        scale = max(np.max(np.abs(a)), 1e-300)
        assert np.max(np.abs(a - b)) <= 1e-8 * scale, (tf.output, tf.input)
        np.testing.assert_allclose(tf.denominator, den, rtol=0, atol=1e-8 * np.max(np.abs(den)))


@pytest.mark.parametrize("cname", ["approach", "cruise_low", "cruise_high"])
@pytest.mark.parametrize("inp", ["elevator", "stabilizer"])
def test_cramer_closed_form_matches_state_space(b747, cname, inp):
    """Gehlot et al. (2019)'s Cramer coefficients (typos corrected) = state-space numerators times A1, 1e-10 rel."""
    cond = b747.condition(cname)
    for c in (cond, dataclasses.replace(cond, gamma0=0.1)):  # also with g sin(theta1) terms active
        ac = b747.with_condition(c)
        cr = cramer_transfer_functions(ac, c, input=inp)
        A1 = cr["den"][0]
        ce = condition_characteristic_equation(ac, c)
        np.testing.assert_allclose(cr["den"] / A1, ce.coefficients, rtol=1e-10, atol=1e-14)
        np.testing.assert_allclose(ce.cramer_quartic, cr["den"], rtol=1e-12)
        for out in ("u", "alpha", "theta"):
            tf = condition_transfer_function(ac, c, output=out, input=inp)
            ref = cr[out] / A1
            n = max(len(ref), len(tf.numerator))
            np.testing.assert_allclose(_right_align(tf.numerator, n), _right_align(ref, n),
                                       rtol=1e-10, atol=1e-12 * np.max(np.abs(ref)))


def test_cramer_with_x_delta_and_thrust_terms():
    """Identity with every term non-zero (X_d, X_Tu, M_Tu, M_Talpha, theta1): closed form = determinant
    of the 3x3 Laplace matrix evaluated at test points s."""
    rng = np.random.default_rng(3)
    p = dict(Xu=-0.02, XTu=-0.01, Xalpha=5.0, Zu=-0.1, Zalpha=-300.0, Zalphadot=-3.0, Zq=-4.0, Mu=1e-4,
             MTu=2e-4, Malpha=-2.0, MTalpha=0.1, Malphadot=-0.3, Mq=-0.6, V=150.0, g=9.81, theta1=0.2,
             X_d=0.7, Z_d=-20.0, M_d=-3.0)
    co = CC.longitudinal_coefficients(**p)
    X, Mu, Ma = p["Xu"] + p["XTu"], p["Mu"] + p["MTu"], p["Malpha"] + p["MTalpha"]
    sn, cs = math.sin(p["theta1"]), math.cos(p["theta1"])
    for s in rng.normal(size=4) + 1j * rng.normal(size=4):
        M = np.array([[s - X, -p["Xalpha"], p["g"] * cs],
                      [-p["Zu"], s * (p["V"] - p["Zalphadot"]) - p["Zalpha"], -(p["Zq"] + p["V"]) * s + p["g"] * sn],
                      [-Mu, -(p["Malphadot"] * s + Ma), s * s - p["Mq"] * s]])
        rhs = np.array([p["X_d"], p["Z_d"], p["M_d"]])
        assert np.polyval(co["den"], s) == pytest.approx(np.linalg.det(M), rel=1e-10)
        for k, name in enumerate(("u", "alpha", "theta")):
            Mk = M.copy()
            Mk[:, k] = rhs
            assert np.polyval(co[name], s) == pytest.approx(np.linalg.det(Mk), rel=1e-10)


def test_script_typos_reproduce_table_4_1(b747):
    """Gehlot et al. (2019) Table 4.1 = roots of the script's characteristic equation (Cl typo, theta1 = alpha1)."""
    c = b747.condition("cruise_high")
    den = cramer_transfer_functions(b747, c, script_typos=True, theta1=c.alpha0)["den"]
    r = [x for x in np.roots(den) if x.imag > 0]
    sp, ph = max(r, key=abs), min(r, key=abs)
    assert round(abs(sp), 4) == 1.3201 and round(-sp.real / abs(sp), 4) == 0.3555
    assert round(abs(ph), 4) == 0.0333 and round(-ph.real / abs(ph), 4) == 0.9625
    good = cramer_transfer_functions(b747, c, script_typos=False, theta1=c.alpha0)["den"]
    # only C1 differs
    np.testing.assert_allclose(np.delete(den, 2), np.delete(good, 2), rtol=1e-14)
    assert den[2] != pytest.approx(good[2], rel=1e-4)


def test_script_typo_terms():
    """Each reproduced typo changes exactly its coefficient (module notes of phugoid.core.cramer)."""
    p = dict(Xu=-0.02, XTu=-0.01, Xalpha=5.0, Zu=-0.1, Zalpha=-300.0, Zalphadot=-3.0, Zq=-4.0, Mu=1e-4,
             Malpha=-2.0, Malphadot=-0.3, Mq=-0.6, V=150.0, g=9.81, theta1=0.2, X_d=0.7, Z_d=-20.0, M_d=-3.0)
    a = CC.longitudinal_coefficients(**p)
    b = CC.longitudinal_coefficients(**p, script_typos=True)
    changed = {k: [i for i in range(len(a[k])) if not np.isclose(a[k][i], b[k][i], rtol=1e-14)] for k in a}
    assert changed == {"den": [2], "u": [1], "alpha": [3], "theta": [1]}


def test_numerator_structure(b747):
    """u/elevator has no s^3 term (X_de = 0 for the 747: exact zero); q = s theta; n_z = (V0/g) s gamma."""
    m = condition_model(b747, "cruise_high", "longitudinal")
    u = transfer_function(m, output="u", input="elevator")
    assert len(u.numerator) == 3
    th = transfer_function(m, output="theta", input="elevator")
    q = transfer_function(m, output="q", input="elevator")
    np.testing.assert_allclose(q.numerator, np.append(th.numerator, 0.0), rtol=1e-12, atol=1e-15)
    assert q.dc_gain == 0.0
    ga = transfer_function(m, output="gamma", input="elevator")
    nz = transfer_function(m, output="n_z", input="elevator")
    n = len(nz.numerator)
    np.testing.assert_allclose(nz.numerator, _right_align(np.append(ga.numerator, 0.0) * m.V0 / m.g, n),
                               rtol=1e-9, atol=1e-12)
    assert nz.units["output"] == "g" and nz.relative_degree == 0


def test_gains_and_evaluation(b747):
    """gain = leading coefficient ratio; dc_gain = -c A^-1 b; G(jw) = c (jwI - A)^-1 b."""
    m = condition_model(b747, "cruise_low", "longitudinal")
    for out in ("u", "alpha", "theta", "gamma"):
        tf = transfer_function(m, output=out, input="elevator")
        c, d, _ = output_row(m, out)
        b = m.B[:, m.input_index("elevator")]
        assert tf.dc_gain == pytest.approx(float(-c @ np.linalg.solve(m.A, b)), rel=1e-9)
        for w in (0.01, 0.3, 5.0):
            ref = c @ np.linalg.solve(1j * w * np.eye(4) - m.A, b)
            assert tf(1j * w) == pytest.approx(ref, rel=1e-9)
        assert tf.gain == pytest.approx(tf.numerator[0] / tf.denominator[0], rel=1e-15)
        zp = tf.gain * np.prod(1j * 0.3 - tf.zeros) / np.prod(1j * 0.3 - tf.poles)
        assert zp == pytest.approx(tf(0.3j), rel=1e-8)  # factored form
        d_ = tf.to_dict()
        assert set(d_) >= {"output", "input", "numerator", "denominator", "zeros", "poles", "gain", "dc_gain",
                           "units"}


def test_wind_steady_state_physics(b747):
    """Quasi-steady wind: in the steady state the aircraft drifts with the air, so the inertial u follows
    wind_V, alpha follows wind_alpha, and gamma = -wind_alpha (analytic, exact for this model)."""
    m = condition_model(b747, "cruise_high", "longitudinal")
    assert transfer_function(m, output="u", input="wind_V").dc_gain == pytest.approx(1.0, rel=1e-9)
    assert transfer_function(m, output="alpha", input="wind_alpha").dc_gain == pytest.approx(1.0, rel=1e-9)
    assert transfer_function(m, output="gamma", input="wind_alpha").dc_gain == pytest.approx(-1.0, rel=1e-9)
    assert abs(transfer_function(m, output="theta", input="wind_alpha").dc_gain) < 1e-9
    lat = condition_model(phugoid.load_aircraft("xv5a"), "m06_sl", "lateral")
    assert transfer_function(lat, output="beta", input="wind_beta").dc_gain == pytest.approx(1.0, rel=1e-9)


def test_wind_columns_in_other_forms(b747):
    """Wind inputs are form-independent: hybrid and napolitano forms give the same transfer function."""
    nap = phugoid.longitudinal_model(b747, "cruise_high", form="napolitano")
    hyb = phugoid.longitudinal_model(b747, "cruise_high", form="hybrid")
    stab = phugoid.longitudinal_model(b747, "cruise_high", form="stability")
    for out in ("u", "alpha", "gamma"):
        a = transfer_function(nap, output=out, input="wind_alpha")
        for m in (hyb, stab):
            b = transfer_function(m, output=out, input="wind_alpha")
            np.testing.assert_allclose(a.numerator, b.numerator, rtol=1e-9, atol=1e-13)
    with pytest.raises(ModelError, match="stability-axis"):
        with_wind_inputs(phugoid.longitudinal_model(b747, "cruise_high", form="body"))


def test_stengel_thrust_example():
    """Stengel (2012) bizjet, 10 % thrust increase (delta_T = 0.1): airspeed unchanged, flight path +0.0476 rad,
    in the 4th-order model and in the 2x2 phugoid approximation alike."""
    biz = phugoid.load_aircraft("bizjet")
    full = steady_state(phugoid.longitudinal_model(biz, "cruise", form="hybrid"), {"throttle": 0.1})
    ph = steady_state(phugoid.longitudinal_model(biz, "cruise", form="hybrid").submodel(["V", "gamma"]),
                      {"throttle": 0.1})
    for r in (full, ph):
        assert abs(r.outputs["V"]) < 1e-12
        assert r.outputs["gamma"] == pytest.approx(0.1 * 4.6645 / 9.8067, rel=1e-12)
    assert abs(full.outputs["alpha"]) < 1e-12 and abs(full.outputs["q"]) < 1e-12
    assert full.outputs["theta"] == pytest.approx(full.outputs["gamma"], rel=1e-12)
    assert set(full.to_dict()) == {"inputs", "outputs", "units"}


def test_errors(b747):
    m = condition_model(b747, "cruise_high", "longitudinal")
    with pytest.raises(ModelError, match="unknown output 'foo'"):
        transfer_function(m, output="foo", input="elevator")
    with pytest.raises(ModelError, match="unknown input 'rudder'"):
        transfer_function(m, output="alpha", input="rudder")
    with pytest.raises(ModelError, match="other axes"):
        transfer_function(m, output="beta", input="elevator")
    with pytest.raises(ModelError, match="other axes"):
        transfer_function(m, output="alpha", input="wind_beta")
    with pytest.raises(ModelError, match="needs the airspeed"):
        condition_transfer_function(phugoid.load_aircraft("bizjet"), "cruise", output="n_z", input="elevator")
    with pytest.raises(ModelError, match="no stability-axis derivatives"):
        cramer_transfer_functions(phugoid.load_aircraft("bizjet"), "cruise")
    with pytest.raises(ModelError, match="unknown input"):
        cramer_transfer_functions(b747, "cruise_high", input="throttle")
    six = phugoid.longitudinal_model(b747, "cruise_high", form="sixth")
    assert math.isinf(transfer_function(six, output="h", input="elevator").dc_gain)
    with pytest.raises(ModelError, match="origin"):
        steady_state(six, {"elevator": 0.01})


def test_characteristic_equation_cramer_quartic_scaling(b747):
    """The study's quartic A1 = V - Z_alphadot [m/s] (Gehlot et al. (2019) section 2.1)."""
    from phugoid.linear.approx import napolitano_derivatives
    nd = napolitano_derivatives(b747, "cruise_high")
    ce = condition_characteristic_equation(b747, "cruise_high")
    assert ce.cramer_quartic[0] == pytest.approx(nd["V"] - nd["Zalphadot"], rel=1e-14)
    assert ce.coefficients[0] == 1.0
    assert ce.routh().stable
    d = ce.to_dict()
    assert set(d["cramer_quartic"]) == set("ABCDE")
