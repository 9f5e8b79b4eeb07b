"""Benchmark: nonlinear 6-DOF simulation, phugoid against JSBSim, fixed step at 120 Hz.

* phugoid: ``phugoid.simulate_nonlinear(None, point, t, {"elevator": doublet}, method="RK4",
  form="full")``: the Boeing 747 built from its cruise-high derivatives
  (``phugoid.nonlinear_model(phugoid.load_aircraft("boeing747"), "cruise_high")``, Gehlot et al.
  (2019)), 12 states (u, v, w, x, y, z, p, q, r, phi, theta, psi), the aerodynamic build-up,
  the thrust law and the atmosphere varying with altitude, as the model has them; started from
  ``phugoid.trim(model)`` (level cruise); classical RK4 at a fixed 120 Hz over 100 simulated
  seconds, the inputs sampled at every step; the call returns the whole
  :class:`~phugoid.linear.timehistory.TimeHistory` (states, V, alpha, beta, gamma, n_z, h).
* JSBSim (the ``jsbsim`` package, its bundled Boeing 737, ``FGFDMExec(None)``), at
  ``set_dt(1/120)``, trimmed in level cruise (35,000 ft, Mach 0.78,
  ``simulation/do_simple_trim``), 12,000 calls of ``fdm.run()`` (100 simulated seconds) with
  the same elevator doublet (``fcs/elevator-cmd-norm``, set when it changes).  JSBSim has no
  Runge-Kutta integrator: its propagation integrators (``simulation/integrator/rate/rotational``,
  ``.../rate/translational``, ``.../position/rotational``, ``.../position/translational``;
  FGPropagate.cpp) are rectangular Euler, trapezoidal, Adams-Bashforth 2 to 5, Buss and local
  linearisation, each one evaluation of the forces per step; its defaults are Euler (rotational
  rate and position), Adams-Bashforth 2 (translational rate) and 3 (translational position).
  Here all four are set to Adams-Bashforth 4, the fixed-step integrator of RK4's order that it
  has.  So per simulated second phugoid evaluates its model four times as often as JSBSim does;
  JSBSim's model is the fuller one (engines, FCS, ground reactions, a geodetic earth).

Real-time factor = simulated seconds / wall seconds.  Median of interleaved repetitions (the
same count on both sides).  Not timed: imports (numba's too: ``simulate_nonlinear``'s default
``backend="auto"`` runs the compiled kernels, :mod:`phugoid.nonlinear.compiled`), building the
747 model, the trim, loading and trimming JSBSim's 737, and numba's compile (first run) or
cache load, each on its own line.
Checked before timing: the compiled simulation equals phugoid's Python right-hand side
(``backend="numpy"``) to 1e-10 relative over its first 10 s, and the RK4 states are within
1e-6 (relative to each state's size: largest magnitude plus range) of an adaptive RK45 run at
rtol 1e-11 (both phugoid);
JSBSim's 737 stays in controlled flight.  Also printed: phugoid's adaptive RK45 (scipy
``solve_ivp`` on the compiled right-hand side, rtol 1e-8) real-time factor, without a ratio.

Last line:

    nonlinear: vs_jsbsim=<x>x rk4_rtf=<x> jsbsim_rtf=<x>

Run: python benchmarks/bench_nonlinear.py   (about 10-20 s)
"""
from __future__ import annotations

import math
import os
import time
import warnings

t0_import = time.perf_counter()
import numpy as np  # noqa: E402

import phugoid  # noqa: E402

t1_import = time.perf_counter()
phugoid.simulate_nonlinear, phugoid.trim  # noqa: B018  (resolve the lazy imports here)
t2_import = time.perf_counter()
os.environ.setdefault("JSBSIM_DEBUG", "0")      # no start-up banner
try:
    import jsbsim  # noqa: E402
except ImportError:  # pragma: no cover
    jsbsim = None
t3_import = time.perf_counter()
try:
    import numba  # noqa: E402, F401
except ImportError:  # pragma: no cover
    numba = None
t4_import = time.perf_counter()

from _timing import fmt, interleaved, machine, timed_once  # noqa: E402

