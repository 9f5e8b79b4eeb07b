"""Figures saved by the commands (issue 15, "Figures"): resolution (--dpi, default 150) and the file
names of `phugoid plot` (shapes of every axis by default, --all for every condition)."""
from __future__ import annotations

import pytest

pytest.importorskip("matplotlib")
Image = pytest.importorskip("PIL.Image")

B747 = ("boeing747", "-c", "cruise_high")


def png_info(path):
    """(width, height) [px] and the resolution [dots per inch] recorded in a PNG's pHYs chunk."""
    with Image.open(path) as im:
        assert im.format == "PNG"
        return im.size, round(im.info["dpi"][0])


def test_plot_default_dpi_is_150(run_cli, tmp_path):
    code, out, err = run_cli("plot", "poles", *B747, "--out", str(tmp_path / "p.png"))
    assert code == 0, err
    size, dpi = png_info(tmp_path / "p.png")
    assert dpi == 150
    code, _, err = run_cli("plot", "poles", *B747, "--out", str(tmp_path / "half.png"), "--dpi", "75")
    assert code == 0, err
    half, dpi = png_info(tmp_path / "half.png")
    assert dpi == 75
    # the same figure [in] at half the resolution: half the pixels each way (to the pixel matplotlib rounds to)
    assert all(abs(a - 2 * b) <= 2 for a, b in zip(size, half)), (size, half)


@pytest.mark.parametrize("argv, flag", [
    (("simulate", *B747, "--input", "doublet", "--amplitude-deg", "1", "--t-end", "5", "--out", "{d}/s.csv"),
     "--plot"),
    (("study", *B747, "--vary", "airspeed=200:260:30"), "--plot"),
    (("bode", *B747, "--output", "q", "--input", "elevator"), "--plot"),
    (("locus", *B747, "--loop", "q:elevator", "--gains", "0:2:5"), "--plot"),
    (("gust", *B747), "--psd-plot"),
], ids=["simulate", "study", "bode", "locus", "gust"])
def test_every_figure_command_takes_dpi(run_cli, tmp_path, argv, flag):
    argv = [a.format(d=tmp_path) for a in argv]
    code, _, err = run_cli(*argv, flag, str(tmp_path / "f.png"))
    assert code == 0, err
    assert png_info(tmp_path / "f.png")[1] == 150
    code, _, err = run_cli(*argv, flag, str(tmp_path / "g.png"), "--dpi", "60")
    assert code == 0, err
    assert png_info(tmp_path / "g.png")[1] == 60


def test_plot_shapes_default_draws_every_axis(run_cli, tmp_path):
    """The 747 has both axes: one figure per axis, the axis name added to the file's stem."""
    code, out, err = run_cli("plot", "shapes", *B747, "--out", str(tmp_path / "s.png"))
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s_lateral.png", "s_longitudinal.png"]
    assert out.splitlines() == [f"wrote {tmp_path / 's_longitudinal.png'}", f"wrote {tmp_path / 's_lateral.png'}"]


def test_plot_shapes_one_axis_keeps_the_file_name(run_cli, tmp_path):
    """The bizjet has a longitudinal model only: FILE itself, as before; --axes lateral still writes FILE."""
    code, _, err = run_cli("plot", "shapes", "bizjet", "--out", str(tmp_path / "s.png"))
    assert code == 0, err
    code, _, err = run_cli("plot", "shapes", *B747, "--axes", "lateral", "--out", str(tmp_path / "l.svg"))
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["l.svg", "s.png"]


