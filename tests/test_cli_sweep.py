"""`phugoid sweep` and phugoid.envelope.parallel_sweep.sweep_grid: chunked, parallel, resumable sweeps (issue 18).

Regression and consistency tests, no published numbers: the chunked sweep equals one serial
phugoid.sweep call and SweepResult.qualities point by point; 1 and 2 workers give identical
stores; a rerun computes only the pending points; a store of another grid is refused.
"""
from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

import phugoid
from phugoid.cli.main import main
from phugoid.cli.parallel import add_parallel_args, executor_from_args
from phugoid.envelope import parallel_sweep as PS
from phugoid.envelope.executor import ProcessPool, open_executor
from phugoid.envelope.parallel_sweep import sweep_grid
from phugoid.envelope.result import MODE_AXIS
from phugoid.envelope.store import DONE, FAILED, PENDING, GridStore
from phugoid.errors import DataError
from phugoid.units import FT, KT

xr = pytest.importorskip("xarray")
pytest.importorskip("h5netcdf")

MACH = np.round(np.arange(0.3, 0.9001, 0.05), 6)
ALT = np.arange(0.0, 40000.1, 5000.0) * FT
GRID = ["--mach", "0.3:0.9:0.05", "--altitude-ft", "0:40000:5000"]


def _same(a, b):
    """Every variable of two datasets identical (nan equal to nan), and the coordinates."""
    assert set(a.data_vars) == set(b.data_vars)
    for k in a.data_vars:
        assert np.array_equal(a[k].values, b[k].values, equal_nan=a[k].dtype.kind == "f"), k
    for d in a.dims:
        assert np.array_equal(a[d].values, b[d].values)


def _compiled_modes() -> bool:
    try:
        from phugoid.core.modal import compiled
    except ImportError:
        return False
    return compiled.available()


def test_chunked_sweep_equals_one_serial_sweep():
    """Bit-identical where the eigenvalues are found matrix by matrix (the compiled loop); the vectorised
    "poly" kernels share work across a chunk (constant entries, iteration counts), so there a chunk boundary
    moves the eigenvalues by rounding only: 1e-12 of their magnitude (measured: 2e-14)."""
    ac = phugoid.load_aircraft("xv5a")
    full = phugoid.sweep(ac, mach=MACH, altitude=ALT)
    run = sweep_grid(ac, mach=MACH, altitude=ALT, levels=False, chunk=20)      # 20 points: 2 Mach rows a task
    ds = run.dataset
    assert run.computed == MACH.size * ALT.size and run.failed == 0 and run.resumed == 0
    assert (ds["status"].values == DONE).all()
    exact = _compiled_modes()
    for mode in MODE_AXIS:
        m = full.mode(mode)
        for got, want in ((ds[f"{mode}_eigenvalue_real"].values, m.eigenvalue.real[..., 0, 0]),
                          (ds[f"{mode}_eigenvalue_imag"].values, m.eigenvalue.imag[..., 0, 0]),
                          (ds[f"{mode}_wn"].values, m.wn[..., 0, 0])):
            if exact:
                assert np.array_equal(got, want, equal_nan=True), mode
            else:
                assert np.array_equal(np.isnan(got), np.isnan(want)), mode
                assert np.allclose(got, want, rtol=1e-12, atol=1e-12, equal_nan=True), mode
    assert np.array_equal(ds["extrapolated"].values.astype(bool), full.extrapolated[..., 0, 0])
    assert np.array_equal(ds["V"].values, full.V[..., 0, 0])


def test_levels_equal_the_scalar_evaluation():
    ac = phugoid.load_aircraft("xv5a")
    M, H = MACH[::4], ALT[::4]
    ds = sweep_grid(ac, mach=M, altitude=H, aircraft_class="I", category="B").dataset
    full = phugoid.sweep(ac, mach=M, altitude=H)
    for i in range(M.size):
        for j in range(H.size):
            rep = full.qualities(i, j, aircraft_class="I", category="B")
            for mode, q in (("short_period", "short_period"), ("phugoid", "phugoid"), ("roll", "roll_mode"),
                            ("dutch_roll", "dutch_roll"), ("spiral", "spiral")):
                assert int(ds[f"{mode}_level"].values[i, j]) == (rep.level(q) or 0)


