"""Benchmark: a JSBSim envelope through the executor, 1 against 2 worker processes, and a plain loop.

The case of ``phugoid sweep jsbsim:c172x`` (docs/scale.md): the bundled c172x trimmed and
linearised by JSBSim at 16 points (altitudes 2,000-8,000 ft x 80-125 kt true airspeed), its modes
named and graded against MIL-F-8785C (class I, category B) at every point.  Per-point cost
dominates here (20-30 ms of JSBSim trim and linearisation a point), which is where workers pay;
an analytic ``sweep`` is about 1 us a point and gains nothing from processes.

* ours, 1 worker: ``sweep_grid("jsbsim:c172x", ...)`` in this process (``executor=None``);
* ours, 2 workers: the same call on ``open_executor(workers=2)``, a process pool started once
  before timing (its start-up is printed on its own line, outside the timed regions);
* peer: the same points one by one in a plain Python loop, what a user writes without the
  executor: ``phugoid.from_jsbsim`` + ``find_modes`` of both axes + ``evaluate_modes``.

Checked before timing: the 1- and 2-worker stores are identical, and the loop's short-period and
dutch-roll frequencies and Levels equal the store's exactly.  Each side repeats the same number of
times, interleaved (``_timing.interleaved``); the statistic is the median.

Last line:

    scale: workers2_speedup=<x>x per_point_ms=<t> vs_serial=<x>x

``workers2_speedup`` = 1-worker time / 2-worker time; ``per_point_ms`` = 2-worker time per point;
``vs_serial`` = plain loop time / 2-worker time.

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_scale.py   (about 20 s)
"""
from __future__ import annotations

import time

t0_import = time.perf_counter()
import numpy as np  # noqa: E402

import phugoid  # noqa: E402
from phugoid.envelope.executor import open_executor  # noqa: E402
from phugoid.envelope.parallel_sweep import sweep_grid as _sweep_grid  # noqa: E402
from phugoid.units import FT, KT  # noqa: E402

sweep_grid = getattr(phugoid, "sweep_grid", _sweep_grid)     # phugoid.sweep_grid once the lead lists it
phugoid.from_jsbsim, phugoid.find_modes, phugoid.evaluate_modes  # noqa: B018 (lazy imports resolved here)
import jsbsim  # noqa: E402,F401
import xarray  # noqa: E402,F401

t1_import = time.perf_counter()

from _timing import fmt, interleaved, machine  # noqa: E402

REPEATS = 5
AIRCRAFT = "jsbsim:c172x"
ALT = np.array([2000.0, 4000.0, 6000.0, 8000.0]) * FT
SPEED = np.array([80.0, 95.0, 110.0, 125.0]) * KT
OPTS = dict(speed=SPEED, altitude=ALT, aircraft_class="I", category="B")


def plain_loop():
    out = {}
    for i, v in enumerate(SPEED):
        for j, h in enumerate(ALT):
            ac = phugoid.from_jsbsim(AIRCRAFT, altitude=h, speed=v)
            c = ac.conditions[0]
            lon = phugoid.find_modes(phugoid.longitudinal_model(ac, c))
            lat = phugoid.find_modes(phugoid.lateral_model(ac, c))
            rep = phugoid.evaluate_modes(lon, lat, aircraft_class="I", category="B", n_alpha=phugoid.n_alpha(ac, c))
            out[i, j] = (lon.get("short_period").wn, lat.get("dutch_roll").wn, rep.level("short_period"),
                         rep.level("dutch_roll"))
    return out


def main():
    print(machine())
    print(f"imports (numpy, phugoid, jsbsim, xarray): {fmt(t1_import - t0_import)}")
    n = SPEED.size * ALT.size
    t0 = time.perf_counter()
    with open_executor(workers=2) as pool:
        list(pool.map(abs, [1, 2]))                 # both workers started (forkserver) before timing
        print(f"pool start-up (2 workers, {type(pool).__name__}): {fmt(time.perf_counter() - t0)}")

        def one():
            return sweep_grid(AIRCRAFT, **OPTS)

        def two():
            return sweep_grid(AIRCRAFT, executor=pool, **OPTS)

        a, b, loop = one().dataset, two().dataset, plain_loop()
        for k in a.data_vars:
            assert np.array_equal(a[k].values, b[k].values, equal_nan=a[k].dtype.kind == "f"), k
        assert (a["status"].values == 1).all(), "every point trims"
        for (i, j), (sp, dr, lsp, ldr) in loop.items():
            assert a["short_period_wn"].values[i, j] == sp and a["dutch_roll_wn"].values[i, j] == dr
            assert a["short_period_level"].values[i, j] == lsp and a["dutch_roll_level"].values[i, j] == ldr
        print(f"checked: 1- and 2-worker stores identical; the plain loop's values equal ({n} points)")
        t = interleaved({"one": one, "two": two, "loop": plain_loop}, REPEATS)
    print(f"sweep_grid, 1 worker:  {fmt(t['one'])}  ({t['one'] / n * 1e3:.1f} ms a point)")
    print(f"sweep_grid, 2 workers: {fmt(t['two'])}  ({t['two'] / n * 1e3:.1f} ms a point)")
    print(f"plain loop:            {fmt(t['loop'])}  ({t['loop'] / n * 1e3:.1f} ms a point)")
    print(f"scale: workers2_speedup={t['one'] / t['two']:.2f}x per_point_ms={t['two'] / n * 1e3:.1f} "
          f"vs_serial={t['loop'] / t['two']:.2f}x")


if __name__ == "__main__":
    main()
