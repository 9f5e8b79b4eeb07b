"""Benchmark: modes over a 100 x 100 Mach-altitude grid, both axes, against a python-control loop.

phugoid: ``phugoid.sweep(aircraft, mach=..., altitude=..., axes=("longitudinal", "lateral"))``
of the XV-5A (derivatives interpolated in Mach and altitude; C_L1 = W/(qbar S) at every
point): the 2 x 10,000 state matrices, their eigenvalues and the mode names, in one call.
python-control: per condition and axis, ``control.ss(A, B, C, D)`` + ``control.damp(sys,
doprint=False)`` on phugoid's state matrices, given to it for free (not timed).  Its cost is the
same for every condition, so it is timed on 1,000 conditions (drawn at random) and scaled to the
grid.

The first ``sweep`` call of the process includes the numba compile (or its on-disk cache load)
when numba is installed: it is printed on its own line, with its ratio to one warm grid, and is
outside the timed regions, as are the imports.  Eigenvalues are checked equal (largest
difference over the largest magnitude, per system, below 1e-9) before timing.  Both sides:
medians of the same number of interleaved repetitions.

Last line:

    sweep: vs_python_control=<x>x first_call_over_warm=<x>x

Run: python benchmarks/bench_sweep.py   (about 10-15 s)
"""
from __future__ import annotations

import time

t0_import = time.perf_counter()
import numpy as np  # noqa: E402

import phugoid  # noqa: E402

t1_import = time.perf_counter()
phugoid.sweep  # noqa: B018  (resolve the lazy import here)
t2_import = time.perf_counter()
try:
    import control  # noqa: E402
except ImportError:  # pragma: no cover
    control = None
t3_import = time.perf_counter()

from _timing import fmt, interleaved, machine, timed_once  # noqa: E402

TOL = 1e-9
SUBSET = 1000
REPEATS = 5
AXES = ("longitudinal", "lateral")


def main():
    print(f"imports: numpy + phugoid {fmt(t1_import - t0_import)}, phugoid.sweep (lazy) "
          f"{fmt(t2_import - t1_import)}, control {fmt(t3_import - t2_import)} (outside every timed region)")
    print(machine())
    ac = phugoid.load_aircraft("xv5a")
    mach = np.linspace(0.3, 0.9, 100)
    altitude = np.linspace(0.0, 12000.0, 100)          # [m]

    def ours():
        return phugoid.sweep(ac, mach=mach, altitude=altitude, axes=AXES)

    t_first, res = timed_once(ours)
    n = res.size
    print(f"first call of sweep in this process ({n} conditions, both axes; numba compile or on-disk cache "
          f"load included when numba is installed): {fmt(t_first)}")
    if control is None:
        print("python-control is not installed: pip install 'phugoid[control]'")
        print("sweep: vs_python_control=nanx first_call_over_warm=nanx")
        return
    sub = np.random.default_rng(0).choice(n, size=SUBSET, replace=False)
    As = {ax: np.asarray(res.A[ax], dtype=float).reshape(-1, 4, 4)[sub] for ax in AXES}
    roots = {ax: np.asarray(res.roots[ax]).reshape(-1, 4)[sub] for ax in AXES}
    B, C, D = np.zeros((4, 1)), np.eye(4), np.zeros((4, 1))
    worst = 0.0
    for ax in AXES:
        for k in range(0, SUBSET, 10):
            _, _, p = control.damp(control.ss(As[ax][k], B, C, D), doprint=False)
            a, b = np.sort_complex(roots[ax][k]), np.sort_complex(p)
            worst = max(worst, float(np.max(np.abs(a - b)) / np.max(np.abs(b))))
    print(f"check: sweep eigenvalues vs python-control on {SUBSET // 10} conditions x 2 axes: {worst:.1e} "
          f"(tolerance {TOL:g})")
    if not worst < TOL:
        raise SystemExit("eigenvalues differ")

    def theirs():
        for ax in AXES:
            for A in As[ax]:
                control.damp(control.ss(A, B, C, D), doprint=False)

    m = interleaved({"phugoid": ours, "control": theirs}, REPEATS)
    t_pc = m["control"] * n / SUBSET
    print(f"phugoid.sweep, {n} conditions x 2 axes: {fmt(m['phugoid'])} ({fmt(m['phugoid'] / n)} per condition)")
    print(f"control ss + damp, 2 axes: {fmt(m['control'] / SUBSET)} per condition (timed on {SUBSET} conditions), "
          f"{fmt(t_pc)} for the grid   [medians of {REPEATS} interleaved]")
    print(f"sweep: vs_python_control={t_pc / m['phugoid']:.1f}x first_call_over_warm={t_first / m['phugoid']:.1f}x")


if __name__ == "__main__":
    main()