def test_one_and_two_workers_give_identical_stores(tmp_path):
    ac = phugoid.load_aircraft("xv5a")
    serial = sweep_grid(ac, mach=MACH, altitude=ALT, aircraft_class="I", category="B", chunk=27).dataset
    with open_executor(workers=2) as ex:
        par = sweep_grid(ac, mach=MACH, altitude=ALT, aircraft_class="I", category="B", chunk=27,
                         executor=ex).dataset
    _same(serial, par)


def test_cli_writes_a_store_and_a_rerun_resumes(tmp_path, capsys, monkeypatch):
    out = tmp_path / "envelope.nc"
    monkeypatch.setattr(PS, "CHUNK_POINTS", 9)              # one Mach row (9 altitudes) a task
    assert main(["sweep", "xv5a", *GRID, "--out", str(out), "--class", "I", "--category", "B"]) == 0
    text = capsys.readouterr().out
    assert "13 mach x 9 altitude = 117 points" in text and "computed 117 points" in text
    first = xr.load_dataset(out)
    assert first.attrs["phugoid_store"] == "phugoid-grid-store-1"
    assert (first["status"].values == DONE).all()
    assert first["extrapolated"].values.any()              # outside the four tabulated XV-5A conditions

    # a run killed part-way: mark the last Mach rows pending again, as a partial store holds them
    st = GridStore.open(str(out))
    st.status[-4:] = PENDING
    for name in st.data:
        st.data[name][-4:] = np.nan if st.data[name].dtype.kind == "f" else 0
    st.save()
    calls = []
    real = PS._sweep_chunk
    monkeypatch.setattr(PS, "_sweep_chunk", lambda task: calls.append(task.mach.size) or real(task))
    assert main(["sweep", "xv5a", *GRID, "--out", str(out), "--class", "I", "--category", "B"]) == 0
    text = capsys.readouterr().out
    assert f"resumed: {117 - 4 * 9} of 117 points already in {out}" in text
    assert "computed 36 points" in text and sum(calls) == 4       # only the 4 pending Mach rows
    _same(xr.load_dataset(out), first)

    calls.clear()
    assert main(["sweep", "xv5a", *GRID, "--out", str(out), "--class", "I", "--category", "B"]) == 0
    assert "resumed: 117 of 117" in capsys.readouterr().out and calls == []


