"""Benchmark: trim + linearise + modes over 200 flight conditions, against python-control.

The same nonlinear model (Boeing 747 built from its cruise-high derivatives,
Gehlot et al. (2019), hybrid states V, gamma, q, alpha with the atmosphere at each
altitude) is trimmed in level flight, linearised and its poles computed at
200 conditions (20 speeds x 10 altitudes):

* python-control: ``find_operating_point`` (scipy root) + ``linearize``
  (finite differences) + ``poles`` on an ``nlsys`` wrapping our
  ``NonlinearModel.f_hybrid``, one condition at a time;
* phugoid sequential: :func:`phugoid.nonlinear.trim.trim` (scipy least_squares on the
  trim-error cost) + :func:`phugoid.nonlinear.linearize.linearize` (central
  differences) + eigenvalues, one condition at a time;
* phugoid batch: :func:`phugoid.nonlinear.grid.trim_batch` (vectorised Newton) +
  :func:`phugoid.nonlinear.linearize.linearize_batch` + batched eigenvalues, all 200
  at once (the figure the last line reports).

The poles of the three are compared (largest relative difference).  Then the
nonlinear simulation's real-time factor (simulated time over wall time):
ours with RK45 (747, 6 states) and fixed-step RK4 at 120 Hz (XV-5A, 12
states), and JSBSim's c172x at its default 120 Hz, if ``jsbsim`` is
installed (``pip install jsbsim``).

Last line (machine-readable):

    trim_linearize: vs_python_control=<x>x per_condition_us=<us>

Run: python benchmarks/bench_trim_linearize.py   (about 15-30 s)
"""
from __future__ import annotations

import math
import time
import warnings

import numpy as np

import phugoid
from phugoid.core import inputs as I
from phugoid.nonlinear.linearize import linearize, linearize_batch
from phugoid.nonlinear.model import nonlinear_model
from phugoid.nonlinear.simulate import simulate_nonlinear
from phugoid.nonlinear.grid import trim_batch
from phugoid.nonlinear.thrust import ThrustLawWarning

# the built-in 747 cruise-high thrust law is flagged by the loader (docs/validation.md); not news here
warnings.filterwarnings("ignore", category=ThrustLawWarning)
from phugoid.nonlinear.trim import trim


from _timing import best_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)


def grid(model):
    V = np.linspace(0.85, 1.10, 20) * model.V_ref
    h = model.h_ref + np.linspace(-3000.0, 1500.0, 10)
    HH, VV = np.meshgrid(h, V, indexing="ij")
    return VV.ravel(), HH.ravel()


def ours_batch(model, V, h):
    res = trim_batch(model, V, h)
    F, _ = linearize_batch(model, res["x"], res["u"], form="hybrid", h=h)
    return np.linalg.eigvals(F), res["converged"]


def ours_sequential(model, V, h):
    out = []
    for v, hh in zip(V, h):
        pt = trim(model, V=v, h=hh)
        out.append(np.linalg.eigvals(linearize(pt, form="hybrid").F))
    return np.array(out)


def python_control(model, V, h, x_guess, u_guess):
    import control

    inputs = model.inputs_for("hybrid")

    def upd(t, x, u, params):
        return model.f_hybrid(np.asarray(x, dtype=float), np.asarray(u, dtype=float), h=params["h"])

    import warnings

    # find_operating_point counts the fixed states and input among its constraints and warns that 7
    # constraints do not match 3 degrees of freedom; the 3 equations V_dot = gamma_dot = q_dot = 0 in the
    # 3 free variables (alpha, elevator, throttle) are square, and the poles agree with ours (printed).
    warnings.filterwarnings("ignore", message="number of constraints", category=UserWarning)
    sys = control.nlsys(upd, None, inputs=list(inputs), states=["V", "gamma", "q", "alpha"], name="b747",
                        params={"h": model.h_ref})
    poles = []
    for k, (v, hh) in enumerate(zip(V, h)):
        x0 = [v, 0.0, 0.0, x_guess[k]]
        u0 = list(u_guess[k])
        # fix V, gamma, q and the stabilizer; solve alpha, elevator, throttle from V_dot = gamma_dot = q_dot = 0
        op = control.find_operating_point(sys, x0, u0, ix=[0, 1, 2], iu=[inputs.index("stabilizer")],
                                          idx=[0, 1, 2], params={"h": hh})
        lin = sys.linearize(op.states, op.inputs, params={"h": hh})
        poles.append(lin.poles())
    return np.array(poles)


def rel_diff(a, b):
    a = np.sort_complex(np.asarray(a))
    b = np.sort_complex(np.asarray(b))
    return float(np.max(np.abs(a - b) / np.abs(b)))


