"""The compiled nonlinear model (phugoid.nonlinear.compiled, phugoid.core.flight_rhs / flight_loops).

The compiled right-hand side is a transcription of the Python one (NonlinearModel.f and
phugoid.core.eom), so the references here are the Python right-hand side itself
(``backend="numpy"``) and, for the atmosphere, ``phugoid.core.atmosphere``; tolerances are stated
per test (rounding: 1e-12 and below for one evaluation, 1e-10 over a simulation, as issue 12
asks).  RK4's convergence is checked against its order: the error against an adaptive RK45 run
at rtol 1e-11 falls about 2^4 = 16 times per halving of the step (Press et al., *Numerical
Recipes*, 3rd ed., section 17.1).
"""
from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

import phugoid
from phugoid.core import flight_rhs as K
from phugoid.core.atmosphere import atmosphere
from phugoid.errors import ModelError, TrimError
from phugoid.nonlinear.compiled import FORM_CODES, pack, resolve
from phugoid.nonlinear.model import FORMS, nonlinear_model
from phugoid.nonlinear.tables import Table1D, Table2D

pytest.importorskip("numba")

DEG = math.pi / 180
AC747 = phugoid.load_aircraft("boeing747")
XV5A = phugoid.load_aircraft("xv5a")


@pytest.fixture(scope="module")
def m747():
    return nonlinear_model(AC747, "cruise_high")


@pytest.fixture(scope="module")
def pt747(m747):
    return phugoid.trim(m747)


def _tables_model():
    al = np.linspace(-5, 15, 41) * DEG
    tables = {"CL": Table1D(al, 0.52 + 5.5 * (al - 0.0419) - 2.0 * (al - 0.0419) ** 2),
              "CD": Table1D(np.linspace(-0.5, 1.5, 21), 0.02 + 0.045 * np.linspace(-0.5, 1.5, 21) ** 2),
              "Cm": Table2D(al, np.linspace(-0.3, 0.3, 7),
                            -1.6 * (al[:, None] - 0.0419) - 1.2 * np.linspace(-0.3, 0.3, 7)[None, :]
                            - 0.3 * (al[:, None] - 0.0419) ** 2)}
    return nonlinear_model(AC747, "cruise_high", tables=tables)


MODELS = {
    "747 cruise_high": lambda: nonlinear_model(AC747, "cruise_high"),
    "747 approach, zero reference, density exponent": lambda: nonlinear_model(
        AC747, "approach", reference="zero", density_exponent=0.7),
    "747 tables": _tables_model,
    "xv5a": lambda: nonlinear_model(XV5A, "m06_sl"),
}


def _compiled_f(model, form, x, u, w, h):
    P, tab = pack(model)
    kern = resolve(model, "numba")[0]
    out, aux = np.empty(len(FORMS[form])), np.empty(K.NAUX)
    nw = 3 if form == "full" else 2
    st = kern["rhs"](P, tab, FORM_CODES[form], np.asarray(x, float), np.asarray(u, float),
                     np.zeros(nw) if w is None else np.asarray(w, float), w is not None, h is None,
                     0.0 if h is None else h, out, aux)
    assert st == 0
    return out, aux


@pytest.mark.parametrize("label", list(MODELS))
@pytest.mark.parametrize("form", list(FORMS))
def test_compiled_right_hand_side_equals_python(label, form):
    """Every form, still air and wind, at the reference air and another altitude, random states
    around the trim: the compiled derivative equals NonlinearModel.f to 1e-12 of its size."""
    model = MODELS[label]()
    pt = phugoid.trim(model, max_throttle=math.inf)
    rng = np.random.default_rng(12)
    x0, u0 = pt.state(form), pt.input_vector(form)
    worst = 0.0
    for k in range(30):
        x = x0.copy()
        scale = np.where(np.abs(x0) > 10.0, 0.03 * np.abs(x0), 0.05)
        x += rng.normal(size=x.size) * scale
        if form == "full":
            x[[1, 6, 8, 9, 11]] += rng.normal(size=5) * [3.0, 0.05, 0.05, 0.3, 1.0]
        u = u0 + rng.normal(size=u0.size) * 0.03
        w = None if k % 2 == 0 else rng.normal(size=3 if form == "full" else 2) * 5.0
        h = None if (k % 3 == 0 or form not in ("body", "hybrid")) else model.h_ref + rng.uniform(-2000, 2000)
        ref = model.f(form, x, u, w, h=h)
        got, _ = _compiled_f(model, form, x, u, w, h)
        worst = max(worst, float(np.max(np.abs(got - ref)) / np.max(np.abs(ref))))
    assert worst < 1e-12


