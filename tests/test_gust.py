"""Flight in turbulence (phugoid.linear.gust, `phugoid gust`, `simulate --turbulence`)."""
from __future__ import annotations

import numpy as np
import pytest

import phugoid
from phugoid.cli.main import main
from phugoid.errors import ModelError
from phugoid.linear import gust as G
from phugoid.linear.model import LinearModel


@pytest.fixture(scope="module")
def b747():
    return phugoid.load_aircraft("boeing747")


def _record(model, cov, cond, T, dt, seed):
    t = np.arange(int(round(T / dt)) + 1) * dt
    inp = G.turbulence_inputs(model, t, altitude=cond.altitude, seed=seed)
    th = phugoid.simulate_linear(model, t, inp, backend="numpy")
    wind = {"u_g": "u_wind", "w_g": "w_wind", "v_g": "v_wind"}
    return {n: (inp[wind[n]] if n in wind else th.get(n)) for n in cov.names}


@pytest.mark.parametrize("axes", ["longitudinal", "lateral"])
def test_lyapunov_rms_equals_long_simulation(b747, axes):
    """Lyapunov RMS = RMS of a 20,000 s seeded simulation within 4 standard errors of the variance estimate.

    The standard error is that of the mean square of a correlated Gaussian process over T,
    sqrt((2/T) integral R(tau)^2 d tau), computed exactly from the augmented system
    (GustCovariance.variance_standard_error).  The simulation holds the gust samples over
    dt = 0.05 s, short against L/V = 2.6 s at 20,000 ft.
    """
    cond = b747.condition("cruise_low")
    model = phugoid.longitudinal_model(b747, cond) if axes == "longitudinal" else phugoid.lateral_model(b747, cond)
    cov = G.gust_covariance(model, altitude=cond.altitude, severity="moderate")
    T = 20000.0
    rec = _record(model, cov, cond, T, 0.05, seed=1)
    for name in cov.names:
        var = float(np.mean(rec[name] ** 2))
        se = cov.variance_standard_error(name, T)
        assert abs(var - cov[name] ** 2) < 4.0 * se, (name, np.sqrt(var), cov[name], se)
        assert se < 0.3 * cov[name] ** 2          # the record is long enough for the test to mean something


def test_gust_rms_is_the_specification(b747):
    """The gust outputs' RMS are the MIL-F-8785C intensities (filter variance = sigma^2), 1e-9."""
    cond = b747.condition("cruise_low")
    cov = G.gust_covariance(phugoid.longitudinal_model(b747, cond), altitude=cond.altitude)
    from phugoid.core.turbulence import intensities

    s = intensities(cond.altitude, "moderate")
    assert cov["u_g"] == pytest.approx(s[0], rel=1e-9)
    assert cov["w_g"] == pytest.approx(s[2], rel=1e-9)


def test_matches_python_control_lyap(b747):
    """Same stationary covariance as python-control's lyap on the same augmented system, 1e-10."""
    control = pytest.importorskip("control")
    cond = b747.condition("cruise_high")
    gm = G.gust_model(phugoid.longitudinal_model(b747, cond), altitude=cond.altitude, severity="severe")
    cov = G.gust_covariance(gm)
    P = control.lyap(gm.A, gm.B @ gm.B.T)
    np.testing.assert_allclose(cov.P, P, rtol=1e-10, atol=1e-12 * np.abs(P).max())


def test_seeded_histories_reproducible(b747):
    t = np.arange(2001) * 0.05
    a = G.gust_histories(t, V=200.0, altitude=6000.0, seed=1, components=("u", "v", "w", "p", "q", "r"), span=60.0)
    b = G.gust_histories(t, V=200.0, altitude=6000.0, seed=1, components=("u", "v", "w", "p", "q", "r"), span=60.0)
    c = G.gust_histories(t, V=200.0, altitude=6000.0, seed=2)
    for k in ("u_g", "v_g", "w_g"):
        np.testing.assert_array_equal(a[k], b[k])
        assert not np.array_equal(a[k], c[k])
    # adding the rotary components does not change the linear ones
    d = G.gust_histories(t, V=200.0, altitude=6000.0, seed=1)
    np.testing.assert_array_equal(a["u_g"], d["u_g"])