RATE_HZ = 120.0
T_END = 100.0
REPEATS = 9
REPEATS_RK45 = 3
DEG = math.pi / 180.0
INTEGRATORS = ("rate/rotational", "rate/translational", "position/rotational", "position/translational")
AB4 = 5         # FGPropagate::eIntegrateType eAdamsBashforth4


def doublet(t):
    """Elevator doublet [rad]: +1 deg for 1-2 s, -1 deg for 2-3 s."""
    return np.where((t >= 1.0) & (t < 2.0), DEG, np.where((t >= 2.0) & (t < 3.0), -DEG, 0.0))


def rel_diff(x, ref):
    """Largest |x - ref| over each state's size (largest magnitude plus range; 0 for a state at 0 in both)."""
    scale = np.max(np.abs(ref), axis=0) + np.ptp(ref, axis=0)
    d = np.max(np.abs(x - ref), axis=0)
    return float(np.max(np.where(d == 0.0, 0.0, d / np.maximum(scale, 1e-300))))


def jsbsim_737():
    """JSBSim's bundled 737, trimmed in level cruise at 1/120 s, Adams-Bashforth 4 everywhere."""
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model("737"):
        raise SystemExit("JSBSim could not load its bundled 737")
    fdm.set_dt(1.0 / RATE_HZ)
    fdm["ic/h-sl-ft"] = 35000.0
    fdm["ic/mach"] = 0.78
    fdm["ic/gamma-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["simulation/do_simple_trim"] = 1
    for k in INTEGRATORS:
        fdm["simulation/integrator/" + k] = AB4
    return fdm


def jsbsim_run(fdm, n_steps):
    """n_steps of fdm.run() with the doublet on the normalised elevator command (set when it changes)."""
    e0 = fdm["fcs/elevator-cmd-norm"]
    k1, k2, k3 = int(RATE_HZ), int(2 * RATE_HZ), int(3 * RATE_HZ)
    run = fdm.run
    for k in range(n_steps):
        if k == k1:
            fdm["fcs/elevator-cmd-norm"] = e0 - 0.05
        elif k == k2:
            fdm["fcs/elevator-cmd-norm"] = e0 + 0.05
        elif k == k3:
            fdm["fcs/elevator-cmd-norm"] = e0
        run()


def main():
    print(f"imports: numpy + phugoid {fmt(t1_import - t0_import)}, phugoid.simulate_nonlinear/trim (lazy) "
          f"{fmt(t2_import - t1_import)}, jsbsim {fmt(t3_import - t2_import)}, numba {fmt(t4_import - t3_import)} "
          f"(outside every timed region)")
    if numba is None:
        raise SystemExit("numba is not installed: pip install 'phugoid[fast]' (the compiled simulation needs it)")
    print(machine())
    # the built-in 747 cruise-high thrust law is flagged by the loader (docs/validation.md); not news here
    warnings.filterwarnings("ignore", message=".*thrust.*", category=UserWarning)
    t_model, (model, point) = timed_once(lambda: (lambda m: (m, phugoid.trim(m)))(
        phugoid.nonlinear_model(phugoid.load_aircraft("boeing747"), "cruise_high")))
    n = int(round(T_END * RATE_HZ))
    t = np.arange(n + 1) / RATE_HZ
    inputs = {"elevator": doublet(t)}
    print(f"model: {model.name}, 12 states (form 'full'), trimmed level at V {point.V:.1f} m/s, h {point.h:.0f} m; "
          f"{T_END:g} s at {RATE_HZ:g} Hz ({n} RK4 steps, 4 evaluations each); model + trim {fmt(t_model)}")

    def ph_rk4(tt=t, inp=inputs, **kw):
        return phugoid.simulate_nonlinear(None, point, tt, inp, method="RK4", form="full", **kw)

    t_jit, _ = timed_once(lambda: ph_rk4(t[:13], {"elevator": inputs["elevator"][:13]}, backend="numba"))
    print(f"numba kernels: compile (first run) or cache load {fmt(t_jit)} (outside every timed region); "
          f"simulate_nonlinear's default backend 'auto' runs them")

    # checks: compiled = Python right-hand side; RK4 at 120 Hz converges to the adaptive solution
    m10 = int(10 * RATE_HZ) + 1
    short = {"elevator": inputs["elevator"][:m10]}
    a = ph_rk4(t[:m10], short, backend="numba")
    b = ph_rk4(t[:m10], short, backend="numpy")
    xa, xb = a.meta["absolute_states"], b.meta["absolute_states"]
    e_py = rel_diff(xa, xb)
    full = ph_rk4()
    if full.meta["backend"] != "numba":
        raise SystemExit(f"backend 'auto' did not run the compiled kernels: {full.meta['backend_note']}")
    ref = phugoid.simulate_nonlinear(None, point, t, inputs, method="RK45", form="full", rtol=1e-11)
    xr, xf = ref.meta["absolute_states"], full.meta["absolute_states"]
    e_conv = rel_diff(xf, xr)
    print(f"check: compiled (backend {a.meta['backend']}) vs Python right-hand side (backend {b.meta['backend']}), "
          f"first 10 s: largest difference / state size {e_py:.1e} (tolerance 1e-10); RK4 at 120 Hz vs RK45 "
          f"rtol 1e-11 over {T_END:g} s: {e_conv:.1e} (tolerance 1e-6)")
    if not (e_py < 1e-10 and e_conv < 1e-6 and a.meta["backend"] == "numba"):
        raise SystemExit("the compiled simulation differs from the Python one or from the adaptive solution")

    if jsbsim is None:
        print("jsbsim is not installed: pip install 'phugoid[jsbsim]'")
        m = interleaved({"phugoid": ph_rk4}, REPEATS)
        print(f"phugoid RK4 {T_END:g} s: {fmt(m['phugoid'])} (real-time factor {T_END / m['phugoid']:.0f})")
        print(f"nonlinear: vs_jsbsim=nanx rk4_rtf={T_END / m['phugoid']:.0f} jsbsim_rtf=nan")
        return
    t_js, fdm = timed_once(jsbsim_737)
    integ = ", ".join(f"{k} {int(fdm['simulation/integrator/' + k])}" for k in INTEGRATORS)
    h0 = fdm["position/h-sl-ft"]
    print(f"jsbsim {jsbsim.__version__}: 737 loaded and trimmed {fmt(t_js)} (outside every timed region); "
          f"dt {fdm.get_delta_t():.6f} s, Mach {fdm['velocities/mach']:.3f}, h {h0:.0f} ft, integrators ({integ}; "
          f"5 = Adams-Bashforth 4; JSBSim's defaults 1, 3, 1, 4: Euler, AB2, Euler, AB3; it has no Runge-Kutta)")

    def js():
        jsbsim_run(fdm, n)

    med = interleaved({"phugoid": ph_rk4, "jsbsim": js}, REPEATS)
    h1, mach1 = fdm["position/h-sl-ft"], fdm["velocities/mach"]
    if not (math.isfinite(h1) and abs(h1 - h0) < 3000.0 and 0.6 < mach1 < 0.9):
        raise SystemExit(f"JSBSim's 737 left controlled flight (h {h1:.0f} ft, Mach {mach1:.3f})")
    print(f"check: JSBSim 737 after {(REPEATS + 1) * T_END:g} s of doublets: h {h1:.0f} ft, Mach {mach1:.3f} "
          f"(controlled flight)")
    rk45 = interleaved({"rk45": lambda: phugoid.simulate_nonlinear(None, point, t, inputs, method="RK45",
                                                                  form="full")}, REPEATS_RK45)
    rtf_ph, rtf_js = T_END / med["phugoid"], T_END / med["jsbsim"]
    print(f"{T_END:g} s at {RATE_HZ:g} Hz: phugoid.simulate_nonlinear RK4 {fmt(med['phugoid'])} (real-time factor "
          f"{rtf_ph:.0f}); JSBSim {fmt(med['jsbsim'])} (real-time factor {rtf_js:.0f})   "
          f"[medians of {REPEATS} interleaved]")
    print(f"phugoid adaptive RK45 (solve_ivp on the compiled right-hand side, rtol 1e-8): {fmt(rk45['rk45'])} "
          f"(real-time factor {T_END / rk45['rk45']:.0f})   [median of {REPEATS_RK45}]")
    print(f"nonlinear: vs_jsbsim={rtf_ph / rtf_js:.1f}x rk4_rtf={rtf_ph:.0f} jsbsim_rtf={rtf_js:.0f}")


if __name__ == "__main__":
    main()
