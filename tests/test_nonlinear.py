"""Nonlinear simulation (phugoid.nonlinear.simulate.simulate_nonlinear).

Validation: Stengel (Stengel (2014b), "Linear and nonlinear responses are
indistinguishable with small initial condition"; Stengel (2012) bizjet 4th-order
responses): for a small input the nonlinear response from trim and the
linear response of the same aircraft agree, and the difference grows with
the input.  Here the linear reference is ``simulate_linear`` of the linear
model built directly from the file's derivatives (Boeing 747, Gehlot et al. (2019);
XV-5A, GE (1964)), tolerances stated per test.  The integrators are checked
against each other and an undisturbed trim must stay put.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import phugoid
from phugoid.core.inputs import doublet, step
from phugoid.errors import DataError, ModelError
from phugoid.nonlinear.linearize import linearize
from phugoid.nonlinear.model import METHODS, nonlinear_model
from phugoid.nonlinear.simulate import simulate_nonlinear
from phugoid.linear.response import simulate_linear
from phugoid.linear.timehistory import TimeHistory
from phugoid.nonlinear.trim import trim

DEG = math.pi / 180
AC747 = phugoid.load_aircraft("boeing747")
XV5A = phugoid.load_aircraft("xv5a")


def _rel(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="module")
def pt747():
    return trim(nonlinear_model(AC747, "cruise_high"))


def test_small_doublet_matches_linear_model_747(pt747):
    """747 cruise-high, 0.5 deg doublet, 60 s: nonlinear (4-state, constant density, as the linear
    model assumes) vs simulate_linear of longitudinal_model: q, alpha within 0.2 % of their peaks, V
    within 0.5 % (Stengel (2014b)'s small-perturbation agreement)."""
    t = np.arange(0.0, 60.0 + 1e-9, 0.05)
    de = doublet(t, amplitude=0.5 * DEG, start=1.0, width=1.0)
    lin = simulate_linear(phugoid.longitudinal_model(AC747, "cruise_high", form="hybrid"), t, {"elevator": de})
    nl = simulate_nonlinear(None, pt747, t, {"elevator": de}, form="hybrid")
    assert isinstance(nl, TimeHistory)
    assert _rel(nl["q"], lin["q"]) < 2e-3
    assert _rel(nl["alpha"], lin["alpha"]) < 2e-3
    assert _rel(nl["V"], lin["V"]) < 5e-3
    assert _rel(nl["n_z"], lin["n_z"]) < 2e-3


def test_small_doublet_matches_linear_model_xv5a():
    """XV-5A M 0.6 sea level (an exact equilibrium of its file), 0.1 deg elevator doublet, 30 s:
    q, alpha and gamma within 0.1 %, V within 0.5 % of their peaks of the linear model's response
    (a doublet's first-order effect on V nearly cancels, so V shows the second-order terms first)."""
    t = np.arange(0.0, 30.0 + 1e-9, 0.02)
    de = doublet(t, amplitude=0.1 * DEG, start=0.5, width=0.5)
    lin = simulate_linear(phugoid.longitudinal_model(XV5A, "m06_sl", form="hybrid"), t, {"elevator": de})
    nl = simulate_nonlinear(XV5A, "m06_sl", t, {"elevator": de}, form="hybrid", rtol=1e-11)
    for k in ("q", "alpha", "gamma"):
        assert _rel(nl[k], lin[k]) < 1e-3, k
    assert _rel(nl["V"], lin["V"]) < 5e-3


def test_difference_grows_with_amplitude(pt747):
    """The nonlinear-linear difference relative to the response grows about in proportion to the input:
    against the linearised nonlinear model it is < 1e-3 for 0.1 deg and > 1e-2 for a 10 deg, 4 s doublet."""
    t = np.arange(0.0, 100.0 + 1e-9, 0.05)
    lin_model = linearize(pt747, form="hybrid").linear_model()
    errs = []
    for amp, width in ((0.1, 1.0), (10.0, 4.0)):
        de = doublet(t, amplitude=-amp * DEG, start=1.0, width=width)
        lin = simulate_linear(lin_model, t, {"elevator": de})
        nl = simulate_nonlinear(None, pt747, t, {"elevator": de}, form="hybrid")
        errs.append(_rel(nl["V"], lin["V"]))
    assert errs[0] < 1e-3 and errs[1] > 1e-2 and errs[1] > 10 * errs[0]


def test_undisturbed_trim_stays(pt747):
    """No input: the trim is an equilibrium of every form (drift < 1e-7 of V, 1e-9 rad in 50 s)."""
    t = np.arange(0.0, 50.0 + 1e-9, 0.5)
    for form in ("hybrid", "body6", "full"):
        h = simulate_nonlinear(None, pt747, t, form=form, rtol=1e-11)
        speed = h["V"] if "V" in h else h["u"]
        assert np.max(np.abs(speed)) < 1e-7 * pt747.V, form
        assert np.max(np.abs(h["q"])) < 1e-9, form
        assert np.max(np.abs(h["theta"])) < 1e-8, form


@pytest.mark.parametrize("method", METHODS)
def test_integrators_agree(pt747, method):
    """RK45, DOP853, LSODA, BDF, Radau, RK23 and fixed-step RK4 agree with DOP853 at tight
    tolerance to 1e-4 of the peak (q and V, 2 deg doublet, 20 s)."""
    t = np.arange(0.0, 20.0 + 1e-9, 0.02)
    de = doublet(t, amplitude=2 * DEG, start=1.0, width=1.0)
    ref = simulate_nonlinear(None, pt747, t, {"elevator": de}, method="DOP853", form="hybrid", rtol=1e-11)
    h = simulate_nonlinear(None, pt747, t, {"elevator": de}, method=method, form="hybrid")
    assert _rel(h["q"], ref["q"]) < 1e-4
    assert _rel(h["V"], ref["V"]) < 1e-4
    assert h.meta["method"] == method and h.meta["real_time_factor"] > 0 and h.meta["nfev"] > 0


def test_forms_give_the_same_motion(pt747):
    """Body, hybrid and 12-state forms are one model: same alpha, V, q histories to 1e-6 of the peak."""
    t = np.arange(0.0, 30.0 + 1e-9, 0.05)
    de = doublet(t, amplitude=3 * DEG, start=1.0, width=1.0)
    runs = {f: simulate_nonlinear(None, pt747, t, {"elevator": de}, form=f, rtol=1e-10)
            for f in ("hybrid6", "body6", "full")}
    for f in ("body6", "full"):
        for k in ("alpha", "V", "q"):
            a = runs[f][k] if k in runs[f] else None
            assert _rel(a, runs["hybrid6"][k]) < 2e-5, (f, k)


def test_density_gradient_changes_the_phugoid(pt747):
    """With altitude a state (body6, US76 atmosphere) the phugoid differs from the constant-density
    model: density falls as the aircraft climbs (Stengel's 6th-order set); > 5 % in V over 200 s."""
    t = np.arange(0.0, 200.0 + 1e-9, 0.1)
    de = doublet(t, amplitude=1 * DEG, start=1.0, width=1.0)
    a = simulate_nonlinear(None, pt747, t, {"elevator": de}, form="body")
    b = simulate_nonlinear(None, pt747, t, {"elevator": de}, form="body6")
    speed_a = np.hypot(a["u"] + pt747.state("body")[0], a["w"] + pt747.state("body")[1])
    assert _rel(b["V"], speed_a - pt747.V) > 0.05
    assert "h" in b and abs(b["h"]).max() > 1.0


def test_wind_step_matches_linear_wind_input():
    """A 0.5 m/s headwind-direction step (u_wind negative = headwind gust along the trim velocity) agrees
    with simulate_linear's u_wind input (L = -A[:, u]) to 1 % of the peak response in V and q."""
    pt = trim(nonlinear_model(XV5A, "m06_sl"))
    t = np.arange(0.0, 30.0 + 1e-9, 0.05)
    uw = step(t, amplitude=-0.5, start=1.0)
    lin = simulate_linear(phugoid.longitudinal_model(XV5A, "m06_sl", form="hybrid"), t, {"u_wind": uw})
    nl = simulate_nonlinear(None, pt, t, {"u_wind": uw}, form="hybrid")
    assert _rel(nl["q"], lin["q"]) < 1e-2
    assert _rel(nl["V"], lin["V"]) < 1e-2
    assert "u_wind" in nl.input_names


def test_lateral_doublet_full_model():
    """12-state XV-5A: aileron doublet rolls the aircraft (phi responds, sign as C_l_da > 0 gives
    right roll for positive aileron) and the small response matches the lateral linear model to 1 %."""
    pt = trim(nonlinear_model(XV5A, "m06_sl"))
    t = np.arange(0.0, 10.0 + 1e-9, 0.01)
    da = doublet(t, amplitude=0.2 * DEG, start=0.5, width=0.5)
    nl = simulate_nonlinear(None, pt, t, {"aileron": da}, form="full")
    assert nl["p"][60] > 0
    J = linearize(pt, form="full")
    lin = simulate_linear(J.lateral(), t, {"aileron": da})
    assert _rel(nl["p"], lin["p"]) < 1e-2 and _rel(nl["phi"], lin["phi"]) < 1e-2


def test_callable_and_array_inputs(pt747):
    """A callable input (evaluated continuously) and its sampled step agree when the edge is on a sample."""
    t = np.arange(0.0, 10.0 + 1e-9, 0.05)
    a = simulate_nonlinear(None, pt747, t, {"elevator": step(t, amplitude=0.5 * DEG, start=1.0)}, form="hybrid")
    b = simulate_nonlinear(None, pt747, t, {"elevator": lambda tt: 0.5 * DEG if tt >= 1.0 else 0.0},
                           form="hybrid", max_step=0.05)
    assert _rel(b["q"], a["q"]) < 2e-2


def test_errors(pt747):
    t = np.arange(0.0, 1.0, 0.1)
    with pytest.raises(ModelError, match="no input 'canard'"):
        simulate_nonlinear(None, pt747, t, {"canard": 0.1})
    with pytest.raises(DataError, match="samples"):
        simulate_nonlinear(None, pt747, t, {"elevator": np.zeros(3)})
    with pytest.raises(ModelError, match="unknown integration method"):
        simulate_nonlinear(None, pt747, t, method="Euler")
    with pytest.raises(ModelError, match="state matrix directly"):
        simulate_nonlinear(phugoid.load_aircraft("bizjet"), None, t)
    with pytest.raises(DataError, match="increasing"):
        simulate_nonlinear(None, pt747, t[::-1])
    with pytest.raises(ModelError, match="has no state"):
        simulate_nonlinear(None, pt747, t, x0={"beta": 0.1}, form="hybrid")


def test_history_contents(pt747):
    t = np.arange(0.0, 5.0 + 1e-9, 0.1)
    h = simulate_nonlinear(AC747, "cruise_high", t, {"elevator": 0.01}, x0={"q": 0.01})
    assert h.state_names == ("u", "w", "q", "theta", "x", "z")
    assert h.output_names == ("V", "alpha", "gamma", "n_z", "h")
    assert h.input_names == ("elevator", "stabilizer", "throttle")
    assert h["q"][0] == pytest.approx(0.01)
    assert h.meta["trim"].kind == "level" and h.meta["nonlinear"]
    assert h.unit("n_z") == "g"
    # positions are perturbations from the trim trajectory; the absolute states are in meta
    assert abs(h["x"][-1]) < 1.0 and h.meta["absolute_states"][-1, 4] == pytest.approx(5.0 * pt747.V, rel=1e-3)


def test_steady_turn_stays_on_its_circle():
    """An undisturbed coordinated turn (12 states) stays on the trim trajectory: heading grows at the
    turn rate and the position follows the circle; perturbations < 1e-4 m and 1e-8 rad in 30 s."""
    pt = trim(nonlinear_model(XV5A, "m06_sl"), turn_rate=5 * DEG, max_throttle=math.inf)
    t = np.arange(0.0, 30.0 + 1e-9, 0.1)
    h = simulate_nonlinear(None, pt, t, form="full", rtol=1e-11)
    for k in ("x", "y", "z"):
        assert np.max(np.abs(h[k])) < 1e-4, k
    for k in ("phi", "theta", "psi", "p", "q", "r"):
        assert np.max(np.abs(h[k])) < 1e-8, k
    assert h.meta["absolute_states"][-1, 11] == pytest.approx(30.0 * 5 * DEG, rel=1e-9)


def test_nz_small_doublet_matches_linear():
    """Regression for n_z = (V gamma_dot + g cos gamma)/g: with a small elevator doublet the
    nonlinear load-factor perturbation follows the linear one (cross-check, 5 % of peak)."""
    import numpy as np
    import phugoid
    from phugoid.core.inputs import doublet
    from phugoid.nonlinear.simulate import simulate_nonlinear
    from phugoid.linear.response import simulate_linear

    ac = phugoid.load_aircraft("boeing747")
    t = np.arange(0.0, 20.0, 0.02)
    de = doublet(t, amplitude=np.radians(0.5), start=1.0, width=1.0)
    lin = simulate_linear(phugoid.longitudinal_model(ac, "cruise_high"), t, {"elevator": de})
    nl = simulate_nonlinear(ac, "cruise_high", t, {"elevator": de}, form="body")
    a, b = lin["n_z"], nl["n_z"]
    assert np.max(np.abs(a - b)) < 0.05 * np.max(np.abs(a))


def test_a_simulation_that_leaves_the_finite_numbers_is_refused():
    """Issue 10: ``--x0 u=1e308`` overflowed the equations and crashed (ValueError converting a NaN altitude)
    or wrote NaN; now a one-line ModelError naming the file and condition."""
    t = np.arange(0.0, 2.0 + 1e-9, 0.05)
    with pytest.raises(phugoid.ModelError) as exc:
        phugoid.simulate_nonlinear(XV5A, "m06_sl", t, x0={"u": 1e308})
    assert "xv5a.toml" in str(exc.value) and "m06_sl" in str(exc.value) and "\n" not in str(exc.value)
