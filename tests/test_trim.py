"""Trim of the nonlinear model (phugoid.nonlinear.trim).

Validation is against equilibrium physics named in each test: in steady
straight flight lift plus the thrust's normal component balances the weight
component W cos(gamma), and the thrust along the path balances drag plus
W sin(gamma) (Stengel, Stengel (2014a), "Flight conditions for steady, level
flight"); in a steady level coordinated turn tan(phi) = V psi_dot / g and the
load factor is 1 / cos(phi) (Etkin & Reid, *Dynamics of Flight*, 3rd ed.,
section 6.? "steady turn"; also Stevens & Lewis 2nd ed. section 3.6).
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import phugoid
from phugoid.nonlinear.tables import Table1D
from phugoid.errors import ModelError, TrimError
from phugoid.nonlinear.model import nonlinear_model
from phugoid.nonlinear.grid import trim_batch, trim_grid
from phugoid.nonlinear.trim import trim
from phugoid.nonlinear.trim_point import TrimPoint, reference_point

DEG = math.pi / 180


@pytest.fixture(scope="module")
def ac747():
    return phugoid.load_aircraft("boeing747")


@pytest.fixture(scope="module")
def m747(ac747):
    return nonlinear_model(ac747, "cruise_high")


@pytest.fixture(scope="module")
def mxv():
    return nonlinear_model(phugoid.load_aircraft("xv5a"), "m06_sl")


def _forces(model, pt):
    rho, a = model.air(pt.h)
    ctl = dict(zip(model.inputs, pt.u))
    return model.longitudinal_forces(pt.V, pt.alpha, pt.q, ctl, rho, a)


@pytest.mark.parametrize("cond", ["approach", "cruise_low", "cruise_high"])
def test_level_trim_balances_weight_and_drag(ac747, cond):
    """L + T sin(alpha + i) = W and T cos(alpha + i) = D in level flight (Stengel (2014a)), to 1e-9."""
    model = nonlinear_model(ac747, cond)
    pt = trim(model)
    assert isinstance(pt, TrimPoint) and pt.converged and pt.kind == "level"
    assert np.max(np.abs(pt.residual)) < 1e-8
    T, D, L, M, *_ = _forces(model, pt)
    W = model.mass * model.g
    i = model.thrust.incidence
    assert (L + T * math.sin(pt.alpha + i)) / W == pytest.approx(1.0, abs=1e-9)
    assert T * math.cos(pt.alpha + i) == pytest.approx(D, rel=1e-9)
    assert abs(M) < 1e-6 * W * model.aero.c
    assert pt.theta == pytest.approx(pt.alpha)
    assert pt.n_z == pytest.approx(1.0, abs=1e-9)
    # trim angle of attack close to the file's (the file's C_L1 differs from W/(qbar S) by < 1 %)
    assert abs(pt.alpha - ac747.condition(cond).alpha0) < 0.2 * DEG


def test_climb_needs_extra_thrust_w_sin_gamma(m747):
    """Steady climb: T cos(alpha + i) - D = W sin(gamma), L + T sin(alpha + i) = W cos(gamma) (Stengel (2014a))."""
    for gdeg in (3.0, -3.0):
        pt = trim(m747, gamma=gdeg * DEG, max_throttle=math.inf)
        assert pt.kind == "climb" and pt.converged
        T, D, L, *_ = _forces(m747, pt)
        W = m747.mass * m747.g
        i = m747.thrust.incidence
        assert T * math.cos(pt.alpha + i) - D == pytest.approx(W * math.sin(gdeg * DEG), rel=1e-8)
        assert L + T * math.sin(pt.alpha + i) == pytest.approx(W * math.cos(gdeg * DEG), rel=1e-9)
        assert pt.theta == pytest.approx(pt.alpha + gdeg * DEG)


def test_reference_condition_is_a_trim_point(mxv):
    """With the build-up about the file condition, trim returns the file's alpha with controls at 0
    and throttle 1 (the XV-5A file's C_L1 is W/(qbar S), so it is an exact equilibrium)."""
    ac = phugoid.load_aircraft("xv5a")
    pt = trim(mxv)
    assert pt.alpha == pytest.approx(ac.condition("m06_sl").alpha0, abs=1e-10)
    assert pt.elevator == pytest.approx(0.0, abs=1e-10)
    assert pt.throttle == pytest.approx(1.0, abs=1e-10)
    ref = reference_point(mxv)
    assert ref.kind == "reference" and np.max(np.abs(ref.residual)) < 1e-12


def test_coordinated_turn_bank_and_load_factor(mxv):
    """Level coordinated turn: tan(phi) = V psi_dot / g and n = 1/cos(phi) (Etkin & Reid; 0.5 %),
    ball centred (zero side force), body rates from the turn rate (Stevens & Lewis 3.6)."""
    for rate in (3.0, -5.0):
        pt = trim(mxv, turn_rate=rate * DEG, max_throttle=math.inf)
        assert pt.kind == "turn" and pt.converged
        assert math.tan(pt.phi) == pytest.approx(pt.V * rate * DEG / mxv.g, rel=5e-3)
        assert pt.n_z == pytest.approx(1.0 / math.cos(pt.phi), rel=5e-3)
        x = pt.state("full")
        assert abs(mxv.side_force(x, pt.u)) < 1e-6 * mxv.mass * mxv.g
        assert pt.r == pytest.approx(rate * DEG * math.cos(pt.phi) * math.cos(pt.theta), rel=1e-12)
        # the turn is steady: the 12-state derivative has only the heading and position rates left
        xd = mxv.f_full(x, pt.u)
        np.testing.assert_allclose(xd[[0, 1, 2, 6, 7, 8, 9, 10]], 0.0, atol=1e-8)
        assert xd[11] == pytest.approx(rate * DEG, rel=1e-9)
        assert np.sign(pt.phi) == np.sign(rate)


def test_turn_with_zero_sideslip(mxv):
    pt = trim(mxv, turn_rate=3 * DEG, coordination="sideslip", max_throttle=math.inf)
    assert pt.converged and abs(pt.beta) < 1e-9


def test_descent_beyond_idle_raises_trim_error(m747):
    """A 10 deg descent would need negative thrust: TrimError names the residual and the throttle limit."""
    with pytest.raises(TrimError) as exc:
        trim(m747, gamma=-10 * DEG)
    err = exc.value
    msg = str(err)
    assert "did not converge" in msg and "residual" in msg and "V_dot" in msg and "throttle" in msg
    assert "\n" not in msg
    assert isinstance(err.point, TrimPoint) and not err.point.converged
    assert err.residual.shape == (3,) and np.max(np.abs(err.residual)) > 1e-3
    assert err.point.throttle == pytest.approx(0.0, abs=1e-6)


def test_too_slow_raises_trim_error_with_closest_point(m747):
    with pytest.raises(TrimError, match="closest point alpha") as exc:
        trim(m747, V=90.0)
    assert exc.value.point.alpha == pytest.approx(40 * DEG)


def test_trim_without_pitch_control_cannot_balance_moment(m747):
    """Trimming with throttle only (no elevator) off the reference speed leaves a pitching moment."""
    with pytest.raises(TrimError, match="q_dot"):
        trim(m747, V=240.0, controls=("throttle",))


def test_model_errors(ac747):
    with pytest.raises(ModelError, match="state matrix directly"):
        trim(phugoid.load_aircraft("bizjet"))
    lon_only = replace(ac747.condition("cruise_high"), name="lon_only", axes_available=("longitudinal",))
    with pytest.raises(ModelError, match="lateral-directional"):
        trim(ac747.with_condition(lon_only), "lon_only", turn_rate=3 * DEG)
    with pytest.raises(ModelError, match="not inputs"):
        trim(ac747, "cruise_high", controls=("canard",))


def test_grid_sequential_matches_batch_and_cold_starts(m747):
    """Neighbour-started sequential trims, the vectorised batch and cold single trims agree (1e-7)."""
    V = np.array([240.0, 255.0, 270.0, 285.0])
    h = np.array([11000.0, 12192.0, 13000.0])
    seq = trim_grid(m747, V=V, h=h, max_throttle=math.inf)
    bat = trim_grid(m747, V=V, h=h, method="batch", max_throttle=math.inf)
    assert seq.converged.all() and bat.converged.all()
    np.testing.assert_allclose(seq.alpha, bat.alpha, atol=1e-8)
    np.testing.assert_allclose(seq.elevator, bat.elevator, atol=1e-8)
    np.testing.assert_allclose(seq.throttle, bat.throttle, rtol=1e-7)
    cold = trim(m747, V=V[2], h=h[1], max_throttle=math.inf)
    assert seq.alpha[1, 2] == pytest.approx(cold.alpha, abs=1e-9)
    # a neighbour start needs no more evaluations than a cold start, summed over the grid
    cold_total = sum(trim(m747, V=v, h=hh, max_throttle=math.inf).iterations for hh in h for v in V)
    assert seq.iterations.sum() <= cold_total
    assert seq.alpha.shape == (3, 4) and len(seq.points) == 12


def test_batch_flags_unconverged_points(m747):
    res = trim_batch(m747, np.array([265.0, 90.0]), np.array([12192.0, 12192.0]))
    assert res["converged"].tolist() == [True, False]


def test_tables_and_callables_reproduce_the_build_up(ac747, m747):
    """A C_L(alpha) table equal to the linear build-up, and a C_m callable equal to a shift of C_m,ref,
    give the same trims as the equivalent build-up (consistency of the three ways to describe C_L, C_m)."""
    ae = m747.aero
    al = np.linspace(-5, 15, 41) * DEG
    tab = Table1D(al, ae.ref["CL"] + ae.derivs["CL"]["alpha"] * (al - ae.alpha_ref))
    mt = nonlinear_model(ac747, "cruise_high", tables={"CL": tab})
    p0, p1 = trim(m747, V=250.0), trim(mt, V=250.0)
    assert p1.alpha == pytest.approx(p0.alpha, abs=1e-10) and p1.elevator == pytest.approx(p0.elevator, abs=1e-10)
    mc = nonlinear_model(ac747, "cruise_high", callables={"Cm": lambda s: 0.01})
    shifted = replace(m747, aero=replace(ae, ref={**dict(ae.ref), "Cm": ae.ref["Cm"] + 0.01}))
    pc, ps = trim(mc), trim(shifted)
    assert pc.elevator == pytest.approx(ps.elevator, abs=1e-10)
    assert pc.elevator > p0.elevator + 0.005        # a nose-up moment needs more trailing-edge-down elevator


def test_reference_zero_uses_cl0(ac747):
    """reference='zero' expands about alpha = 0 with C_L0 = 0.29 (Gehlot et al. (2019)): trim still converges."""
    m = nonlinear_model(ac747, "cruise_high", reference="zero")
    assert m.aero.ref["CL"] == 0.29 and m.aero.alpha_ref == 0.0
    pt = trim(m, max_throttle=math.inf)
    assert pt.converged and abs(pt.elevator) > 0.01     # C_m0 + C_m_alpha alpha0 != 0 needs elevator


def test_validity_warning(m747):
    pt = trim(m747, V=200.0)
    assert pt.converged and any("outside the range" in w for w in pt.warnings)


def test_trim_point_to_dict_and_repr(m747):
    pt = trim(m747)
    d = pt.to_dict()
    assert d["converged"] and d["control_units"]["elevator"] == "deg" and "V_dot" in d["residual_g"]
    assert "converged" in repr(pt)
    with pytest.raises(ModelError, match="unknown form"):
        pt.state("polar")


def test_cli_trim(run_cli):
    code, out, err = run_cli("trim", "boeing747", "-c", "cruise_high", "--gamma-deg", "3", "--max-throttle", "2")
    assert code == 0, err
    assert "climb trim, converged" in out and "alpha" in out and "elevator" in out and "residual" in out
    code, out, err = run_cli("trim", "xv5a", "-c", "m06_sl", "--turn-rate-degps", "3", "--format", "json",
                             "--max-throttle", "2")
    assert code == 0 and '"kind": "turn"' in out
    code, out, err = run_cli("trim", "boeing747", "-c", "cruise_high", "--gamma-deg", "-10")
    assert code == 2 and "did not converge" in err and "Traceback" not in err
    code, out, err = run_cli("trim", "bizjet")
    assert code == 2 and "state matrix" in err


# --- issue 10: implausible thrust law, throttle limit, requests that are not flight conditions -------

def test_implausible_thrust_law_warns_once_in_one_line():
    """The 747 cruise-high C_Tx_u = -0.95 (Gehlot et al. (2019), Tables 3.2-3.4, kept as printed; the data
    file's notes call it a likely factor-10 slip) gives n_V = C_Tx_u / C_Tx1 + 2 = -19.1, i.e. T ~ V^-19:
    building the model warns (|n_V| > 2), naming the file, condition and key; a plausible law (approach,
    n_V = -0.1) and an exponent given explicitly do not warn."""
    import warnings

    ac = phugoid.load_aircraft("boeing747")
    with pytest.warns(UserWarning, match=r"cruise_high.*key 'CTx_u'.*V\^-19\.1") as rec:
        phugoid.nonlinear_model(ac, "cruise_high")
    msgs = [str(w.message) for w in rec if "CTx_u" in str(w.message)]
    assert len(msgs) == 1 and "\n" not in msgs[0] and "boeing747.toml" in msgs[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        phugoid.nonlinear_model(ac, "approach")
        phugoid.nonlinear_model(ac, "cruise_high", velocity_exponent=0.0)


def test_cli_prints_the_thrust_law_warning_as_one_stderr_line(run_cli):
    code, out, err = run_cli("trim", "boeing747", "-c", "cruise_high")
    assert code == 0, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("phugoid: warning: ") and "V^-19.1" in lines[0]
    code, out, err = run_cli("trim", "boeing747", "-c", "approach")
    assert code == 0 and err == ""


def test_trim_above_max_throttle_fails_with_the_throttle_needed(m747):
    """Issue 10: a 3 deg climb of the 747 at cruise-high needs 1.60 times the file condition's thrust (and
    45 deg 8.9 times); with max_throttle = 1 (the default) and on_max_throttle="raise" trim fails, one line
    saying the throttle needed and the limit, and the closest point is the solved trim."""
    with pytest.raises(TrimError) as exc:
        trim(m747, gamma=3 * DEG, on_max_throttle="raise")
    msg = str(exc.value)
    assert "\n" not in msg and "climb trim" in msg and "needs throttle 1.602" in msg and "max_throttle 1" in msg
    assert "boeing747.toml" in msg and "cruise_high" in msg
    assert exc.value.point.converged and exc.value.point.throttle == pytest.approx(1.60153, rel=1e-5)
    with pytest.raises(TrimError, match=r"needs throttle 8\.859"):
        trim(m747, gamma=45 * DEG, on_max_throttle="raise")
    pt = trim(m747, gamma=3 * DEG, max_throttle=2.0)
    assert pt.converged and pt.warnings == () and pt.max_throttle == 2.0 and not pt.over_max_throttle


def test_trim_above_max_throttle_warns_by_default(m747):
    pt = trim(m747, gamma=3 * DEG)
    assert pt.converged and pt.over_max_throttle
    assert any("above max_throttle 1" in w and "1.602" in w for w in pt.warnings)
    with pytest.raises(ModelError, match="on_max_throttle"):
        trim(m747, on_max_throttle="ignore")


def test_throttle_limit_allows_the_rounding_of_the_file_data(ac747):
    """The 747 approach file condition itself needs throttle 1.006 (its C_L1 is 0.6 % short of W/(qbar S)):
    within the 1 % allowed for the rounding of the file's trim coefficients, so it trims by default."""
    pt = trim(nonlinear_model(ac747, "approach"))
    assert pt.converged and 1.0 < pt.throttle < 1.01 and not pt.over_max_throttle and pt.warnings == ()


def test_grid_and_batch_apply_the_throttle_limit(m747):
    """T ~ V^-19 at cruise-high: above about 1.01 V_ref the level trim needs more than throttle 1.
    Both grid methods leave those points untrimmed; trim_batch flags them."""
    V = np.array([255.0, 265.0, 275.0])
    seq = trim_grid(m747, V=V, h=[12192.0], on_max_throttle="raise")
    bat = trim_grid(m747, V=V, h=[12192.0], method="batch", on_max_throttle="raise")
    assert seq.converged.tolist() == [[True, True, False]] == bat.converged.tolist()
    assert np.isnan(seq.throttle[0, 2]) and np.isnan(bat.throttle[0, 2])
    res = trim_batch(m747, V, np.full(3, 12192.0))
    assert res["converged"].all() and res["over_max_throttle"].tolist() == [False, False, True]
    with pytest.raises(TrimError, match="max_throttle"):
        trim_grid(m747, V=V, h=[12192.0], method="batch", on_error="raise", on_max_throttle="raise")
    assert trim_grid(m747, V=V, h=[12192.0]).converged.all()      # by default: trimmed, with a warning


def test_a_descent_is_called_a_descent(m747):
    with pytest.raises(TrimError) as exc:
        trim(m747, gamma=-10 * DEG)
    msg = str(exc.value)
    assert "descent trim" in msg and "climb" not in msg and "lowest throttle" in msg


@pytest.mark.parametrize("kwargs, key", [
    ({"gamma": math.nan}, "gamma"), ({"gamma": math.inf}, "gamma"), ({"gamma": 100 * DEG}, "gamma"),
    ({"turn_rate": math.nan}, "turn_rate"), ({"V": 1e-300}, "V"), ({"V": 0.0}, "V"), ({"V": 1e308}, "V"),
    ({"h": math.nan}, "h"), ({"h": 1e6}, "h"), ({"max_throttle": math.nan}, "max_throttle"),
])
def test_requests_that_are_not_flight_conditions_are_refused(m747, kwargs, key):
    """Issue 10: these raised ValueError or ZeroDivisionError; now one-line DataErrors naming the argument."""
    with pytest.raises(phugoid.DataError) as exc:
        trim(m747, **kwargs)
    msg = str(exc.value)
    assert f"key '{key}'" in msg and "\n" not in msg and "cruise_high" in msg


def test_trim_overflow_is_a_trim_error(m747):
    """A speed whose forces overflow (T ~ V^-19 at 1e-100 m/s) fails as a TrimError, not OverflowError."""
    with pytest.raises(TrimError, match="cannot be evaluated"):
        trim(m747, V=1e-100)
    with pytest.raises(TrimError, match="bank of 8"):
        trim(m747, turn_rate=100 * DEG)


@pytest.mark.parametrize("argv, option", [
    (("--gamma-deg", "nan"), "--gamma-deg"), (("--gamma-deg", "inf"), "--gamma-deg"),
    (("--turn-rate-degps", "nan"), "--turn-rate-degps"), (("--speed", "1e-300"), "--speed"),
    (("--altitude", "nan"), "--altitude"), (("--max-throttle", "nan"), "--max-throttle"),
])
def test_cli_trim_refuses_bad_numbers_naming_the_option(run_cli, argv, option):
    code, out, err = run_cli("trim", "xv5a", "-c", "m06_sl", *argv)
    errors = [ln for ln in err.splitlines() if "error" in ln]
    assert code == 2 and len(errors) == 1 and option in errors[0] and "Traceback" not in err


def test_cli_trim_max_throttle(run_cli):
    code, out, err = run_cli("trim", "boeing747", "-c", "cruise_high", "--gamma-deg", "3", "--max-throttle-strict")
    assert code == 2 and "needs throttle 1.602" in err and "--max-throttle" in err
    code, out, err = run_cli("trim", "boeing747", "-c", "cruise_high", "--gamma-deg", "3")
    assert code == 0
    line = next(ln for ln in out.splitlines() if ln.split()[:1] == ["throttle"])
    assert "1.60153" in line and "above --max-throttle 1" in line
    code, out, err = run_cli("trim", "boeing747", "-c", "cruise_high", "--gamma-deg", "-3")
    assert code == 0 and "descent trim, converged" in out