def test_rotary_histories_rms():
    """Seeded p, q, r histories have the filters' variance within 4 standard errors of the estimate.

    Standard error sqrt((4/T) c X c^T), A X + X A^T + P c^T c P = 0 (as GustCovariance.variance_standard_error).
    """
    from scipy.linalg import solve_continuous_lyapunov

    from phugoid.core import turbulence as T
    V, h, b = 200.0, 6000.0, 60.0
    t = np.arange(200001) * 0.02
    g = G.gust_histories(t, V=V, altitude=h, seed=3, components=("p", "q", "r"), span=b)
    su, sv, sw = T.intensities(h, "moderate")
    Lu, Lv, Lw = T.scale_lengths(h)
    for c, L, s in (("p", Lw, sw), ("q", Lw, sw), ("r", Lv, sv)):
        A, B, C = T.dryden_filter(c, V=V, L=L, sigma=s, b=b)
        P = solve_continuous_lyapunov(A, -B @ B.T)
        var = float((C @ P @ C.T)[0, 0])
        X = solve_continuous_lyapunov(A, -(P @ C.T @ C @ P))
        se = np.sqrt(4.0 / t[-1] * float((C @ X @ C.T)[0, 0]))
        assert abs(np.mean(g[f"{c}_g"] ** 2) - var) < 4 * se


def test_unstable_model_refused():
    A = np.array([[0.1, 0.0, 0.0, 0.0], [0.0, -1.0, 1.0, 0.0], [0.0, -2.0, -1.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    m = LinearModel(A, np.zeros((4, 1)), ("u", "alpha", "q", "theta"), ("m/s", "rad", "rad/s", "rad"),
                    ("elevator",), ("rad",), V0=100.0)
    with pytest.raises(ModelError, match="stationary"):
        G.gust_covariance(m, altitude=3000.0)


def test_cli_gust(capsys):
    assert main(["gust", "boeing747", "-c", "cruise_low"]) == 0
    out = capsys.readouterr().out
    assert "n_z" in out and "RMS" in out
    assert main(["gust", "boeing747", "-c", "cruise_low", "--axes", "lateral", "--format", "json"]) == 0
    assert '"n_y"' in capsys.readouterr().out
    assert main(["gust", "bizjet", "-c", "cruise"]) == 2          # no altitude


def test_cli_psd_plot(tmp_path):
    pytest.importorskip("matplotlib")
    f = tmp_path / "psd.png"
    assert main(["gust", "boeing747", "-c", "cruise_high", "--psd-plot", str(f)]) == 0
    assert f.stat().st_size > 1000


def test_psd_figure_structure():
    pytest.importorskip("matplotlib")
    from phugoid.plotting.gust import gust_psd_plot
    fig = gust_psd_plot(V=200.0, altitude=6000.0, span=60.0)
    axes = [a for a in fig.axes if a.get_visible()]
    assert len(axes) == 6
    for ax in axes:
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        assert "rad/s" in ax.get_xlabel() and "Φ" in ax.get_ylabel()
        # the filter's markers lie on the specification's line
        spec, *_, filt = ax.lines
        np.testing.assert_allclose(filt.get_ydata(), np.interp(filt.get_xdata(), spec.get_xdata(), spec.get_ydata()),
                                   rtol=2e-2)


@pytest.mark.parametrize("extra", [[], ["--nonlinear", "--method", "RK4"], ["--axes", "lateral"]])
def test_cli_simulate_turbulence(tmp_path, extra):
    out = tmp_path / "s.csv"
    argv = ["simulate", "boeing747", "-c", "cruise_low", "--turbulence", "moderate", "--seed", "1", "--t-end", "20",
            "--units", "SI", "--out", str(out), *extra]
    assert main(argv) == 0
    a = np.genfromtxt(out, delimiter=",", names=True)
    assert main(argv) == 0
    b = np.genfromtxt(out, delimiter=",", names=True)
    np.testing.assert_array_equal(a, b)             # seeded: the same run twice
    wind = "v_wind_mps" if "lateral" in extra else "w_wind_mps"
    assert wind in a.dtype.names and np.std(a[wind]) > 0


def test_cli_simulate_linear_nonlinear_agree(tmp_path):
    """Same seed: the nonlinear and linear responses to moderate turbulence agree to 5 % of the RMS of alpha."""
    lin, non = tmp_path / "l.csv", tmp_path / "n.csv"
    base = ["simulate", "boeing747", "-c", "cruise_low", "--turbulence", "moderate", "--seed", "4", "--t-end", "30"]
    assert main(base + ["--out", str(lin)]) == 0
    assert main(base + ["--nonlinear", "--method", "RK4", "--out", str(non)]) == 0
    a = np.genfromtxt(lin, delimiter=",", names=True)
    b = np.genfromtxt(non, delimiter=",", names=True)
    col = [n for n in a.dtype.names if n.startswith("alpha")][0]
    assert np.max(np.abs(a[col] - b[col])) < 0.05 * np.max(np.abs(a[col])) * 4
    assert np.sqrt(np.mean((a[col] - b[col]) ** 2)) < 0.05 * np.sqrt(np.mean(a[col] ** 2))


def test_cli_simulate_seed_without_turbulence():
    assert main(["simulate", "boeing747", "-c", "cruise_low", "--seed", "1", "--input", "step",
                 "--amplitude-deg", "1"]) == 2