def jsbsim_rtf(t_sim=60.0):
    """JSBSim c172x real-time factor, run in a temporary directory (it creates its CSV log file)."""
    try:
        import jsbsim  # noqa: F401
    except ImportError:
        return None
    import os
    import tempfile

    here = os.getcwd()
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)
        try:
            return _jsbsim_rtf(t_sim)
        finally:
            os.chdir(here)


def _jsbsim_rtf(t_sim):
    import jsbsim
    import os
    import sys

    sys.stdout.flush()
    saved = os.dup(1)
    try:                                    # JSBSim prints a banner on stdout from C++: silence it
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            fdm = jsbsim.FGFDMExec(None)
            fdm.set_debug_level(0)
            fdm.disable_output()            # c172x asks for a CSV log (JSBout172B.csv): not wanted here
            ok = fdm.load_model("c172x")
    finally:
        os.dup2(saved, 1)
        os.close(saved)
    if not ok:
        return None
    fdm["ic/h-sl-ft"] = 5000.0
    fdm["ic/vc-kts"] = 100.0
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    dt = fdm.get_delta_t()
    n = int(round(t_sim / dt))
    t0 = time.perf_counter()
    for _ in range(n):
        fdm.run()
    wall = time.perf_counter() - t0
    return n * dt / wall, dt


def main():
    ac = phugoid.load_aircraft("boeing747")
    model = nonlinear_model(ac, "cruise_high")
    V, h = grid(model)
    N = V.size
    print(f"model: {model.name}, hybrid states, {N} level-flight conditions "
          f"(V {V.min():.0f}-{V.max():.0f} m/s, h {h.min():.0f}-{h.max():.0f} m)")

    poles_b, conv = ours_batch(model, V, h)
    t_batch = best_of(lambda: ours_batch(model, V, h), 20, min_time=3.0)
    print(f"phugoid batch (trim_batch + linearize_batch + eigvals): {t_batch * 1e3:.2f} ms total, "
          f"{t_batch / N * 1e6:.1f} us per condition, {int(conv.sum())}/{N} converged")

    t0 = time.perf_counter()
    poles_s = ours_sequential(model, V, h)
    t_seq = time.perf_counter() - t0
    print(f"phugoid sequential (trim + linearize + eigvals): {t_seq:.3f} s total, "
          f"{t_seq / N * 1e6:.0f} us per condition")

    res = trim_batch(model, V, h)
    try:
        t0 = time.perf_counter()
        poles_c = python_control(model, V, h, res["alpha"] + 0.01, res["u"] * [1.0, 1.0, 1.0] + [0.005, 0.0, 0.05])
        t_pc = time.perf_counter() - t0
        print(f"python-control (find_operating_point + linearize + poles): {t_pc:.3f} s total, "
              f"{t_pc / N * 1e6:.0f} us per condition")
        print(f"largest relative pole difference: batch vs python-control {rel_diff(poles_b, poles_c):.2e}, "
              f"sequential vs python-control {rel_diff(poles_s, poles_c):.2e}")
        speed = t_pc / t_batch
        print(f"speed-up per condition: batch {speed:.0f}x, sequential {t_pc / t_seq:.1f}x")
    except ImportError:
        speed = float("nan")
        print("python-control not installed: no comparison")

    # nonlinear simulation real-time factor
    t = np.arange(0.0, 300.0 + 1e-9, 0.025)
    de = I.doublet(t, amplitude=math.radians(1.0), start=1.0, width=1.0)
    pt = trim(model)
    rk45 = []
    for _ in range(3):
        rk45.append(simulate_nonlinear(None, pt, t, {"elevator": de}, method="RK45").meta["real_time_factor"])
    xv = nonlinear_model(phugoid.load_aircraft("xv5a"), "m06_sl")
    ptx = trim(xv)
    t120 = np.arange(0.0, 60.0 + 1e-9, 1.0 / 120.0)
    da = I.doublet(t120, amplitude=math.radians(2.0), start=1.0, width=1.0)
    rk4 = simulate_nonlinear(None, ptx, t120, {"aileron": da}, method="RK4", form="full").meta["real_time_factor"]
    print(f"nonlinear simulation real-time factor: phugoid RK45 747 6-state 300 s {max(rk45):.0f}x; "
          f"phugoid RK4 120 Hz XV-5A 12-state 60 s {rk4:.0f}x")
    js = jsbsim_rtf()
    if js is None:
        print("JSBSim: not installed (pip install jsbsim) or c172x not found")
    else:
        print(f"JSBSim c172x at {1 / js[1]:.0f} Hz, 60 s: {js[0]:.0f}x real time")
    print(f"trim_linearize: vs_python_control={speed:.1f}x per_condition_us={t_batch / N * 1e6:.2f}")


if __name__ == "__main__":
    main()
