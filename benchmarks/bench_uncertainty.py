"""Benchmark: Monte Carlo over uncertain derivatives, phugoid against python-control, and 1 vs 2 workers.

Aircraft: the Boeing 747, condition ``cruise_high``, every derivative normal with sigma = 10 %
(17 parameters), both axes.

* phugoid: ``phugoid.monte_carlo(aircraft, "cruise_high", samples=10_000, seed=1, sigma_pct=10)``,
  as a user calls it: sampling, the state matrices of every sample, eigenvalues, mode names and
  the MIL-F-8785C verdicts of every sample (no Sobol indices: those are computed on request);
* python-control: ``control.ss(A, B, C, D)`` + ``control.damp(sys, doprint=False)`` per sample and
  axis, on phugoid's own state matrices of the same samples, given to it for free (not timed).
  Its cost is the same for every sample, so it is timed on 500 of them and scaled to 10,000;
  it does not name the modes or grade them, so the comparison favours it;
* workers: ``phugoid.monte_carlo`` at 200,000 samples in this process and on a pool of 2 worker
  processes (``phugoid.envelope.executor.open_executor(workers=2)``, opened and warmed once
  before timing: its start-up, about 1 s, is not in the ratio).

Checked before timing: every named mode's eigenvalue of the 500 samples is one of python-control's
poles to 1e-9 of the largest, and the 2-worker result equals the serial one bit for bit.
Imports and the first call (which loads scipy.special and anything else loaded lazily) are printed on
their own lines, outside the timed regions.

Last line:

    uncertainty: per_sample_us=<us> vs_control=<x>x workers2_speedup=<x>x

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_uncertainty.py   (about 20-30 s)
"""
from __future__ import annotations

import time

t0_import = time.perf_counter()
import numpy as np  # noqa: E402

import phugoid  # noqa: E402

try:
    monte_carlo = phugoid.monte_carlo
except AttributeError:  # until the name is in phugoid's table of public names
    from phugoid.envelope.uncertainty import monte_carlo
from phugoid.envelope.executor import open_executor  # noqa: E402
from phugoid.envelope.uncertainty_models import condition_data, sample_modes  # noqa: E402

t1_import = time.perf_counter()
try:
    import control  # noqa: E402
except ImportError:  # pragma: no cover
    control = None
t2_import = time.perf_counter()

from _timing import fmt, interleaved, machine, timed_once  # noqa: E402

N = 10_000
N_BIG = 200_000
SUBSET = 500
TOL = 1e-9


def main():
    print(machine())
    print(f"imports: phugoid {fmt(t1_import - t0_import)}, control {fmt(t2_import - t1_import)}")
    ac = phugoid.load_aircraft("boeing747")
    t_first, res = timed_once(lambda: monte_carlo(ac, "cruise_high", samples=N, seed=1, sigma_pct=10))
    print(f"first call (lazy imports): {fmt(t_first)}")
    cd = condition_data(ac, ac.condition("cruise_high"))
    sub = np.random.default_rng(0).choice(N, SUBSET, replace=False)
    mats = sample_modes(cd, res.names, res.X[:, sub])["A"]
    systems = [(A, np.zeros((4, 1)), np.eye(4), np.zeros((4, 1))) for ax in ("longitudinal", "lateral")
               for A in mats[ax]]

    def ctl():
        return [control.damp(control.ss(*s), doprint=False)[2] for s in systems]

    poles = ctl()
    worst = 0.0
    for k in range(SUBSET):
        p = np.concatenate([poles[k], poles[SUBSET + k]])
        for name, lam in res.eigenvalues.items():
            z = lam[sub[k]]
            if np.isfinite(z.real):
                worst = max(worst, float(np.min(np.abs(p - z)) / np.max(np.abs(p))))
    assert worst < TOL, worst
    print(f"check: named eigenvalues of {SUBSET} samples within {worst:.1e} of python-control's poles")
    t = interleaved({"phugoid": lambda: monte_carlo(ac, "cruise_high", samples=N, seed=1, sigma_pct=10),
                     "control": ctl}, 7)
    t_ctl = t["control"] * N / SUBSET
    print(f"{N} samples: phugoid {fmt(t['phugoid'])} ({t['phugoid'] / N * 1e6:.2f} us a sample), "
          f"python-control ss + damp {fmt(t_ctl)} (scaled from {SUBSET})")
    with open_executor(workers=2) as ex:
        t_warm, r2 = timed_once(lambda: monte_carlo(ac, "cruise_high", samples=N_BIG, seed=2, sigma_pct=10,
                                                    executor=ex))
        print(f"2-worker pool warm-up call: {fmt(t_warm)}")
        r1 = monte_carlo(ac, "cruise_high", samples=N_BIG, seed=2, sigma_pct=10)
        assert np.array_equal(r1.X, r2.X) and all(
            np.array_equal(r1.eigenvalues[m], r2.eigenvalues[m], equal_nan=True) for m in r1.eigenvalues)
        print("check: 2 workers give the serial result bit for bit")
        tw = interleaved({"1": lambda: monte_carlo(ac, "cruise_high", samples=N_BIG, seed=2, sigma_pct=10),
                          "2": lambda: monte_carlo(ac, "cruise_high", samples=N_BIG, seed=2, sigma_pct=10,
                                                   executor=ex)}, 3)
    print(f"{N_BIG} samples: 1 worker {fmt(tw['1'])}, 2 workers {fmt(tw['2'])}")
    print(f"uncertainty: per_sample_us={t['phugoid'] / N * 1e6:.2f} vs_control={t_ctl / t['phugoid']:.1f}x "
          f"workers2_speedup={tw['1'] / tw['2']:.2f}x")


if __name__ == "__main__":
    t0 = time.perf_counter()
    main()