def test_compiled_atmosphere_is_the_model_table_and_the_standard(m747):
    """The kernel's density (from its qbar S) is NonlinearModel.air to 1e-14, and the model's table
    is the 1976 standard atmosphere of phugoid.core.atmosphere to its linear interpolation on 25 m
    (relative error below (25 m / 6 km)^2 / 8 ~ 2e-6; 1e-5 here)."""
    rng = np.random.default_rng(3)
    pt = phugoid.trim(m747)
    x0, u0 = pt.state("hybrid6"), pt.input_vector("hybrid6")
    for h in rng.uniform(m747.atm_h[0] + 1, m747.atm_h[-1] - 1, 40):
        x = x0.copy()
        x[5] = h
        _, aux = _compiled_f(m747, "hybrid6", x, u0, None, None)
        rho = 2.0 * aux[7] / (x[0] ** 2 * m747.aero.S)
        rho_py, _ = m747.air(float(h))
        assert rho == pytest.approx(rho_py, rel=1e-14)
        std = float(atmosphere(float(h), model="us1976", backend="builtin").rho)
        std0 = float(atmosphere(m747.h_ref, model="us1976", backend="builtin").rho)
        assert rho / m747.rho_ref == pytest.approx(std / std0, rel=1e-5)


@pytest.mark.parametrize("form", ["full", "body6", "hybrid", "hybrid6", "body"])
@pytest.mark.parametrize("method", ["RK4", "RK45"])
@pytest.mark.parametrize("gamma", [0.0, 3 * DEG])
def test_compiled_simulation_equals_python(m747, form, method, gamma):
    """A doublet and a wind step, 20 s, level and climbing: compiled and Python right-hand sides
    give the same states and outputs to 1e-10 relative (issue 12)."""
    pt747 = phugoid.trim(m747, gamma=gamma, max_throttle=math.inf)
    t = np.arange(0, 20.0001, 1 / 40)
    inputs = {"elevator": np.where((t > 1) & (t < 3), 1 * DEG, 0.0), "u_wind": np.where(t > 5, 3.0, 0.0)}
    a = phugoid.simulate_nonlinear(None, pt747, t, inputs, method=method, form=form, backend="numba")
    b = phugoid.simulate_nonlinear(None, pt747, t, inputs, method=method, form=form, backend="numpy")
    assert a.meta["backend"] == "numba" and b.meta["backend"] == "numpy"
    xa, xb = a.meta["absolute_states"], b.meta["absolute_states"]
    assert np.max(np.abs(xa - xb) / (np.max(np.abs(xb), axis=0) + 1e-300)) < 1e-10
    assert a.output_names == b.output_names
    assert np.max(np.abs(a.outputs - b.outputs) / (np.max(np.abs(b.outputs), axis=0) + 1e-300)) < 1e-10
    np.testing.assert_array_equal(a.inputs, b.inputs)


