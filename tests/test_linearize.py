"""Linearisation of the nonlinear model (phugoid.nonlinear.linearize).

Acceptance (issue 5): linearising the nonlinear model built from an aircraft
file gives the same modes, within 0.5 %, as ``phugoid.longitudinal_model``
(and ``lateral_model``) built directly from the same derivatives:
Boeing 747, all three conditions (Gehlot et al. (2019) Tables 3.2-3.4 as in the
built-in file) and the XV-5A, all four conditions (GE (1964) Tables 3.3,
3.4, 3.6 as in the built-in file).  The 747 file's trim coefficients are not
exactly an equilibrium (its C_L1 differs from W/(qbar S) by up to 0.8 %), so
its trimmed model sits slightly off the file's point; the XV-5A's are, and
agree to rounding.  Analytic (Stengel Stengel (2012) term-by-term formulas) and
numerical (central differences, seeds 001/004) Jacobians must agree.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import phugoid
from phugoid.nonlinear.tables import Table1D, Table2D
from phugoid.errors import ModelError
from phugoid.nonlinear.linearize import Jacobians, central_difference, linearize, linearize_batch, step_sizes
from phugoid.nonlinear.model import nonlinear_model
from phugoid.nonlinear.trim import trim
from phugoid.nonlinear.trim_point import reference_point

DEG = math.pi / 180
AC747 = phugoid.load_aircraft("boeing747")
XV5A = phugoid.load_aircraft("xv5a")


def _mode_errors(table_a, table_b, names):
    out = []
    for n in names:
        a, b = table_a[n], table_b[n]
        out += [abs(a.wn - b.wn) / b.wn, abs(a.zeta - b.zeta) / abs(b.zeta)]
    return max(out)


@pytest.mark.parametrize("cond", ["approach", "cruise_low", "cruise_high"])
@pytest.mark.parametrize("form", ["hybrid", "body", "full"])
def test_747_modes_match_direct_linear_model(cond, form):
    """Gehlot et al. (2019) 747 data, acceptance: at the file's condition (where its derivatives are given) the
    nonlinear model's Jacobian gives short-period and phugoid omega_n and zeta within 0.5 % of
    longitudinal_model from the same derivatives (observed <= 0.11 %)."""
    pt = reference_point(nonlinear_model(AC747, cond))
    J = linearize(pt, form=form)
    lin = J.longitudinal() if form == "full" else J.linear_model()
    got = phugoid.find_modes(lin)
    ref = phugoid.find_modes(phugoid.longitudinal_model(AC747, cond))
    assert _mode_errors(got, ref, ("short_period", "phugoid")) < 5e-3


@pytest.mark.parametrize("cond", ["approach", "cruise_low", "cruise_high"])
def test_747_trimmed_modes_close_to_direct_linear_model(cond):
    """Gehlot et al. (2019) 747 data at the trim of the nonlinear model: eigenvalues within 0.5 % (observed <= 0.29 %),
    short period within 0.5 %, phugoid omega_n within 0.5 % and zeta within 2 % (observed 1.6 % at
    approach).  The file's C_L1 = 1.76 is 0.45 % short of W/(qbar S) = 1.768, so the true equilibrium
    sits 0.08 deg higher in alpha with 0.6 % more thrust, and the lightly damped phugoid (zeta 0.036)
    feels the changed C_D1 and dT/dV."""
    pt = trim(nonlinear_model(AC747, cond))
    lin = linearize(pt).linear_model()
    ref_model = phugoid.longitudinal_model(AC747, cond)
    eg, er = np.sort_complex(lin.eigenvalues()), np.sort_complex(ref_model.eigenvalues())
    assert np.max(np.abs(eg - er) / np.abs(er)) < 5e-3
    got, ref = phugoid.find_modes(lin), phugoid.find_modes(ref_model)
    assert _mode_errors(got, ref, ("short_period",)) < 5e-3
    assert abs(got["phugoid"].wn / ref["phugoid"].wn - 1) < 5e-3
    assert abs(got["phugoid"].zeta / ref["phugoid"].zeta - 1) < 2e-2


@pytest.mark.parametrize("cond", ["m06_sl", "m08_sl", "m06_20k", "m08_20k"])
def test_xv5a_longitudinal_and_lateral_modes_match(cond):
    """GE (1964) XV-5A data: eigenvalues within 0.5 % (observed ~1e-11) of longitudinal_model and
    lateral_model; the lateral block comes from the 12-state model with I_xz."""
    pt = trim(nonlinear_model(XV5A, cond))
    J = linearize(pt, form="full")
    for got, ref in ((J.longitudinal(), phugoid.longitudinal_model(XV5A, cond)),
                     (J.lateral(), phugoid.lateral_model(XV5A, cond, form="fifth"))):
        eg = np.sort_complex(got.eigenvalues())
        er = np.sort_complex(ref.eigenvalues())
        nz = np.abs(er) > 1e-9
        assert np.max(np.abs(eg[nz] - er[nz]) / np.abs(er[nz])) < 5e-3
        assert np.max(np.abs(eg[nz] - er[nz]) / np.abs(er[nz])) < 1e-7      # tighter: exact equivalence
    lat = phugoid.find_modes(J.lateral())
    assert {m.name for m in lat.modes} >= {"dutch_roll", "roll", "spiral"}


@pytest.mark.parametrize("cond", ["approach", "cruise_low", "cruise_high"])
def test_747_lateral_modes_match_at_file_condition(cond):
    """747 lateral data of the built-in file (Roskam via public transcriptions, unvalidated per the
    file's notes): at the file's condition the 12-state model's lateral eigenvalues equal lateral_model's
    within 0.5 % (observed 1e-11); at the nonlinear trim, 0.08 deg off the file's alpha, within 2 %."""
    m = nonlinear_model(AC747, cond)
    if not m.lateral:
        pytest.skip("the 747 file has no lateral data")
    er = np.sort_complex(phugoid.lateral_model(AC747, cond, form="fifth").eigenvalues())
    nz = np.abs(er) > 1e-9
    for pt, tol in ((reference_point(m), 5e-3), (trim(m), 2e-2)):
        eg = np.sort_complex(linearize(pt, form="full").lateral().eigenvalues())
        assert np.max(np.abs(eg[nz] - er[nz]) / np.abs(er[nz])) < tol


def _points():
    yield "747 cruise_high", trim(nonlinear_model(AC747, "cruise_high"))
    # (linearisation points, not throttle limits: max_throttle=inf where the trim needs more than the file's thrust)
    yield "747 approach climb 3 deg", trim(nonlinear_model(AC747, "approach"), gamma=3 * DEG,
                                           max_throttle=math.inf)
    yield "747 cruise_low 230 m/s 5 km", trim(nonlinear_model(AC747, "cruise_low"), V=230.0, h=5000.0,
                                              max_throttle=math.inf)
    yield "xv5a m08_20k", trim(nonlinear_model(XV5A, "m08_20k"))
    al = np.linspace(-6, 14, 21) * DEG
    tables = {"CL": Table1D(al, 0.52 + 5.5 * (al - 0.0419) - 2.0 * (al - 0.0419) ** 2),
              "CD": Table1D(np.linspace(-0.5, 1.5, 21), 0.02 + 0.045 * np.linspace(-0.5, 1.5, 21) ** 2),
              "Cm": Table2D(al, np.linspace(-0.3, 0.3, 7),
                            -1.6 * (al[:, None] - 0.0419) - 1.2 * np.linspace(-0.3, 0.3, 7)[None, :]
                            - 3.0 * (al[:, None] - 0.0419) ** 2)}
    yield "747 with tables", trim(nonlinear_model(AC747, "cruise_high", tables=tables), V=250.0)
    yield "747 with a callable", trim(nonlinear_model(AC747, "cruise_high",
                                                      callables={"Cm": lambda s: -0.3 * (s.alpha - 0.04) ** 2}))


@pytest.mark.parametrize("label,pt", list(_points()))
def test_analytic_and_numerical_jacobians_agree(label, pt):
    """Stengel's formulas (Stengel (2012)) vs central differences: F, G, L agree to 1e-6 of each matrix's scale."""
    Ja = linearize(pt, form="hybrid", method="analytical")
    Jn = linearize(pt, form="hybrid", method="numerical")
    for A, B in ((Ja.F, Jn.F), (Ja.G, Jn.G), (Ja.L, Jn.L)):
        scale = np.abs(B).max(axis=0, keepdims=True) + 1e-12
        assert np.max(np.abs(A - B) / scale) < 1e-6, label
    ea, en = np.sort_complex(Ja.eigenvalues()), np.sort_complex(Jn.eigenvalues())
    assert np.max(np.abs(ea - en) / np.abs(en)) < 1e-6


def test_hybrid_structure_of_stengel_matrix():
    """Stengel (2012): with no alpha_dot derivatives, row 4 = (0, 0, 1, 0) - row 2 and df1/dgamma = -g cos(gamma)."""
    m = nonlinear_model(XV5A, "m06_sl")
    ae = m.aero
    derivs = {k: dict(v) for k, v in ae.derivs.items()}
    derivs["CL"]["alphadot"] = derivs["Cm"]["alphadot"] = 0.0
    from dataclasses import replace
    m0 = replace(m, aero=replace(ae, derivs=derivs))
    F = linearize(trim(m0, gamma=2 * DEG, max_throttle=math.inf), method="analytical").F
    np.testing.assert_allclose(F[3], np.array([0, 0, 1, 0]) - F[1], atol=1e-15)
    assert F[0, 1] == pytest.approx(-m.g * math.cos(2 * DEG))
    assert F[1, 1] == pytest.approx(m.g * math.sin(2 * DEG) / m.V_ref, rel=1e-6)


def test_body_form_wind_columns_are_minus_velocity_columns():
    """Body axes: the aerodynamic forces see the air-relative velocity, so a wind along the trim
    velocity, body components (cos a, sin a), gives L = -(F[:, u] cos a + F[:, w] sin a) in the u_dot,
    w_dot, q_dot rows at a level trim, and a normal wind (-sin a, cos a) likewise
    (Stengel (2012): df/dV_wind = -df/dV); to 1e-6."""
    pt = trim(nonlinear_model(AC747, "cruise_low"))
    J = linearize(pt, form="body")
    ca, sa = math.cos(pt.alpha), math.sin(pt.alpha)
    np.testing.assert_allclose(J.L[:3, 0], -(J.F[:3, 0] * ca + J.F[:3, 1] * sa), rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(J.L[:3, 1], -(-J.F[:3, 0] * sa + J.F[:3, 1] * ca), rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(J.L[3], 0.0, atol=1e-15)


def test_central_difference_step_rule_on_known_function():
    """d/dx of f = (x0^2 x1, sin x1, exp(x0/3)) by the eps^(1/3) rule: error ~eps^(2/3) (1e-9 relative);
    much larger steps are truncation-limited and much smaller ones rounding-limited."""
    def f(Z):
        return np.stack([Z[:, 0] ** 2 * Z[:, 1], np.sin(Z[:, 1]), np.exp(Z[:, 0] / 3)], axis=1)

    z = np.array([1.7, 0.7])
    exact = np.array([[2 * 1.7 * 0.7, 1.7 ** 2], [0.0, math.cos(0.7)], [math.exp(1.7 / 3) / 3, 0.0]])
    J = central_difference(f, z, step_sizes(z, [1.0, 1.0]))
    err = np.max(np.abs(J - exact) / (np.abs(exact) + 1e-3))
    assert err < 1e-8
    big = central_difference(f, z, step_sizes(z, [1.0, 1.0], rel=1e-1))
    tiny = central_difference(f, z, step_sizes(z, [1.0, 1.0], rel=1e-13))
    assert np.max(np.abs(big - exact) / (np.abs(exact) + 1e-3)) > 10 * err
    assert np.max(np.abs(tiny - exact) / (np.abs(exact) + 1e-3)) > 10 * err


def test_batch_linearisation_matches_single():
    m = nonlinear_model(AC747, "cruise_high")
    pts = [trim(m, V=v, h=h, max_throttle=math.inf) for v, h in ((250.0, 11500.0), (270.0, 12192.0))]
    X = np.array([p.state("hybrid") for p in pts])
    U = np.array([p.input_vector("hybrid") for p in pts])
    F, G = linearize_batch(m, X, U, h=np.array([p.h for p in pts]))
    for k, p in enumerate(pts):
        J = linearize(p)
        np.testing.assert_allclose(F[k], J.F, rtol=1e-7, atol=1e-12)
        np.testing.assert_allclose(G[k], J.G, rtol=1e-7, atol=1e-12)


def test_six_state_form_has_density_gradient():
    """With altitude a state, the linearisation gains dV_dot/dh and dgamma_dot/dh from the atmosphere:
    nonzero where the 4th-order model has none (Stengel's flat-earth 6th-order set)."""
    pt = trim(nonlinear_model(AC747, "cruise_high"))
    J = linearize(pt, form="hybrid6")
    assert J.states == ("V", "gamma", "q", "alpha", "x", "h")
    assert J.F[1, 5] < 0 and abs(J.F[0, 5]) > 0        # less lift higher up
    assert J.F[5, 1] == pytest.approx(pt.V, rel=1e-6)  # h_dot = V sin(gamma)


def test_jacobians_object_and_errors():
    pt = trim(nonlinear_model(AC747, "cruise_high"))
    J = linearize(pt)
    assert isinstance(J, Jacobians)
    assert J.states == ("V", "gamma", "q", "alpha") and J.inputs == ("elevator", "stabilizer", "throttle")
    assert J.disturbances == ("u_wind", "w_wind")
    lm = J.linear_model(with_disturbances=True)
    assert lm.inputs[-2:] == ("u_wind", "w_wind")
    assert "F =" in repr(J) and J.to_dict()["form"] == "hybrid"
    with pytest.raises(ModelError, match="hybrid"):
        linearize(pt, form="body", method="analytical")
    with pytest.raises(ModelError, match="no lateral"):
        J.lateral()
    with pytest.raises(ModelError, match="TrimPoint"):
        linearize("cruise_high")


def test_cli_linearize(run_cli):
    code, out, err = run_cli("linearize", "boeing747", "-c", "cruise_high", "--method", "analytical")
    assert code == 0, err
    assert "F = df/dx" in out and "G = df/du" in out and "gamma_dot" in out and "elevator" in out
    code, out, err = run_cli("linearize", "xv5a", "-c", "m06_sl", "--form", "full", "--format", "json")
    assert code == 0 and '"eigenvalues"' in out
    code, out, err = run_cli("linearize", "xv5a", "-c", "m06_sl", "--form", "full", "--method", "analytical")
    assert code == 2 and "hybrid" in err
