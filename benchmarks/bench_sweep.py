"""Benchmark: modes over a 100 x 100 Mach-altitude grid, both axes, against a python-control loop.

phugoid: ``phugoid.sweep(aircraft, mach=..., altitude=..., axes=("longitudinal", "lateral"))``
of the XV-5A (derivatives interpolated in Mach and altitude; C_L1 = W/(qbar S) at every
point): the 2 x 10,000 state matrices, their eigenvalues and the mode names, in one call.
python-control: per condition and axis, ``control.ss(A, B, C, D)`` + ``control.damp(sys,
doprint=False)`` on phugoid's state matrices, given to it for free (not timed).  Its cost is the
same for every condition, so it is timed on 1,000 conditions (drawn at random) and scaled to the
grid.

The first ``sweep`` call of the process (the default backend runs the C kernel built at install, or
vectorised numpy where it is not built: nothing is JIT-compiled; it
includes whatever loads lazily on first use) is printed on its own line, with its ratio to one
warm grid, and is outside the timed regions, as are the imports.  Eigenvalues are checked equal
(largest difference over the largest magnitude, per system, below 1e-9) before timing.  Both
sides: medians of the same number of interleaved repetitions.

Two fresh processes, each a child ``python -c`` started by this script:

* the 100 x 100 sweep from the child's first line (imports, aircraft load, one sweep): the time
  measured inside the child and the child's wall time seen from here (interpreter start-up
  included), medians of 3 runs;
* the peak resident memory (``resource.getrusage(RUSAGE_SELF).ru_maxrss``, and Linux's VmHWM as
  a cross-check) of a child doing a 400 x 250 = 100,000-point sweep, both axes.

The children run at the very start, before this script imports anything heavy: on Linux a child's
``ru_maxrss`` starts from its parent's peak at the fork.

Last line:

    sweep: vs_python_control=<x>x first_call_over_warm=<x>x warm_100x100_s=<s> fresh_100x100_s=<s>
    fresh_wall_s=<s> peak_rss_100k_mib=<MiB>

Run: python benchmarks/bench_sweep.py   (about 10-20 s)
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time

FRESH_RUNS = 3

FRESH = """
import time
t0 = time.perf_counter()
import sys
import numpy as np
import phugoid
ac = phugoid.load_aircraft("xv5a")
r = phugoid.sweep(ac, mach=np.linspace(0.3, 0.9, 100), altitude=np.linspace(0.0, 12000.0, 100),
                  axes=("longitudinal", "lateral"))
t1 = time.perf_counter()
print(t1 - t0, r.size, int("numba" in sys.modules))
"""

PEAK = """
import resource
import numpy as np
import phugoid
r = phugoid.sweep("xv5a", mach=np.linspace(0.3, 0.9, 400), altitude=np.linspace(0.0, 12000.0, 250),
                  axes=("longitudinal", "lateral"))
try:
    hwm = [line.split()[1] for line in open("/proc/self/status") if line.startswith("VmHWM")][0]
except OSError:
    hwm = "nan"
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, r.size, float(hwm) / 1024.0)
"""


def _child(code):
    """(wall seconds seen from here, stdout fields) of ``python -c code`` in a fresh process."""
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit(f"child process failed: {r.stderr[-2000:]}")
    return wall, r.stdout.split()


def fresh_process():
    """Medians over FRESH_RUNS children: (time inside the child, child wall time, numba imported?)."""
    inside, walls, numba = [], [], []
    for _ in range(FRESH_RUNS):
        wall, out = _child(FRESH)
        inside.append(float(out[0]))
        walls.append(wall)
        numba.append(out[2] == "1")
    return statistics.median(inside), statistics.median(walls), min(inside), max(inside), any(numba)


# The children run first, from this small process: on Linux a child's ru_maxrss starts from its
# parent's peak at the fork, so they must be started before this script imports numpy, phugoid and
# control and holds a sweep of its own.
FRESH_RESULT = fresh_process()
PEAK_RESULT = _child(PEAK)[1]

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
    print(f"first call of sweep in this process ({n} conditions, both axes; anything loaded lazily on first "
          f"use included): {fmt(t_first)}")
    if control is None:
        print("python-control is not installed: pip install 'phugoid[control]'")
        print("sweep: vs_python_control=nanx first_call_over_warm=nanx warm_100x100_s=nan fresh_100x100_s=nan "
              "fresh_wall_s=nan peak_rss_100k_mib=nan")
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
    inside, wall, lo, hi, numba = FRESH_RESULT
    print(f"fresh process, 100 x 100 both axes from the child's first line (imports + load + first sweep): "
          f"{fmt(inside)} (range {fmt(lo)}-{fmt(hi)}); child wall time incl. interpreter start {fmt(wall)}; "
          f"numba imported: {'yes' if numba else 'no'}   [medians of {FRESH_RUNS} children, run before this "
          f"script's imports]")
    rss = float(PEAK_RESULT[0])
    print(f"fresh process, 400 x 250 = {int(PEAK_RESULT[1]):,} points both axes: peak RSS {rss:.1f} MiB "
          f"(ru_maxrss; VmHWM {float(PEAK_RESULT[2]):.1f} MiB)")
    print(f"sweep: vs_python_control={t_pc / m['phugoid']:.1f}x first_call_over_warm={t_first / m['phugoid']:.1f}x "
          f"warm_100x100_s={m['phugoid']:.4f} fresh_100x100_s={inside:.3f} fresh_wall_s={wall:.3f} "
          f"peak_rss_100k_mib={rss:.1f}")


if __name__ == "__main__":
    main()