def test_rk4_converges_to_the_adaptive_solution_at_fourth_order(pt747):
    """12-state 747, elevator doublet, 30 s: RK4 at 15, 30, 60 Hz against DOP853 at rtol 1e-12; the
    error falls about 16 times per doubling of the rate (more than 10 accepted); at 120 Hz it is
    below 1e-8 of the states' size."""
    T = 30.0
    ref_rate = 120
    t = np.arange(int(T * ref_rate) + 1) / ref_rate

    def de(tt):
        return np.where((tt >= 1.0) & (tt < 2.0), DEG, np.where((tt >= 2.0) & (tt < 3.0), -DEG, 0.0))

    ref = phugoid.simulate_nonlinear(None, pt747, t, {"elevator": de(t)}, method="DOP853", form="full", rtol=1e-12)
    X_ref = ref.meta["absolute_states"]
    size = np.max(np.abs(X_ref), axis=0) + np.ptp(X_ref, axis=0)
    errs = []
    for rate in (15, 30, 60, 120):
        tr = np.arange(int(T * rate) + 1) / rate
        h = phugoid.simulate_nonlinear(None, pt747, tr, {"elevator": de(tr)}, method="RK4", form="full")
        assert h.meta["backend"] == "numba"
        d = np.max(np.abs(h.meta["absolute_states"] - X_ref[:: ref_rate // rate]), axis=0)
        errs.append(float(np.max(np.where(d == 0, 0.0, d / np.maximum(size, 1e-300)))))
    assert errs[0] / errs[1] > 10 and errs[1] / errs[2] > 10, errs
    assert errs[3] < 1e-8, errs


def test_auto_backend_loads_numba_only_for_big_jobs_or_when_loaded(m747):
    """'auto' in a process without numba loaded: the Python right-hand side below
    AUTO_MIN_EVALUATIONS (and for the straight trim the Newton loop uncompiled, without
    scipy.optimize), the compiled one above; with numba loaded, the compiled one always."""
    from phugoid.nonlinear import compiled

    assert compiled.resolve(m747, "auto", 10)[0] is not None          # numba is loaded in this process
    code = ("import sys, warnings; warnings.simplefilter('ignore'); import phugoid; "
            "from phugoid.nonlinear.compiled import resolve, AUTO_MIN_EVALUATIONS as N; "
            "m = phugoid.nonlinear_model(phugoid.load_aircraft('boeing747'), 'cruise_high'); "
            "small = resolve(m, 'auto', 30); p = phugoid.trim(m, V=250.0); "
            "assert 'numba' not in sys.modules and 'scipy.optimize' not in sys.modules; "
            "assert small[0] is None and 'small job' in small[3]; "
            "print(repr((p.alpha, p.elevator, p.throttle, p.iterations))); "
            "big = resolve(m, 'auto', N); assert big[0] is not None and 'numba' in sys.modules")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    # the uncompiled Newton loop of a fresh process is the compiled one's arithmetic: the same trim
    alpha, elevator, throttle, its = eval(r.stdout.strip())
    p = phugoid.trim(m747, V=250.0, backend="numba")
    assert (alpha, elevator, throttle) == pytest.approx((p.alpha, p.elevator, p.throttle), rel=1e-13, abs=1e-15)
    assert its == p.iterations


def test_user_callable_runs_on_the_python_right_hand_side_and_says_so():
    model = nonlinear_model(AC747, "cruise_high", callables={"Cm": lambda s: 0.0})
    pt = phugoid.trim(model)
    t = np.arange(0, 2.0001, 0.05)
    h = phugoid.simulate_nonlinear(None, pt, t, {"elevator": 0.01}, method="RK4", form="full")
    assert h.meta["backend"] == "numpy" and "callables (Cm)" in h.meta["backend_note"]
    with pytest.raises(ModelError, match="cannot compile this model.*callables"):
        phugoid.simulate_nonlinear(None, pt, t, method="RK4", backend="numba")
    with pytest.raises(ModelError, match="unknown backend"):
        phugoid.simulate_nonlinear(None, pt, t, backend="fortran")
    with pytest.raises(ModelError, match="unknown backend"):
        phugoid.trim(model, backend="fortran")


@pytest.mark.parametrize("form", ["body6", "hybrid6", "full"])
def test_simulation_leaving_the_atmosphere_table_is_the_same_error(m747, form):
    """Trimmed 60 m above the bottom of the model's table, a nose-down elevator step: the same
    ModelError, naming the same altitude, on both backends."""
    pt = phugoid.trim(m747, V=130.0, h=m747.atm_h[0] + 60.0, max_throttle=math.inf)
    t = np.arange(0, 30.0, 0.1)
    msgs = []
    for backend in ("numba", "numpy"):
        with pytest.raises(ModelError, match="outside the atmosphere table") as exc:
            phugoid.simulate_nonlinear(None, pt, t, {"elevator": 2 * DEG}, method="RK4", form=form,
                                       backend=backend)
        msgs.append(str(exc.value))
    assert msgs[0] == msgs[1]


@pytest.mark.parametrize("form", ["body", "body6", "full"])
def test_simulation_leaving_the_finite_numbers_is_the_same_error(form):
    """XV-5A with throttle 1e305: both backends refuse it with the same message (non-finite
    state, or an altitude outside the table on the way there)."""
    pt = phugoid.trim(nonlinear_model(XV5A, "m06_sl"))
    t = np.linspace(0.0, 2.0, 21)
    msgs = []
    for backend in ("numba", "numpy"):
        with pytest.raises(ModelError) as exc:
            phugoid.simulate_nonlinear(None, pt, t, {"throttle": 1e305}, method="RK4", form=form, backend=backend)
        msgs.append(str(exc.value))
    assert msgs[0] == msgs[1]
    assert "finite numbers" in msgs[0] or "atmosphere table" in msgs[0]


@pytest.mark.parametrize("kwargs", [{}, {"gamma": 3 * DEG, "max_throttle": math.inf}, {"V": 240.0},
                                    {"h": 11000.0}, {"gamma": -2 * DEG}, {"guess": {"alpha": 0.1}},
                                    {"controls": ("stabilizer", "throttle")}, {"weights": [1.0, 4.0, 9.0]}])
def test_compiled_trim_equals_least_squares_trim(m747, kwargs):
    """Newton on the compiled equations and least squares on the Python ones: the same trim to
    1e-11 rad (angles) and 1e-10 (throttle), the same warnings and load factor."""
    a = phugoid.trim(m747, backend="numba", **kwargs)
    b = phugoid.trim(m747, backend="numpy", **kwargs)
    assert a.converged and b.converged and a.free == b.free
    assert a.alpha == pytest.approx(b.alpha, abs=1e-11)
    np.testing.assert_allclose(a.u, b.u, rtol=1e-10, atol=1e-11)
    assert np.max(np.abs(a.residual)) < 1e-11
    assert a.n_z == pytest.approx(b.n_z, rel=1e-12)
    assert a.warnings == b.warnings and a.kind == b.kind and a.max_throttle == b.max_throttle


@pytest.mark.parametrize("kwargs, match", [({"gamma": -10 * DEG}, "did not converge.*lowest throttle"),
                                           ({"V": 90.0}, "closest point alpha"),
                                           ({"V": 1e-100}, "cannot be evaluated"),
                                           ({"gamma": 3 * DEG, "on_max_throttle": "raise"}, "needs throttle 1.602")])
def test_compiled_trim_keeps_the_errors(m747, kwargs, match):
    """A request Newton cannot solve goes to the least-squares solver, which raises as before."""
    for backend in ("numba", "numpy"):
        with pytest.raises(TrimError, match=match):
            phugoid.trim(m747, backend=backend, **kwargs)


@pytest.mark.parametrize("form", list(FORMS))
def test_compiled_linearisation_equals_python(pt747, form):
    """Central differences with the same steps on both right-hand sides: F, G, L equal to 1e-7 of
    each matrix's largest entry (the rounding of f divided by the steps, about 6e-6 relative)."""
    a = phugoid.linearize(pt747, form=form, backend="numba")
    b = phugoid.linearize(pt747, form=form, backend="numpy")
    for k in ("F", "G", "L"):
        A, B = getattr(a, k), getattr(b, k)
        assert A.shape == B.shape
        assert np.max(np.abs(A - B)) <= 1e-7 * np.max(np.abs(B))
    assert a.states == b.states and a.inputs == b.inputs and a.rho == b.rho


def test_compiled_batch_trim_and_linearisation_equal_python(m747):
    """200 conditions of the benchmark grid: the same trims (1e-9 rad, the batch tolerance of
    1e-8 g) and Jacobians (1e-6 of the largest entry) from the compiled loop and the stacked numpy one."""
    V = np.linspace(0.85, 1.10, 20) * m747.V_ref
    h = m747.h_ref + np.linspace(-3000.0, 1500.0, 10)
    HH, VV = np.meshgrid(h, V, indexing="ij")
    V, h = VV.ravel(), HH.ravel()
    a = phugoid.trim_batch(m747, V, h, backend="numba")
    b = phugoid.trim_batch(m747, V, h, backend="numpy")
    assert a["converged"].all() and b["converged"].all()
    np.testing.assert_allclose(a["alpha"], b["alpha"], atol=1e-9)
    np.testing.assert_allclose(a["elevator"], b["elevator"], atol=1e-9)
    np.testing.assert_allclose(a["throttle"], b["throttle"], rtol=1e-8)
    np.testing.assert_array_equal(a["over_max_throttle"], b["over_max_throttle"])
    Fa, Ga = phugoid.linearize_batch(m747, b["x"], b["u"], form="hybrid", h=h, backend="numba")
    Fb, Gb = phugoid.linearize_batch(m747, b["x"], b["u"], form="hybrid", h=h, backend="numpy")
    assert np.max(np.abs(Fa - Fb)) <= 1e-6 * np.max(np.abs(Fb))
    assert np.max(np.abs(Ga - Gb)) <= 1e-6 * np.max(np.abs(Gb))
    g0 = phugoid.trim_batch(m747, V, h, max_iter=0, backend="numba")
    g1 = phugoid.trim_batch(m747, V, h, max_iter=0, backend="numpy")
    np.testing.assert_allclose(g0["alpha"], g1["alpha"], rtol=1e-12)
    np.testing.assert_allclose(g0["throttle"], g1["throttle"], rtol=1e-12)


NO_NUMBA = """
import sys
sys.modules["numba"] = None          # numba cannot be imported
import math, warnings
import numpy as np
warnings.simplefilter("ignore")
import phugoid
m = phugoid.nonlinear_model(phugoid.load_aircraft("boeing747"), "cruise_high")
pt = phugoid.trim(m)
t = np.arange(0, 5.0001, 1 / 40)
h = phugoid.simulate_nonlinear(None, pt, t, {"elevator": 0.01}, method="RK4", form="full")
assert h.meta["backend"] == "numpy" and h.meta["backend_note"], h.meta
h2 = phugoid.simulate_nonlinear(None, pt, t[:3], method="RK4", form="full", backend="auto")
assert phugoid.nonlinear.compiled.resolve(m, "auto")[3] == "numba is not installed"
J = phugoid.linearize(pt)
res = phugoid.trim_batch(m, np.array([250.0, 265.0]), np.array([12192.0, 12000.0]))
np.save(sys.argv[1], np.concatenate([h.meta["absolute_states"].ravel(), [pt.alpha, pt.elevator, pt.throttle],
                                     J.F.ravel(), res["alpha"]]))
"""


def test_without_numba_the_python_paths_run_and_agree(tmp_path, m747):
    """numba not importable: simulation, trim, linearisation and batch trim run on the Python right-hand
    side (and say so) and agree with the compiled ones (states 1e-10, trim 1e-11, F 1e-7 relative)."""
    out = tmp_path / "nonumba.npy"
    env = dict(os.environ, PYTHONWARNINGS="ignore")
    r = subprocess.run([sys.executable, "-c", NO_NUMBA, str(out)], capture_output=True, text=True, timeout=300,
                       env=env)
    assert r.returncode == 0, r.stderr[-2000:]
    got = np.load(out)
    pt = phugoid.trim(m747)
    t = np.arange(0, 5.0001, 1 / 40)
    h = phugoid.simulate_nonlinear(None, pt, t, {"elevator": 0.01}, method="RK4", form="full")
    J = phugoid.linearize(pt)
    res = phugoid.trim_batch(m747, np.array([250.0, 265.0]), np.array([12192.0, 12000.0]))
    X = h.meta["absolute_states"]
    nX = X.size
    Xp = got[:nX].reshape(X.shape)
    assert np.max(np.abs(Xp - X) / (np.max(np.abs(X), axis=0) + 1e-300)) < 1e-10
    np.testing.assert_allclose(got[nX:nX + 3], [pt.alpha, pt.elevator, pt.throttle], rtol=1e-10, atol=1e-11)
    F = got[nX + 3:nX + 3 + J.F.size].reshape(J.F.shape)
    assert np.max(np.abs(F - J.F)) <= 1e-7 * np.max(np.abs(J.F))
    np.testing.assert_allclose(got[-2:], res["alpha"], atol=1e-9)


def test_a_loop_cached_against_another_right_hand_side_is_compiled_afresh():
    """numba's cache of a loop is not invalidated when flight_rhs.py changes; the loop then reports
    STALE (its frozen RHS_ID differs) and the wrapper recompiles it once and calls it again."""
    from phugoid.core import flight_loops as FL
    from phugoid.core.flight_rhs import RHS_ID

    class Stale:
        def __init__(self):
            self.calls, self.recompiled = [], 0

        def __call__(self, *args):
            self.calls.append(args[-1])
            return FL.STALE if not self.recompiled else 0

        def recompile(self):
            self.recompiled += 1

    fn = Stale()
    assert FL._Fresh(fn)(1, 2) == 0
    assert fn.recompiled == 1 and fn.calls == [RHS_ID, RHS_ID]
    kern = FL.kernels("numba")
    P, tab = pack(nonlinear_model(AC747, "cruise_high"))
    out = np.empty((1, 4))
    assert kern["rhs_rows"].fn(P, tab, K.HYBRID, np.ones((1, 4)) * 200.0, np.ones((1, 3)), np.zeros((1, 2)),
                               False, True, np.zeros(1), out, np.zeros(2), RHS_ID + 1.0) == FL.STALE
