"""Figures: structure (labels with units, line counts, legends, mode names) and one baseline image."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402
from matplotlib.testing.compare import compare_images  # noqa: E402

import phugoid  # noqa: E402
from phugoid.core import inputs as I  # noqa: E402
from phugoid.errors import PhugoidError  # noqa: E402
from phugoid.linear.model import LinearModel  # noqa: E402
from phugoid.plotting import mode_shape_plot, overlay_plot, pole_map_plot, time_history_plot  # noqa: E402
from phugoid.plotting.time_history import B747_STUDY_VARIABLES  # noqa: E402
from phugoid.linear.response import simulate_linear  # noqa: E402

BASELINE = Path(__file__).parent / "baseline"

# Stengel business jet, hybrid states (Stengel (2012), bizjet slide)
F = np.array([[-0.0185, -9.8067, 0, 0], [0.0019, 0, 0, 1.2709],
              [0, 0, -1.2794, -7.9856], [-0.0019, 0, 1, -1.2709]])
G = np.array([[0, 4.6645], [0, 0], [-9.069, 0], [0, 0]])
BIZJET = LinearModel(F, G, ("V", "gamma", "q", "alpha"), ("m/s", "rad", "rad/s", "rad"),
                     ("elevator", "throttle"), ("rad", "-"), form="hybrid", name="bizjet")


@pytest.fixture(scope="module")
def b747():
    return phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_high")


@pytest.fixture(scope="module")
def th747(b747):
    t, de = I.b747_study_maneuver("b747-study-1")
    return simulate_linear(b747, t, {"elevator": de})


def _visible_axes(fig):
    return [ax for ax in fig.axes if ax.get_visible()]


def _ylabel(ax):
    return ax.get_ylabel().replace("\n", " ")


def test_time_history_stacks_every_variable_on_one_time_axis(th747):
    """Issue 15: one column on a shared time axis, the input on top, then every state and output (q, gamma
    and n_z included), time tick labels on the bottom panel only, titled aircraft, condition and input."""
    fig = time_history_plot(th747, decimate_to=None)       # every sample (the default decimates: below)
    axes = _visible_axes(fig)
    assert [_ylabel(ax) for ax in axes] == [
        "Elevator δe [deg]", "Axial speed change u [m/s]", "Angle of attack α [deg]", "Pitch rate q [deg/s]",
        "Pitch angle θ [deg]", "Flight-path angle γ [deg]", "Normal load factor Δn_z [g]", "Altitude change h [m]"]
    assert "stabilizer" in th747 and not any("Stabilizer" in _ylabel(ax) for ax in axes)   # never moved
    assert fig._suptitle.get_text() == "boeing747, condition cruise_high: elevator input"
    assert all(ax.get_shared_x_axes().joined(axes[0], ax) for ax in axes)
    assert [ax.get_xlabel() for ax in axes] == [""] * 7 + ["Time [s]"]
    shown = [any(t.get_visible() for t in ax.get_xticklabels()) and ax.xaxis.get_tick_params()["labelbottom"]
             for ax in axes]
    assert shown == [False] * 7 + [True]
    x0 = [ax.get_position().x0 for ax in axes]
    assert max(x0) - min(x0) < 1e-9                            # one column
    ys = [ax.get_position().y0 for ax in axes]
    assert ys == sorted(ys, reverse=True)                       # top to bottom in that order
    for ax in axes:
        assert len(ax.get_lines()) == 1
    # angles are drawn in degrees
    np.testing.assert_allclose(axes[2].get_lines()[0].get_ydata(), np.degrees(th747["alpha"]))
    np.testing.assert_allclose(axes[0].get_lines()[0].get_ydata(), np.degrees(th747["elevator"]))
    imp = time_history_plot(th747, units="imperial", decimate_to=None)
    assert _ylabel(_visible_axes(imp)[1]) == "Axial speed change u [ft/s]"
    np.testing.assert_allclose(_visible_axes(imp)[1].get_lines()[0].get_ydata(), th747["u"] / 0.3048)
    # Gehlot et al. (2019)'s four panels, in their order, on request
    four = _visible_axes(time_history_plot(th747, B747_STUDY_VARIABLES))
    assert [_ylabel(a).split(" [")[0] for a in four] == ["Angle of attack α", "Axial speed change u",
                                                         "Pitch angle θ", "Elevator δe"]


def test_time_history_panels_and_names():
    t = np.arange(0, 60.001, 0.05)
    th = simulate_linear(BIZJET, t, {"elevator": I.doublet(t, amplitude=-0.01, start=1, width=1)})
    axes = _visible_axes(time_history_plot(th))
    names = [_ylabel(a).split(" [")[0] for a in axes]
    assert names[:6] == ["Elevator δe", "Airspeed change V", "Angle of attack α", "Pitch rate q", "Pitch angle θ",
                         "Flight-path angle γ"]
    assert "Throttle δT" not in names                           # not moved: no panel
    assert fig_title(th) == "bizjet"                             # a name without "/COND": the title as it is
    three = _visible_axes(time_history_plot(th, ["q", "gamma", "theta"], ncols=3))
    assert [_ylabel(a) for a in three][0] == "Pitch rate q [deg/s]"
    with pytest.raises(PhugoidError, match="no variable 'beta'"):
        time_history_plot(th, ["beta"])
    free = simulate_linear(BIZJET, t, x0={"q": 0.01}, name="bizjet/cruise")
    assert fig_title(free) == "bizjet, condition cruise: free response"
    assert all("δ" not in _ylabel(a) for a in _visible_axes(time_history_plot(free)))   # no input moves


def fig_title(history):
    from phugoid.plotting.time_history import history_title

    return history_title(history)


def test_overlay_exact_vs_approximation():
    """Stengel Stengel (2012): 4th-order vs 2nd-order short-period model, 0-6 s."""
    t = np.arange(0, 6.001, 0.01)
    x0 = {"q": 0.1}
    full = simulate_linear(BIZJET, t, x0=x0, name="4th order")
    sp = simulate_linear(BIZJET.submodel(("q", "alpha")), t, x0=x0, name="2nd order (short period)")
    fig = overlay_plot([full, sp], ["V", "gamma", "q", "alpha"])
    axes = _visible_axes(fig)
    assert len(axes) == 4
    counts = [len(a.get_lines()) for a in axes]
    assert counts == [1, 1, 2, 2]            # the approximation has no V, gamma
    # one legend, outside the panels (under the title), naming every history once
    assert [a.get_legend() for a in axes] == [None] * 4
    (legend,) = fig.legends
    assert [tx.get_text() for tx in legend.get_texts()] == ["4th order", "2nd order (short period)"]
    labels_q = [ln.get_label() for ln in axes[2].get_lines()]
    assert labels_q == ["4th order", "2nd order (short period)"]
    assert [a.get_xlabel() for a in axes] == ["", "", "", "Time [s]"]
    assert all(ax.get_shared_x_axes().joined(axes[0], ax) for ax in axes)
    with pytest.raises(PhugoidError, match="labels"):
        overlay_plot([full, sp], labels=["one"])


def test_pole_map_names_modes_and_grid(b747):
    table = phugoid.find_modes(b747)
    fig = pole_map_plot(table)
    axes = _visible_axes(fig)
    assert len(axes) == 2                     # phugoid 40x slower: zoom panel added
    texts = " ".join(t.get_text() for ax in axes for t in ax.texts)
    assert "short period" in texts and "phugoid" in texts and "ζ=" in texts
    for ax in axes:
        assert ax.get_xlabel() == "Real part σ [1/s]"
        assert ax.get_ylabel() == "Imaginary part ω [rad/s]"
    marker_lines = [ln for ln in axes[0].get_lines() if ln.get_marker() == "x"]
    assert len(marker_lines) == 1 and len(marker_lines[0].get_xdata()) == 4
    one = pole_map_plot(b747, zoom=None)      # a LinearModel is accepted
    assert len(_visible_axes(one)) == 1


def test_pole_map_overlay_of_approximations():
    full = phugoid.find_modes(BIZJET)
    ph = phugoid.find_modes(BIZJET.submodel(("V", "gamma")))
    fig = pole_map_plot([full, ph], labels=["4th order", "phugoid approx."], zoom=None)
    (legend,) = fig.legends                   # under the title, off the poles
    assert [t.get_text() for t in legend.get_texts()] == ["4th order", "phugoid approx."]


def test_mode_shape_phasors(b747):
    fig = mode_shape_plot(phugoid.find_modes(b747))
    axes = _visible_axes(fig)
    assert len(axes) == 2 and all(ax.name == "polar" for ax in axes)
    titles = [ax.get_title() for ax in axes]
    assert titles[0].startswith("short period") and titles[1].startswith("phugoid")
    # four arrows (one per state) on each diagram, each labelled
    for ax in axes:
        assert sum(1 for t in ax.texts if t.get_text() in ("u/V0", "α", "q/ωn", "θ")) == 4
    with pytest.raises(PhugoidError, match="dutch_roll"):
        mode_shape_plot(phugoid.find_modes(b747), names=["dutch_roll"])


def test_matplotlib_is_imported_lazily():
    code = ("import sys, phugoid, phugoid.plotting, phugoid.linear.response; "
            "assert 'matplotlib' not in sys.modules, 'matplotlib imported'")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_baseline_image_time_history(tmp_path):
    """Regression: the bizjet doublet stack (issue 15 layout) drawn as when the baseline was made
    (tests/baseline/time_history_bizjet.png); RMS pixel difference <= 8 of 255
    so font-rendering differences between machines pass but a changed curve,
    label or layout fails.  Regenerate with PHUGOID_UPDATE_BASELINE=1."""
    t = np.arange(0, 60.001, 0.05)
    th = simulate_linear(BIZJET, t, {"elevator": I.doublet(t, amplitude=np.radians(-1), start=2, width=1)},
                         name="bizjet doublet")
    with matplotlib.rc_context(matplotlib.rcParamsDefault):
        matplotlib.rcParams["font.family"] = "DejaVu Sans"
        fig = time_history_plot(th)          # the default size: 7.5 in wide, 1.25 in a panel
        actual = tmp_path / "time_history_bizjet.png"
        fig.savefig(actual, dpi=60)
    expected = BASELINE / "time_history_bizjet.png"
    if os.environ.get("PHUGOID_UPDATE_BASELINE"):
        BASELINE.mkdir(exist_ok=True)
        expected.write_bytes(actual.read_bytes())
    assert expected.exists(), "baseline image missing; run with PHUGOID_UPDATE_BASELINE=1"
    result = compare_images(str(expected), str(actual), tol=8)
    assert result is None, result


def test_cli_plot_poles_and_shapes(tmp_path, capsys):
    from phugoid.cli.main import main

    out = tmp_path / "poles.png"
    assert main(["plot", "poles", "boeing747", "--condition", "cruise_high", "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    shapes = tmp_path / "shapes.svg"
    assert main(["plot", "shapes", "xv5a", "-c", "m06_sl", "--axes", "lateral", "--out", str(shapes)]) == 0
    assert shapes.read_text().lstrip().startswith("<?xml")
    capsys.readouterr()
    assert main(["plot", "shapes", "xv5a", "-c", "m06_sl", "--out", str(shapes)]) == 0   # every axis (issue 15)
    assert sorted(p.name for p in tmp_path.glob("shapes_*.svg")) == ["shapes_lateral.svg", "shapes_longitudinal.svg"]
    assert main(["plot", "poles", "boeing747", "-c", "cruise_high", "--out", str(tmp_path / "p.xyz")]) == 2
    assert "unknown file type '.xyz'" in capsys.readouterr().err    # refused before any work


def test_cli_simulate_plot(tmp_path):
    from phugoid.cli.main import main

    png = tmp_path / "response.png"
    assert main(["simulate", "boeing747", "-c", "cruise_high", "--maneuver", "b747-study-4", "--plot", str(png)]) == 0
    assert png.stat().st_size > 1000


def test_decimate_keeps_each_columns_extremes_and_draws_the_same_line():
    """M4 decimation (Jugel et al. 2014): per interval the first, last, smallest and largest sample,
    in order; the decimated 12,001-sample line differs from the full one only by antialiasing."""
    import io

    from matplotlib.figure import Figure
    from PIL import Image

    from phugoid.plotting._common import decimate

    rng = np.random.default_rng(1)
    t = np.linspace(0.0, 300.0, 12001)
    y = np.sin(t / 7) + 0.3 * np.sin(3.1 * t) + np.where(rng.random(t.size) < 0.002, rng.normal(0, 2, t.size), 0)
    td, yd = decimate(t, y, 1024)
    assert 2 * 1024 <= td.size <= 4 * 1024
    idx = np.searchsorted(t, td)
    assert np.all(np.diff(idx) > 0) and np.array_equal(t[idx], td) and np.array_equal(y[idx], yd)
    edges = np.linspace(t[0], t[-1], 1025)
    for k in range(0, 1024, 37):        # every 37th interval: its extremes and ends are kept
        sel = (t >= edges[k]) & (t < edges[k + 1])
        kept = (td >= edges[k]) & (td < edges[k + 1])
        assert yd[kept].min() == y[sel].min() and yd[kept].max() == y[sel].max()
        assert td[kept][0] == t[sel][0] and td[kept][-1] == t[sel][-1]
    short_t, short_y = decimate(t[:3000], y[:3000], 1024)   # fewer than 4 samples a column: unchanged
    assert short_t.size == 3000
    assert decimate(t, y, None)[0].size == t.size

    def pixels(tt, yy):
        fig = Figure(figsize=(4.2, 2.7))
        ax = fig.add_subplot()
        ax.plot(tt, yy, lw=1.2)
        ax.set_xlim(0, 300)
        ax.set_ylim(-4, 4)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=90)
        return np.asarray(Image.open(buf).convert("RGB"), dtype=float)

    rms = np.sqrt(np.mean((pixels(t, y) - pixels(td, yd)) ** 2))
    assert rms < 4.0, rms


def test_overlay_plot_decimates_long_lines_only_in_view(b747):
    t, de = I.b747_study_maneuver("b747-study-1")
    th = simulate_linear(b747, t, {"elevator": de})
    full = overlay_plot([th], ["alpha"], decimate_to=None)
    dec = overlay_plot([th], ["alpha"])
    n_full = len(_visible_axes(full)[0].get_lines()[0].get_xdata())
    n_dec = len(_visible_axes(dec)[0].get_lines()[0].get_xdata())
    assert n_full == t.size and n_dec < n_full
    zoom = overlay_plot([th], ["alpha"], t_range=(0.0, 20.0))       # a zoomed panel keeps its detail
    x = _visible_axes(zoom)[0].get_lines()[0].get_xdata()
    assert x.min() <= 0.0 and 20.0 <= x.max() < 21.0
    assert np.array_equal(x, t[: x.size])
