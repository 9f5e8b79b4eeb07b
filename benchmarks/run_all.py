"""Run every benchmark once, one after another, and print (or write into the README) their last lines.

Each ``benchmarks/bench_*.py`` prints its ratios on its last line (``name: key=value ...``).
This script runs them in turn in fresh processes with ``OPENBLAS_NUM_THREADS=1`` (unless the
environment already sets it), collects those lines with a line describing the machine, and

* prints them (default), or
* with ``--update-readme``, replaces the block between the markers
  ``<!-- benchmarks:begin -->`` and ``<!-- benchmarks:end -->`` in ``README.md``, so the
  README's numbers are exactly what one run printed.

Run: python benchmarks/run_all.py [--update-readme]   (about 2-3 minutes)
"""
from __future__ import annotations

import argparse
import datetime
import os
import pathlib
import platform
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
README = HERE.parent / "README.md"
BEGIN, END = "<!-- benchmarks:begin -->", "<!-- benchmarks:end -->"


def _cpu_model() -> str:
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def machine_line() -> str:
    """The machine the numbers come from: CPU, logical cores, Python and the date."""
    return (f"{datetime.date.today().isoformat()}, {_cpu_model()}, {os.cpu_count()} logical cores, "
            f"Python {platform.python_version()}, {platform.system()} {platform.machine()}")


def run_all() -> list[str]:
    """The last line of each benchmark, in file order (a failure is reported on its line)."""
    env = dict(os.environ)
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    lines = []
    for path in sorted(HERE.glob("bench_*.py")):
        print(f"== {path.name}", file=sys.stderr, flush=True)
        r = subprocess.run([sys.executable, str(path)], cwd=HERE, env=env, capture_output=True, text=True,
                           timeout=300)
        out = r.stdout.strip().splitlines()
        if r.returncode != 0 or not out:
            tail = (r.stderr.strip().splitlines() or ["no output"])[-1]
            lines.append(f"{path.stem}: FAILED (exit {r.returncode}: {tail})")
        else:
            lines.append(out[-1])
        print(lines[-1], file=sys.stderr, flush=True)
    return lines


def update_readme(block: str) -> None:
    text = README.read_text(encoding="utf-8")
    pattern = re.compile(re.escape(BEGIN) + r".*?" + re.escape(END), re.S)
    if not pattern.search(text):
        raise SystemExit(f"{README}: markers {BEGIN} ... {END} not found")
    README.write_text(pattern.sub(lambda _: f"{BEGIN}\n{block}\n{END}", text), encoding="utf-8")


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--update-readme", action="store_true", help="write the results into README.md")
    args = p.parse_args(argv)
    lines = run_all()
    block = f"One run on {machine_line()}:\n\n```\n" + "\n".join(lines) + "\n```"
    if args.update_readme:
        update_readme(block)
    print(block)


if __name__ == "__main__":
    main()
