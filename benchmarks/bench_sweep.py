"""Benchmark: modes over a 100 x 100 Mach-altitude grid against a python-control loop.

Our side: :func:`phugoid.envelope.sweep.sweep` of the XV-5A (derivatives interpolated
in Mach and altitude, longitudinal axis, C_L1 = W/(qbar S) at every point):
building the 10,000 state matrices, their eigenvalues and the mode names.
python-control side: for each condition ``control.ss(A, B, C, D)`` and
``control.damp(sys, doprint=False)`` on the same matrices (given to it for
free: its time does not include building them), timed on a subset of
conditions and scaled per condition.

The last line printed is::

    sweep: vs_python_control=<ratio>x grid_100x100_s=<seconds>

Target (issue 7): ratio >= 50.  The compiled kernel (numba) is warmed up
before timing; its one-off compile or cache-load time is printed above.
"""
from __future__ import annotations

import time

import numpy as np


def best_of(fn, repeat):
    best = float("inf")
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> None:
    import phugoid
    from phugoid.core.modal import numba_available
    from phugoid.envelope.sweep import sweep

    ac = phugoid.load_aircraft("xv5a")
    mach = np.linspace(0.3, 0.9, 100)
    altitude = np.linspace(0.0, 12000.0, 100)          # [m]

    def run():
        return sweep(ac, mach=mach, altitude=altitude, axes=("longitudinal",), backend="auto")

    t0 = time.perf_counter()
    run()
    warm = time.perf_counter() - t0
    t_grid, res = best_of(run, 7)
    n = res.size
    backend = "numba" if numba_available() else "numpy"
    print(f"grid: {n} conditions, eigenvalue backend {backend}, first call {warm:.2f} s "
          f"(compile or cache load included), best of 7: {t_grid * 1e3:.2f} ms = {t_grid / n * 1e6:.3f} us/condition")

    try:
        import control
    except ImportError:  # pragma: no cover - the benchmark needs python-control
        print("python-control is not installed: pip install 'phugoid[control]'")
        print(f"sweep: vs_python_control=nan x grid_100x100_s={t_grid:.4f}")
        return
    A = res.A["longitudinal"].reshape(-1, 4, 4)
    sub = np.random.default_rng(0).choice(n, size=500, replace=False)
    B, C, D = np.zeros((4, 1)), np.eye(4), np.zeros((4, 1))

    def loop():
        for k in sub:
            sys_ = control.ss(A[k], B, C, D)
            control.damp(sys_, doprint=False)

    loop()
    t_loop, _ = best_of(loop, 3)
    per = t_loop / sub.size
    # same eigenvalues (sanity check of what is being compared)
    wn_c, z_c, p_c = control.damp(control.ss(A[sub[0]], B, C, D), doprint=False)
    lam = res.roots["longitudinal"].reshape(-1, 4)[sub[0]]
    assert np.allclose(np.sort(np.abs(lam)), np.sort(np.abs(p_c)), rtol=1e-8), "eigenvalues disagree"
    ratio = per * n / t_grid
    print(f"python-control ss + damp: {per * 1e6:.1f} us/condition (best of 3 over {sub.size} conditions), "
          f"{per * n:.3f} s for the grid")
    print(f"sweep: vs_python_control={ratio:.1f}x grid_100x100_s={t_grid:.4f}")


if __name__ == "__main__":
    main()
