"""Benchmark: wall time of the ``phugoid`` command, each run a fresh process.

* ``python -c pass``: the floor (interpreter start-up), with the same interpreter;
* ``phugoid --help``;
* ``phugoid modes boeing747 -c cruise_high``;

each run 5 times, interleaved (one of each in turn), medians; then
``phugoid report boeing747 --all`` (HTML report with its 23 figures, to a temporary folder) with
SVG figures (the default) and with ``--figure-format png`` (150 dpi), 3 times each, interleaved, medians
(after one untimed run of each).  The report makes and draws its figures in worker processes,
one per usable CPU (``--jobs`` default); the number of CPUs is printed.
The ``phugoid`` entry point next to this interpreter is used (the installed console script),
or ``python -m phugoid.cli.main`` if there is none.  Every command must exit 0, and each report
must hold its 23 figures in the format asked for (checked on every run).

Last line (times over the floor, the median wall times in seconds):

    cli: help_over_floor=<x>x modes_over_floor=<x>x modes_s=<s> report_s=<s> report_png_s=<s>

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_cli.py   (about 25-35 s: most of it the reports)
"""
from __future__ import annotations

import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

REPEATS = 5
REPORT_REPEATS = 3
REPORT_FIGURES = 23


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


def check_report(path, mime):
    """The report is a page with its figures, all in the format asked for."""
    html = pathlib.Path(path).read_text(encoding="utf-8")
    n = len(re.findall(r'<img src="data:' + re.escape(mime) + ';base64,', html))
    if not html.startswith("<!DOCTYPE html>") or n != REPORT_FIGURES or html.count("<img") != n:
        raise SystemExit(f"{path}: expected {REPORT_FIGURES} {mime} figures, found {n} "
                         f"(of {html.count('<img')} images)")
    return os.path.getsize(path)


def cpus():
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def main():
    ph = entry_point()
    print(f"machine: {os.cpu_count()} logical cores, {cpus()} usable (load may be shared); fresh process "
          f"per run; entry point {' '.join(ph)}; OPENBLAS_NUM_THREADS="
          f"{os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}")
    cmds = {
        "floor": [sys.executable, "-c", "pass"],
        "help": ph + ["--help"],
        "modes": ph + ["modes", "boeing747", "-c", "cruise_high"],
    }
    # bytecode for phugoid's modules, as an installed package has it: an environment with
    # PYTHONDONTWRITEBYTECODE set (some CI images) would otherwise recompile every edited module
    # on every start, which is not what a user's installed phugoid does (outside every timed region)
    import compileall

    import phugoid

    t0 = time.perf_counter()
    compileall.compile_dir(os.path.dirname(phugoid.__file__), quiet=1)
    print(f"bytecode: phugoid's modules compiled in {time.perf_counter() - t0:.2f} s (untimed; "
          f"PYTHONDONTWRITEBYTECODE={os.environ.get('PYTHONDONTWRITEBYTECODE', 'unset')})")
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
    reports = {"report": ([], "image/svg+xml", []), "report_png": (["--figure-format", "png"], "image/png", [])}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "report.html")
        sizes = {}
        for key, (extra, mime, _) in reports.items():     # untimed first run of each
            run(ph + ["report", "boeing747", "--all", "--out", out] + extra, cwd=tmp)
            sizes[key] = check_report(out, mime)
        order = list(reports)
        for r in range(REPORT_REPEATS):
            for key in (order if r % 2 == 0 else order[::-1]):
                extra, mime, times = reports[key]
                times.append(run(ph + ["report", "boeing747", "--all", "--out", out] + extra, cwd=tmp))
                check_report(out, mime)
    rep = {k: statistics.median(v[2]) for k, v in reports.items()}
    for key, (extra, _, times) in reports.items():
        label = "phugoid report boeing747 --all" + (" " + " ".join(extra) if extra else "")
        print(f"{label:45s} {rep[key]:8.2f} s    (median of {REPORT_REPEATS}, interleaved; min {min(times):.2f}, "
              f"max {max(times):.2f}; report {sizes[key] / 1e6:.2f} MB)")
    print(f"cli: help_over_floor={med['help'] / med['floor']:.1f}x modes_over_floor={med['modes'] / med['floor']:.1f}x "
          f"modes_s={med['modes']:.3f} report_s={rep['report']:.2f} report_png_s={rep['report_png']:.2f}")


if __name__ == "__main__":
    main()
