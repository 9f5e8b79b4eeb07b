"""Benchmark: exact ZOH linear simulation against scipy.signal.lsim and python-control.

One 4-state longitudinal model (Boeing 747 cruise-high, Gehlot et al. (2019); the
Stengel bizjet if the aircraft cannot be loaded), 12001 samples (the 747 study's
0-300 s grid at 0.025 s) driven by the study's manoeuvre 1 (b747-study-1):

* scipy.signal.lsim(..., interp=False) (zero-order hold, the same exact
  discretisation),
* python-control forced_response (if installed),
* phugoid's recursion, numba kernel (compile time reported separately) and
  the pure-numpy fallback,
* a batch of 1000 different input sequences (random doublets) in one call.

Timings are the best of several repeats (after one warm-up run).  The last
line is machine-readable:

    linear_sim: vs_lsim=<x>x vs_forced_response=<x>x batch1000_s=<s>

Run: python benchmarks/bench_linear_sim.py   (about 10-20 s)
"""
from __future__ import annotations

import time

import numpy as np
import scipy.signal

from phugoid.core import inputs as I
from phugoid.core import lsim as L


from _timing import best_of  # noqa: E402  (benchmarks/ is on sys.path when run as a script)


def model():
    try:
        import phugoid

        m = phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_high")
        return m.A, m.B[:, [m.input_index("elevator")]], m.name
    except Exception:  # pragma: no cover - fallback if the aircraft data is unavailable
        F = np.array([[-0.0185, -9.8067, 0, 0], [0.0019, 0, 0, 1.2709],
                      [0, 0, -1.2794, -7.9856], [-0.0019, 0, 1, -1.2709]])
        return F, np.array([[0.0], [0.0], [-9.069], [0.0]]), "bizjet (Stengel)"


def main():
    A, B, name = model()
    t, de = I.b747_study_maneuver("b747-study-1")
    u = de[:, None]
    n, N = A.shape[0], t.size
    print(f"model: {name}, {n} states, {N} samples (dt = {t[1] - t[0]:g} s)")

    sys_ss = (A, B, np.eye(n), np.zeros((n, 1)))
    t_lsim = best_of(lambda: scipy.signal.lsim(sys_ss, u, t, interp=False), repeats=7)
    _, _, x_ref = scipy.signal.lsim(sys_ss, u, t, interp=False)
    print(f"scipy.signal.lsim (ZOH):        {t_lsim * 1e3:9.3f} ms")

    t_fr = float("nan")
    try:
        import control

        sysc = control.ss(A, B, np.eye(n), np.zeros((n, 1)))
        t_fr = best_of(lambda: control.forced_response(sysc, T=t, U=de), repeats=5)
        print(f"control.forced_response:        {t_fr * 1e3:9.3f} ms")
    except ImportError:
        print("control.forced_response:        (python-control not installed)")

    def err(x):
        return float(np.max(np.abs(x - x_ref) / np.max(np.abs(x_ref), axis=0)))

    backend = "numba" if L.numba_available() else "numpy"
    if backend == "numba":
        t0 = time.perf_counter()
        L._numba_kernel()(np.eye(1), np.zeros((1, 1)), np.zeros((1, 2, 1)), np.zeros((1, 1)),
                          np.empty((1, 2, 1)))
        print(f"numba kernel compile/cache load: {(time.perf_counter() - t0) * 1e3:8.1f} ms (once per process)")
    t_fast = best_of(lambda: L.lsim_zoh(A, B, u, t, backend=backend), repeats=200, min_time=2.0)
    x_fast = L.lsim_zoh(A, B, u, t, backend=backend)
    print(f"phugoid lsim_zoh ({backend}):     {t_fast * 1e3:9.3f} ms   max rel. error vs lsim {err(x_fast):.1e}")
    t_np = best_of(lambda: L.lsim_zoh(A, B, u, t, backend="numpy"), repeats=50, min_time=2.0)
    x_np = L.lsim_zoh(A, B, u, t, backend="numpy")
    print(f"phugoid lsim_zoh (numpy):     {t_np * 1e3:9.3f} ms   max rel. error vs lsim {err(x_np):.1e}"
          f"   ({t_lsim / t_np:.0f}x lsim)")

    # batch: 1000 doublets of different amplitude, start and width
    rng = np.random.default_rng(0)
    nb = 1000
    U = np.empty((nb, N, 1))
    for k in range(nb):
        U[k, :, 0] = I.doublet(t, amplitude=np.radians(rng.uniform(-3, 3)), start=rng.uniform(1, 20),
                               width=rng.uniform(0.2, 3.0))

    def batch(be):
        Ad, Bd = L.zoh_discretize(A, B, t[1] - t[0])
        return L.zoh_simulate(Ad, Bd, U, backend=be)

    t_batch = best_of(lambda: batch(backend), repeats=3)
    Xb = batch(backend)
    k = 17
    xk = L.lsim_zoh(A, B, U[k], t, backend="numpy")
    print(f"batch of {nb} x {N} samples ({backend}): {t_batch:7.3f} s   "
          f"(member {k} vs single run: {np.max(np.abs(Xb[k] - xk)) / np.max(np.abs(xk)):.1e})")
    if backend == "numba":
        t_batch_np = best_of(lambda: batch("numpy"), repeats=1)
        print(f"batch of {nb} (numpy fallback):     {t_batch_np:7.3f} s")
    print(f"linear_sim: vs_lsim={t_lsim / t_fast:.0f}x vs_forced_response={t_fr / t_fast:.0f}x "
          f"batch1000_s={t_batch:.3f}")


if __name__ == "__main__":
    main()
