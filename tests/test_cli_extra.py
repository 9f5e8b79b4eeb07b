"""Command-line paths added while integrating: nonlinear simulation and eigenvalue-locus plots."""
import csv

import numpy as np
import pytest


def test_simulate_nonlinear_small_doublet_tracks_linear(tmp_path, run_cli):
    """Cross-check (Stengel (2014b)'s point): a small elevator doublet gives nearly the same alpha
    history from the nonlinear equations as from the linear model (5 % of peak)."""
    lin, nl = tmp_path / "lin.csv", tmp_path / "nl.csv"
    common = ("simulate", "boeing747", "-c", "cruise_high", "--input", "doublet", "--amplitude-deg", "0.5",
              "--start", "1", "--width", "1", "--t-end", "20")
    assert run_cli(*common, "--out", str(lin))[0] == 0
    code, out, err = run_cli(*common, "--nonlinear", "--method", "DOP853", "--out", str(nl))
    assert code == 0, err
    assert "nonlinear DOP853" in out

    def col(p, name):
        with open(p) as f:
            rows = list(csv.DictReader(f))
        return np.array([float(r[name]) for r in rows])

    a, b = col(lin, "alpha_deg"), col(nl, "alpha_deg")
    assert a.shape == b.shape and np.max(np.abs(a - b)) < 0.05 * np.max(np.abs(a))


def test_simulate_nonlinear_refuses_matrix_only_aircraft(run_cli):
    code, out, err = run_cli("simulate", "bizjet", "-c", "cruise", "--input", "step", "--amplitude-deg", "1",
                             "--nonlinear")
    assert code == 2 and err.startswith("phugoid: error:") and len(err.strip().splitlines()) == 1


def test_study_loci_plot(tmp_path, run_cli):
    pytest.importorskip("matplotlib")
    out = tmp_path / "loci.png"
    code, text, err = run_cli("study", "boeing747", "-c", "cruise_high", "--vary", "airspeed=200:280:20",
                              "--plot", str(out))
    assert code == 0, err
    assert out.stat().st_size > 10_000


def test_loci_plot_structure():
    pytest.importorskip("matplotlib")
    import phugoid
    from phugoid.plotting.loci import loci_plot

    res = phugoid.parameter_study(phugoid.load_aircraft("boeing747"), "cruise_low",
                                  vary=("airspeed", [180.0, 200.0, 220.0]))
    fig = loci_plot(res)
    axes = fig.get_axes()
    assert len(axes) == 3
    assert axes[1].get_xlabel() == "airspeed [m/s]" and "[rad/s]" in axes[1].get_ylabel()
    assert {t.get_text() for t in axes[0].get_legend().get_texts()} >= {"short period", "phugoid"}
