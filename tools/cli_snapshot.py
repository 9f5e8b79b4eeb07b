"""Record the CLI output of the README's commands, to compare before and after a refactor.

Usage: ``python tools/cli_snapshot.py OUTDIR`` then ``diff -r BEFORE AFTER``. Each command's
stdout, stderr and exit status go to ``OUTDIR/NN.txt``; files the commands write go to a
scratch folder and their text (CSV, JSON, markdown) is copied in. PNG and HTML are compared by
size only (figures embed timestamps and fonts).
"""
from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys
import tempfile

COMMANDS = [
    "list",
    "modes xv5a --condition m06_20k --axes lateral",
    "modes boeing747 --all --format json",
    "modes boeing747 --all --format csv",
    "modes bizjet",
    "approx boeing747 -c cruise_high",
    "tf boeing747 -c cruise_high --output alpha --input elevator --format json",
    "tf boeing747 -c cruise_high --output alpha --input elevator",
    "routh boeing747 -c cruise_high",
    "sensitivity boeing747 -c cruise_high --mode phugoid",
    "study boeing747 -c cruise_high --vary airspeed=150:300:10",
    "trim boeing747 -c cruise_high --gamma-deg 3",
    "linearize boeing747 -c approach --method analytical",
    "simulate boeing747 -c cruise_high --maneuver b747-study-1 --nonlinear --method RK45 --out {tmp}/nl.csv",
    "modes xv5a -c m06_sl --free elevator",
    "qualities xv5a -c m06_20k --format json",
    "qualities xv5a -c m08_sl",
    "simulate boeing747 --condition cruise_high --maneuver b747-study-1 --out {tmp}/results.csv",
    "simulate boeing747 -c cruise_high --input doublet --amplitude-deg 2 --start 5 --width 1 --t-end 300 --out {tmp}/r.csv",
    "report xv5a --all --format markdown --out {tmp}/xv5a.md",
]


def main(out: str) -> None:
    outdir = pathlib.Path(out)
    outdir.mkdir(parents=True, exist_ok=True)
    exe = shutil.which("phugoid") or str(pathlib.Path(sys.executable).with_name("phugoid"))
    with tempfile.TemporaryDirectory() as tmp:
        for i, cmd in enumerate(COMMANDS):
            args = cmd.format(tmp=tmp).split()
            r = subprocess.run([exe, *args], capture_output=True, text=True,
                               env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"})
            text = f"$ phugoid {cmd}\nexit {r.returncode}\n--- stdout\n{r.stdout}--- stderr\n{r.stderr}"
            for f in sorted(pathlib.Path(tmp).iterdir()):
                if f.suffix in (".csv", ".json", ".md"):
                    text += f"--- {f.name}\n{f.read_text()}"
                f.unlink()
            (outdir / f"{i:02d}.txt").write_text(text.replace(tmp, "TMP"))


if __name__ == "__main__":
    main(sys.argv[1])
