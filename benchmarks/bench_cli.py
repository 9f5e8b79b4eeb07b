"""Benchmark: wall time of the ``phugoid`` command, each run a fresh process.

* ``python -c pass``: the floor (interpreter start-up), with the same interpreter;
* ``phugoid --help``;
* ``phugoid modes boeing747 -c cruise_high``;

each run 5 times, interleaved (one of each in turn), medians; then
``phugoid report boeing747 --all`` (HTML report with its figures, to a temporary folder) once.
The ``phugoid`` entry point next to this interpreter is used (the installed console script),
or ``python -m phugoid.cli.main`` if there is none.  Every command must exit 0; its output is
not checked further (the test suite does that).

Last line (times over the floor, and the report's wall time in seconds):

    cli: help_over_floor=<x>x modes_over_floor=<x>x modes_s=<s> report_s=<s>

Run: python benchmarks/bench_cli.py   (about 20-30 s: most of it the report)
"""
from __future__ import annotations

import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

REPEATS = 5


def entry_point():
    exe = pathlib.Path(sys.executable).with_name("phugoid")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "phugoid.cli.main"]


def run(cmd, cwd=None):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.decode(errors='replace')[-400:]}")
    return wall


def main():
    ph = entry_point()
    print(f"machine: {os.cpu_count()} logical cores (load may be shared); fresh process per run; "
          f"entry point {' '.join(ph)}")
    cmds = {
        "floor": [sys.executable, "-c", "pass"],
        "help": ph + ["--help"],
        "modes": ph + ["modes", "boeing747", "-c", "cruise_high"],
    }
    for c in cmds.values():                     # warm the OS file cache and the bytecode caches
        run(c)
    samples = {k: [] for k in cmds}
    names = list(cmds)
    for r in range(REPEATS):
        for k in (names if r % 2 == 0 else names[::-1]):
            samples[k].append(run(cmds[k]))
    med = {k: statistics.median(v) for k, v in samples.items()}
    for k, c in cmds.items():
        shown = " ".join(["python" if x == sys.executable else x for x in c]).replace(ph[0], "phugoid")
        print(f"{shown:45s} {med[k] * 1e3:8.1f} ms   (median of {REPEATS}, interleaved; "
              f"min {min(samples[k]) * 1e3:.1f}, max {max(samples[k]) * 1e3:.1f})")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "report.html")
        t_rep = run(ph + ["report", "boeing747", "--all", "--out", out], cwd=tmp)
        size = os.path.getsize(out) if os.path.exists(out) else 0
    print(f"{'phugoid report boeing747 --all':45s} {t_rep:8.2f} s    (once; report {size / 1e6:.1f} MB)")
    print(f"cli: help_over_floor={med['help'] / med['floor']:.1f}x modes_over_floor={med['modes'] / med['floor']:.1f}x "
          f"modes_s={med['modes']:.3f} report_s={t_rep:.2f}")


if __name__ == "__main__":
    main()
