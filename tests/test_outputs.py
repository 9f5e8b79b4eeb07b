"""Output files (phugoid.io.outputs and the commands that write files): all outputs of a command are
checked before any work, written together or not at all, and never replace an input, a directory, a
device or a FIFO.  Regression tests of the defects listed in the bad-input issue (each failed before)."""
from __future__ import annotations

import os
import pathlib
import subprocess
import sys

import pytest

from phugoid.errors import DataError
from phugoid.io.outputs import OutputFiles, check_output

EXE = pathlib.Path(sys.executable).with_name("phugoid")
SIM = ["simulate", "boeing747", "-c", "cruise_high", "--input", "doublet", "--amplitude-deg", "1", "--t-end", "5"]


def _run(*args, cwd=None):
    r = subprocess.run([str(EXE), *args], capture_output=True, text=True, cwd=cwd, timeout=120,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert "Traceback" not in r.stderr, r.stderr
    return r


@pytest.fixture
def old_csv(tmp_path):
    p = tmp_path / "old.csv"
    p.write_text("OLD")
    return p


@pytest.mark.parametrize("plot", ["x.xyz", "nodir/p.png", "subdir", "noext"])
def test_a_bad_plot_name_leaves_the_csv_alone(tmp_path, old_csv, plot):
    (tmp_path / "subdir").mkdir()
    r = _run(*SIM, "--out", str(old_csv), "--plot", str(tmp_path / plot))
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert old_csv.read_text() == "OLD"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.csv", "subdir"]   # no temporary left, no subdir.png


@pytest.mark.parametrize("bad", [["--x0", "alpha=nan"], ["--nz-x", "nan"], ["--x0", "q=inf"]])
def test_non_finite_numbers_are_refused(old_csv, bad):
    r = _run(*SIM, *bad, "--out", str(old_csv))
    assert r.returncode == 2 and old_csv.read_text() == "OLD"


def test_a_huge_input_writes_nothing(old_csv):
    r = _run("simulate", "boeing747", "-c", "cruise_high", "--input", "doublet", "--amplitude-deg", "1e308",
             "--t-end", "5", "--out", str(old_csv))
    assert r.returncode == 2 and "at most 90 deg" in r.stderr and old_csv.read_text() == "OLD"
    r = _run("simulate", "boeing747", "-c", "cruise_high", "--input", "step", "--control", "u_wind",
             "--amplitude", "1e307", "--t-end", "300", "--out", str(old_csv))
    assert r.returncode == 2 and "smaller than the airspeed" in r.stderr and old_csv.read_text() == "OLD"


def test_the_figure_is_written_when_stdout_closes_early(tmp_path):
    png = tmp_path / "s.png"
    p = subprocess.Popen([str(EXE), *SIM, "--plot", str(png)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         env={**os.environ, "MPLBACKEND": "Agg"})
    p.stdout.readline()
    p.stdout.close()          # `| head -1`
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 0 and "Traceback" not in err
    assert png.exists() and png.read_bytes()[:4] == b"\x89PNG"


def test_a_symlink_is_followed_and_kept(tmp_path):
    target = tmp_path / "target.csv"
    target.write_text("OLD")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    assert _run(*SIM, "--out", str(link)).returncode == 0
    assert link.is_symlink() and target.read_text().startswith("t_s")


def test_a_fifo_or_device_is_never_replaced(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    r = _run(*SIM, "--out", str(fifo))
    assert r.returncode == 2 and "not a regular file" in r.stderr
    assert pathlib.Path(fifo).is_fifo()
    with pytest.raises(DataError, match="not a regular file"):
        check_output("/dev/null", flag="--out")


@pytest.mark.parametrize("path, message", [("/proc/r.csv", "cannot write"), ("x" * 300 + ".csv", "file name is"),
                                           ("", "empty")])
def test_unwritable_names_are_one_line_errors(tmp_path, path, message):
    with pytest.raises(DataError, match=message):
        with OutputFiles() as out:
            out.add(path if path.startswith("/") or not path else tmp_path / path)


def test_an_input_file_is_never_an_output(tmp_path):
    ac = tmp_path / "plane.toml"
    ac.write_text(pathlib.Path(__file__).resolve().parents[1].joinpath(
        "src/phugoid/data/aircraft/bizjet.toml").read_text())
    before = ac.read_bytes()
    r = _run("plot", "poles", str(ac), "--out", str(ac))
    assert r.returncode == 2 and ac.read_bytes() == before


def test_outputs_are_written_together_or_not_at_all(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.png"
    a.write_text("OLD")
    with pytest.raises(RuntimeError):
        with OutputFiles() as out:
            out.add(a).write_text("NEW")
            out.add(b, flag="--plot")
            raise RuntimeError("the figure failed")
    assert a.read_text() == "OLD" and not b.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["a.csv"]
    with OutputFiles() as out:
        out.add(a).write_text("NEW")
        out.commit()
    assert a.read_text() == "NEW"


def test_help_states_that_out_replaces_a_file():
    r = _run("simulate", "--help")
    assert r.returncode == 0 and "replace" in " ".join(r.stdout.split())