def test_plot_all_conditions(run_cli, tmp_path):
    import phugoid

    names = [c.name for c in phugoid.load_aircraft("boeing747").conditions]
    assert len(names) > 1
    code, out, err = run_cli("plot", "poles", "boeing747", "--all", "--out", str(tmp_path / "p.png"))
    assert code == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(f"p_{n}.png" for n in names)
    assert len(out.splitlines()) == len(names)
    code, out, err = run_cli("plot", "shapes", "boeing747", "--all", "--axes", "longitudinal",
                             "--out", str(tmp_path / "one" / "s.pdf"))
    assert code == 2 and not (tmp_path / "one").exists()   # no such folder: refused, nothing written
    (tmp_path / "both").mkdir()
    code, out, err = run_cli("plot", "shapes", "boeing747", "--all", "--out", str(tmp_path / "both" / "s.pdf"))
    assert code == 0, err
    assert sorted(p.name for p in (tmp_path / "both").iterdir()) == sorted(
        f"s_{n}_{ax}.pdf" for n in names for ax in ("longitudinal", "lateral"))


def test_plot_all_and_condition_refused(run_cli, tmp_path):
    code, _, err = run_cli("plot", "poles", *B747, "--all", "--out", str(tmp_path / "p.png"))
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "--all" in err
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("command", [
    ("plot", "poles", *B747, "--out", "{d}/f.png"),
    ("bode", *B747, "--output", "q", "--input", "elevator", "--plot", "{d}/f.png"),
    ("gust", *B747, "--psd-plot", "{d}/f.png"),
], ids=["plot", "bode", "gust"])
@pytest.mark.parametrize("dpi", ["0", "19", "601", "abc", "nan", "1.5", ""])
def test_bad_dpi_one_line_exit_2(run_cli, tmp_path, command, dpi):
    code, out, err = run_cli(*[a.format(d=tmp_path) for a in command], "--dpi", dpi)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "--dpi" in lines[0] and "error" in lines[0], err
    assert not list(tmp_path.iterdir())


def test_dpi_help_states_default(run_cli):
    code, out, _ = run_cli("plot", "--help")
    assert code == 0
    assert "--dpi N" in out and "default 150" in out
    assert "FILE_longitudinal" in out


@pytest.mark.parametrize("argv, flag", [
    (("plot", "poles", *B747), "--out"),
    (("simulate", *B747, "--input", "doublet", "--amplitude-deg", "1", "--t-end", "5", "--out", "{d}/s.csv"),
     "--plot"),
    (("study", *B747, "--vary", "airspeed=200:260:30"), "--plot"),
    (("bode", *B747, "--output", "q", "--input", "elevator"), "--plot"),
    (("locus", *B747, "--loop", "q:elevator", "--gains", "0:2:5"), "--plot"),
    (("gust", *B747), "--psd-plot"),
], ids=["plot", "simulate", "study", "bode", "locus", "gust"])
def test_every_figure_command_takes_figure_format(run_cli, tmp_path, argv, flag):
    """Issue 15: --figure-format svg|png on every command that saves a figure; the default is the file's
    extension; an extension that contradicts --figure-format is refused in one line (exit 2), nothing
    written."""
    argv = [a.format(d=tmp_path) for a in argv]
    code, _, err = run_cli(*argv, flag, str(tmp_path / "f.svg"), "--figure-format", "svg")
    assert code == 0, err
    assert (tmp_path / "f.svg").read_text(encoding="utf-8").lstrip().startswith("<?xml")
    code, _, err = run_cli(*argv, flag, str(tmp_path / "g.svg"))           # from the extension
    assert code == 0, err
    assert (tmp_path / "g.svg").read_bytes().lstrip().startswith(b"<?xml")
    before = sorted(p.name for p in tmp_path.iterdir())
    code, out, err = run_cli(*argv, flag, str(tmp_path / "h.png"), "--figure-format", "svg")
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "--figure-format" in lines[0] and ".png" in lines[0] and "error" in lines[0], err
    assert sorted(p.name for p in tmp_path.iterdir()) == before              # nothing written


def test_bad_figure_format_one_line_exit_2(run_cli, tmp_path):
    code, _, err = run_cli("plot", "poles", *B747, "--out", str(tmp_path / "p.png"), "--figure-format", "gif")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "--figure-format" in err
    assert not list(tmp_path.iterdir())