def test_store_of_another_grid_or_options_is_refused(tmp_path, capsys):
    out = tmp_path / "env.nc"
    assert main(["sweep", "xv5a", *GRID, "--out", str(out), "--no-levels"]) == 0
    before = out.read_bytes()
    capsys.readouterr()
    assert main(["sweep", "xv5a", "--mach", "0.3:0.8:0.05", "--altitude-ft", "0:40000:5000", "--out", str(out),
                 "--no-levels"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"phugoid: error: {out}: written for another mach grid (13 values from 0.3 to 0.9; "
                          f"this run: 11 values") and "--force" in err and "\n" not in err
    assert main(["sweep", "xv5a", *GRID, "--out", str(out), "--no-levels", "--extrapolate", "linear"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"phugoid: error: {out}: written for options") and "linear" in err
    assert out.read_bytes() == before                      # never overwritten
    assert main(["sweep", "xv5a", "--mach", "0.3:0.8:0.05", "--altitude-ft", "0:40000:5000", "--out", str(out),
                 "--no-levels", "--force"]) == 0
    assert xr.load_dataset(out)["mach"].size == 11


def test_not_a_store_is_one_line(tmp_path, capsys):
    out = tmp_path / "other.nc"
    out.write_text("hello")
    assert main(["sweep", "xv5a", *GRID, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"phugoid: error: {out}: not a phugoid sweep store") and "\n" not in err
    assert out.read_text() == "hello"


@pytest.mark.parametrize("argv, field", [
    (["--mach", "0.3:0.9:0", "--altitude-ft", "0"], "--mach: bad range '0.3:0.9:0': STEP is 0"),
    (["--mach", "0.3:0.9:x", "--altitude-ft", "0"], "--mach: bad range '0.3:0.9:x'"),
    (["--mach", "0.3", "--altitude-ft", "0:1000"], "--altitude-ft: bad range '0:1000': 2 parts"),
    (["--mach=-0.3,0.5", "--altitude-ft", "0"], "--mach: every value must be positive"),
    (["--mach", "0.5"], "give the altitudes with --altitude-ft or --altitude-m"),
    (["--altitude-ft", "0"], "give the Mach numbers with --mach"),
    (["--mach", "0.5", "--speed-kts", "200", "--altitude-ft", "0"], "--speed-kts applies to JSBSim aircraft"),
    (["--mach", "0.5", "--altitude-ft", "0", "--weight", "0:1:0.5"], "--weight: every value must be positive"),
    (["--mach", "0.5", "--altitude-ft", "0", "--workers", "-2"], "--workers: expected 0 (every core)"),
])
def test_bad_grid_is_one_line_exit_2(tmp_path, capsys, argv, field):
    try:
        code = main(["sweep", "xv5a", *argv, "--out", str(tmp_path / "e.nc")])
    except SystemExit as exc:                    # argparse's usage errors
        code = exc.code
    err = capsys.readouterr().err.strip()
    assert code == 2 and field in err and "\n" not in err
    assert not (tmp_path / "e.nc").exists()


def test_csv_and_plot(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out, png = tmp_path / "env.csv", tmp_path / "env.png"
    assert main(["sweep", "xv5a", "--mach", "0.4:0.8:0.1", "--altitude-ft", "0,20000", "--out", str(out),
                 "--plot", str(png), "--no-levels"]) == 0
    import pandas as pd

    df = pd.read_csv(out)
    assert len(df) == 10 and {"mach", "altitude", "short_period_wn", "extrapolated", "status"} <= set(df.columns)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_failed_write_keeps_the_old_store(tmp_path, monkeypatch):
    out = tmp_path / "env.nc"
    ac = phugoid.load_aircraft("xv5a")
    sweep_grid(ac, mach=MACH[:3], altitude=ALT[:2], levels=False, store=str(out))
    before = out.read_bytes()

    def boom(self, path, **kw):
        open(path, "wb").write(b"partial")
        raise OSError("disk full")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", boom)
    with pytest.raises(DataError, match="disk full"):
        sweep_grid(ac, mach=MACH[:3], altitude=ALT[:2], levels=False, store=str(out), force=True)
    assert out.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["env.nc"]           # no temporary file left


def test_parallel_args():
    p = argparse.ArgumentParser()
    add_parallel_args(p)
    a = p.parse_args([])
    assert a.workers == 1 and a.dask is None
    with executor_from_args(a) as ex:
        assert ex is None
    with executor_from_args(p.parse_args(["--workers", "2"])) as ex:
        assert isinstance(ex, ProcessPool) and ex.workers == 2


@pytest.fixture(scope="module")
def jsbsim_points():
    pytest.importorskip("jsbsim")
    return dict(speed=np.array([90.0, 110.0]) * KT, altitude=np.array([1000.0, 4000.0]) * FT)


def test_jsbsim_grid_two_workers_equal_serial(jsbsim_points):
    kw = dict(aircraft_class="I", category="B", **jsbsim_points)
    serial = sweep_grid("jsbsim:c172x", **kw)
    with open_executor(workers=2) as ex:
        par = sweep_grid("jsbsim:c172x", executor=ex, chunk=1, **kw)
    assert serial.failed == 0 and (serial.store.status == DONE).all()
    _same(serial.dataset, par.dataset)
    # the same numbers as the serial JSBSim envelope (phugoid.jsbsim_envelope, one condition per point)
    env = phugoid.jsbsim_envelope("jsbsim:c172x", altitudes=jsbsim_points["altitude"],
                                  speeds=jsbsim_points["speed"])
    ds = serial.dataset
    for k, cond in enumerate(env.aircraft.conditions):          # altitude-major in jsbsim_envelope
        j, i = divmod(k, 2)
        sp = phugoid.find_modes(phugoid.longitudinal_model(env.aircraft, cond)).get("short_period")
        assert ds["short_period_wn"].values[i, j] == sp.wn


def test_jsbsim_point_that_does_not_trim_is_recorded(jsbsim_points, tmp_path, capsys):
    out = tmp_path / "c172.nc"
    assert main(["sweep", "jsbsim:c172x", "--speed-kts", "90", "--altitude-ft", "0,4000", "--out", str(out),
                 "--no-levels"]) == 0
    text = capsys.readouterr().out
    assert "1 failed" in text and "failed at 90.0 kt, 0 ft: jsbsim:c172x: JSBSim trim at 0 ft" in text
    ds = xr.load_dataset(out)
    assert ds["status"].values.tolist() == [[FAILED, DONE]]
    assert "did not converge" in str(ds["error"].values[0, 0]) and np.isnan(ds["short_period_wn"].values[0, 0])
    assert json.loads(ds.attrs["phugoid_spec"])["kind"] == "jsbsim"
