"""`phugoid uncertainty`: outputs, the [uncertainty] table in a file, and one-line errors (exit code 2)."""
from __future__ import annotations

import json
import shutil

import pytest

import phugoid

UNC = """
[uncertainty]
default_sigma_pct = 5
Cm_alpha = { sigma_pct = 15 }
Cn_beta = { low = 0.05, high = 0.25 }
mass = { sigma_pct = 3 }

[[uncertainty.correlated]]
parameters = ["Cm_alpha", "mass"]
correlation = [[1.0, 0.3], [0.3, 1.0]]
"""


def test_table_json_and_files(run_cli, tmp_path):
    code, out, err = run_cli("uncertainty", "boeing747", "-c", "cruise_high", "--samples", "2000", "--seed", "1",
                             "--sigma-pct", "10", "--out", str(tmp_path / "s.nc"), "--plot", str(tmp_path / "h.png"))
    assert code == 0, err
    assert "P(L1)" in out and "sigma = 10 %" in out and "Sobol" in out
    assert (tmp_path / "s.nc").stat().st_size > 0 and (tmp_path / "h.png").stat().st_size > 0
    code, out, err = run_cli("uncertainty", "boeing747", "-c", "cruise_high", "--samples", "2000", "--seed", "1",
                             "--sigma-pct", "10", "--format", "json")
    assert code == 0, err
    d = json.loads(out)
    assert d["samples"] == 2000 and {r["mode"] for r in d["levels"]} >= {"short_period", "dutch_roll"}


def test_aircraft_file_table_and_separate_file(run_cli, tmp_path):
    """The loader accepts an [uncertainty] table in the aircraft file; --uncertainty reads a separate one."""
    src = phugoid.load_aircraft("boeing747").path
    ac = tmp_path / "b747u.toml"
    shutil.copy(src, ac)
    with open(ac, "a") as fh:
        fh.write(UNC)
    phugoid.load_aircraft(str(ac))
    code, out, err = run_cli("uncertainty", str(ac), "-c", "approach", "--samples", "1000", "--seed", "2")
    assert code == 0, err
    assert "distributions from" in out and "Cn_beta" in out
    sep = tmp_path / "u.toml"
    sep.write_text(UNC)
    code, out2, err = run_cli("uncertainty", "boeing747", "-c", "approach", "--samples", "1000", "--seed", "2",
                              "--uncertainty", str(sep), "--out", str(tmp_path / "s.csv"))
    assert code == 0, err
    assert out2.split("\n", 1)[1] .split("note:")[0] == out.split("\n", 1)[1].split("note:")[0]


def test_envelope_grid(run_cli, tmp_path):
    code, out, err = run_cli("uncertainty", "boeing747", "-c", "cruise_high", "--samples", "1000", "--seed", "1",
                             "--sigma-pct", "10", "--mach", "0.6:0.8:0.2", "--altitude-ft", "20000:30000:10000",
                             "--plot", str(tmp_path / "m.png"), "--out", str(tmp_path / "p.json"))
    assert code == 0, err
    assert "P(L1) short_period" in out
    d = json.loads((tmp_path / "p.json").read_text())
    assert len(d["p_level1"]["short_period/overall"]) == 2


@pytest.mark.parametrize("argv,field", [
    (("--samples", "1"), "--samples"),
    (("--seed", "-3"), "--seed"),
    (("--sigma-pct", "-1"), "--sigma-pct"),
    (("--mach", "0.6:0.8:0.1"), "--altitude-ft"),
    (("--sigma-pct", "10", "--out", "x.txt"), "--out"),
    ((), "uncertainty"),
    (("--sigma-pct", "10", "--uncertainty", "/nonexistent/u.toml"), "u.toml"),
    (("--sigma-pct", "10", "--class", "VII"), "class"),
])
def test_bad_input_is_one_line(run_cli, tmp_path, monkeypatch, argv, field):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli("uncertainty", "boeing747", "-c", "cruise_high", "--samples", "500", *argv)
    assert code == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith(("phugoid: error:", "phugoid uncertainty: error:"))
    assert field in lines[0]


def test_bad_correlation_names_the_table(run_cli, tmp_path):
    f = tmp_path / "u.toml"
    f.write_text('[uncertainty]\nCm_q = { sigma_pct = 5 }\nCl_p = { sigma_pct = 5 }\n'
                 '[[uncertainty.correlated]]\nparameters = ["Cm_q", "Cl_p"]\ncorrelation = [[1, 2], [2, 1]]\n')
    code, _, err = run_cli("uncertainty", "boeing747", "-c", "cruise_high", "--uncertainty", str(f))
    assert code == 2 and "uncertainty.correlated[0]" in err and len(err.strip().splitlines()) == 1
