"""Benchmark: modes of N = 1, 10, 1,000 and 100,000 flight conditions, phugoid against python-control.

Aircraft: the XV-5A (derivatives tabulated in Mach and altitude), longitudinal axis.

* N = 1, one named condition (``m06_20k``), as a user calls it:
  ``phugoid.longitudinal_model(aircraft, condition)`` + ``phugoid.find_modes(model)``
  (building the state matrix from the derivatives, eigenvalues, naming the modes; compiled where
  the install built the C kernels, as printed);
* N = 1, 10, 1,000, 100,000 points of a Mach-altitude grid: ``phugoid.sweep(aircraft,
  mach=..., altitude=..., axes=("longitudinal",))`` (state matrices, eigenvalues and mode
  names of every point in one call);
* python-control: ``control.ss(A, B, C, D)`` + ``control.damp(sys, doprint=False)`` per system,
  on phugoid's own state matrices, given to it for free (not timed).  Its cost is the same for
  every system, so at N = 100,000 it is timed on 2,000 of the systems (drawn at random) and
  scaled to N; at every other N it runs on all of them.

The eigenvalues are checked equal (per system, largest difference over the largest magnitude
below 1e-9) before timing.  Imports and the first ``sweep`` call at each N (the default backend
runs the C kernel built at install, or vectorised numpy where it is not built; nothing is
JIT-compiled; it includes anything loaded lazily on first use, the kernel's import among them) are printed on their own lines,
outside the timed regions.  Each ratio is python-control's time over phugoid's for the same N systems (medians
of the same number of interleaved samples, each the mean of the same number of consecutive calls on both
sides: NUMBER; at N = 10 and 1,000 the single call right after the other side's, colder, is printed too).

Last line:

    modes: single=<x>x n1=<x>x n10=<x>x n1000=<x>x n100000=<x>x

Run: python benchmarks/bench_modes.py   (about 10-20 s)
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
SUBSET = 2000
GRIDS = {1: (1, 1), 10: (10, 1), 1000: (40, 25), 100000: (400, 250)}
REPEATS = {1: 51, 10: 31, 1000: 7, 100000: 5}
#: Calls per sample, the same on both sides (a sample is their mean): a user sweeping or analysing
#: repeatedly runs warm; the single cold call after the other side's work is printed as well.
NUMBER = {1: 20, 10: 10, 1000: 5, 100000: 1}


def eig_diff(a, b):
    a, b = np.sort_complex(np.ravel(a)), np.sort_complex(np.ravel(b))
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def main():
    print(f"imports: numpy + phugoid {fmt(t1_import - t0_import)}, phugoid.sweep (lazy) "
          f"{fmt(t2_import - t1_import)}, control {fmt(t3_import - t2_import)} (outside every timed region)")
    print(machine())
    from phugoid.core.modal import compiled
    print(f"sweep backend 'auto': {'the C kernel built at install' if compiled.available() else 'vectorised numpy (no C kernel built)'}")
    from phugoid.linear import modes as modes_module, single
    print("one condition: state matrices by "
          + ("the compiled builder (core/_cmatrices.c)" if single._CMATRICES is not None else "Python floats")
          + ", modes by " + ("the compiled modes_one (usual patterns)" if modes_module._ONE_MATRIX is not None
                             else "LAPACK and Python naming"))
    if control is None:
        print("python-control is not installed: pip install 'phugoid[control]'")
        print("modes: single=nanx n1=nanx n10=nanx n1000=nanx n100000=nanx")
        return
    ac = phugoid.load_aircraft("xv5a")
    C, D = np.eye(4), np.zeros((4, 1))
    B = np.zeros((4, 1))

    def pc(As):
        return lambda: [control.damp(control.ss(A, B, C, D), doprint=False) for A in As]

    # -- one named condition --------------------------------------------------------------------
    cond = "m06_20k"
    t_first, table = timed_once(lambda: phugoid.find_modes(phugoid.longitudinal_model(ac, cond)))
    print(f"first call of longitudinal_model + find_modes in this process: {fmt(t_first)}")
    A1 = np.asarray(phugoid.longitudinal_model(ac, cond).A, dtype=float)
    _, _, p_c = control.damp(control.ss(A1, B, C, D), doprint=False)
    e = eig_diff(table.eigenvalues, p_c)
    print(f"check single ({cond}): eigenvalues vs python-control {e:.1e} (tolerance {TOL:g})")
    if not e < TOL:
        raise SystemExit("eigenvalues differ")
    R = REPEATS[1]
    m = interleaved({"phugoid": lambda: phugoid.find_modes(phugoid.longitudinal_model(ac, cond)),
                     "control": pc([A1])}, R, number=NUMBER[1])
    ratios = {"single": m["control"] / m["phugoid"]}
    print(f"N = 1, condition {cond}: longitudinal_model + find_modes {fmt(m['phugoid'])}; "
          f"control ss + damp {fmt(m['control'])}   [medians of {R} interleaved samples of {NUMBER[1]} calls]")

    # -- sweeps ---------------------------------------------------------------------------------
    rng = np.random.default_rng(0)
    for N, (nm, nh) in GRIDS.items():
        mach = np.linspace(0.3, 0.9, nm) if nm > 1 else np.array([0.6])
        alt = np.linspace(0.0, 12000.0, nh) if nh > 1 else np.array([6000.0])   # [m]

        def ours(mach=mach, alt=alt):
            return phugoid.sweep(ac, mach=mach, altitude=alt, axes=("longitudinal",))

        # print every first call (anything loaded lazily on first use would show here)
        t_first, _ = timed_once(ours)
        print(f"first call of sweep at N = {N} in this process: {fmt(t_first)}")
        res = ours()
        if res.size != N:
            raise SystemExit(f"sweep returned {res.size} points, expected {N}")
        A = np.asarray(res.A["longitudinal"], dtype=float).reshape(-1, 4, 4)
        roots = np.asarray(res.roots["longitudinal"]).reshape(-1, 4)
        idx = np.arange(N) if N <= SUBSET else rng.choice(N, size=SUBSET, replace=False)
        e = max(eig_diff(roots[k], np.linalg.eigvals(A[k])) for k in idx[:200])
        _, _, p_c = control.damp(control.ss(A[idx[0]], B, C, D), doprint=False)
        e = max(e, eig_diff(roots[idx[0]], p_c))
        if not e < TOL:
            raise SystemExit(f"N = {N}: sweep eigenvalues differ from the state matrices' by {e:.2e}")
        R = REPEATS[N]
        m = interleaved({"phugoid": ours, "control": pc(A[idx])}, R, number=NUMBER[N])
        if NUMBER[N] > 1:
            cold = interleaved({"phugoid": ours, "control": pc(A[idx])}, R)
            print(f"N = {N}, one call per sample (each right after the other side's): sweep {fmt(cold['phugoid'])}, "
                  f"control {fmt(cold['control'] * N / idx.size)}: {cold['control'] * N / idx.size / cold['phugoid']:.1f}x "
                  f"[not in the last line]")
        t_pc = m["control"] * N / idx.size
        ratios[f"n{N}"] = t_pc / m["phugoid"]
        how = "" if idx.size == N else f" (timed on {idx.size} of them, scaled)"
        print(f"N = {N}: sweep {fmt(m['phugoid'])} ({fmt(m['phugoid'] / N)} per system); control ss + damp "
              f"{fmt(t_pc)}{how} ({fmt(t_pc / N)} per system); eigenvalues checked {e:.1e}   "
              f"[medians of {R} interleaved samples of {NUMBER[N]} calls]")
    print("modes: " + " ".join(f"{k}={v:.2f}x" if v < 10 else f"{k}={v:.1f}x" for k, v in ratios.items()))


if __name__ == "__main__":
    main()
