"""Linear simulation: exact ZOH recursion, derived outputs, winds, TimeHistory export."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import phugoid
from phugoid.core import inputs as I
from phugoid.core.lsim import lsim_zoh, zoh_discretize, zoh_simulate
from phugoid.errors import DataError, ModelError, PhugoidError
from phugoid.linear.model import LinearModel
from phugoid.linear.response import initial_condition_responses, simulate_linear
from phugoid.linear.timehistory import TimeHistory

# Stengel business jet, hybrid states (V, gamma, q, alpha), Stengel (2012), bizjet slide
F = np.array([[-0.0185, -9.8067, 0, 0], [0.0019, 0, 0, 1.2709],
              [0, 0, -1.2794, -7.9856], [-0.0019, 0, 1, -1.2709]])
G = np.array([[0, 4.6645], [0, 0], [-9.069, 0], [0, 0]])
BIZJET = LinearModel(F, G, ("V", "gamma", "q", "alpha"), ("m/s", "rad", "rad/s", "rad"),
                     ("elevator", "throttle"), ("rad", "-"), form="hybrid", name="bizjet")

HAVE_NUMBA = True
try:
    import numba  # noqa: F401
except ImportError:  # pragma: no cover
    HAVE_NUMBA = False
BACKENDS = ["numpy"] + (["numba"] if HAVE_NUMBA else [])


def _rel_close(ours, ref, rel=1e-10):
    """|ours - ref| <= rel * max|ref| column by column (relative to each signal's size)."""
    ours, ref = np.asarray(ours), np.asarray(ref)
    scale = np.max(np.abs(ref), axis=0)
    scale = np.where(scale > 0, scale, 1.0)
    err = np.max(np.abs(ours - ref), axis=0) / scale
    assert np.all(err <= rel), f"relative error {err.max():.3e} > {rel:g}"


@pytest.fixture(scope="module")
def b747():
    ac = phugoid.load_aircraft("boeing747")
    return phugoid.longitudinal_model(ac, "cruise_high")


# ---------------------------------------------------------------------------
# core recursion against scipy.signal.lsim (ZOH)
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
def test_lsim_zoh_matches_scipy_lsim(backend):
    """Validation: scipy.signal.lsim with interp=False (zero-order hold), same
    discretisation; bizjet model, random two-channel input, nonzero x0; 1e-10 relative."""
    t = np.arange(12001) * 0.025
    rng = np.random.default_rng(1)
    u = rng.standard_normal((t.size, 2)) * [0.02, 0.1]
    x0 = np.array([1.0, 0.01, -0.02, 0.03])
    _, _, x_ref = scipy.signal.lsim((F, G, np.eye(4), np.zeros((4, 2))), u, t, X0=x0, interp=False)
    _rel_close(lsim_zoh(F, G, u, t, x0, backend=backend), x_ref)


@pytest.mark.parametrize("backend", BACKENDS)
def test_lsim_zoh_outputs_and_feedthrough(backend):
    """Validation: scipy.signal.lsim (interp=False) with C and D; 1e-10 relative."""
    t = np.arange(2001) * 0.01
    u = I.doublet(t, amplitude=0.05, start=1.0, width=0.5)[:, None] * [1.0, -2.0]
    C = np.array([[0, 1.0, 0, -1.0], [1.0, 0, 0.5, 0]])
    D = np.array([[0.3, 0.0], [0.0, 1.0]])
    _, y_ref, _ = scipy.signal.lsim((F, G, C, D), u, t, interp=False)
    _rel_close(lsim_zoh(F, G, u, t, C=C, D=D, backend=backend), y_ref)


@pytest.mark.parametrize("backend", BACKENDS)
def test_batch_equals_single_runs(backend):
    t = np.arange(3001) * 0.02
    Ad, Bd = zoh_discretize(F, G[:, :1], 0.02)
    rng = np.random.default_rng(2)
    U = rng.standard_normal((7, t.size, 1))
    X0 = rng.standard_normal((7, 4))
    Xb = zoh_simulate(Ad, Bd, U, X0, backend=backend)
    assert Xb.shape == (7, t.size, 4)
    for k in range(7):
        _rel_close(Xb[k], zoh_simulate(Ad, Bd, U[k], X0[k], backend="numpy"), rel=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_defective_matrix_double_integrator(backend):
    """Validation: the double integrator x1'' = u (a Jordan block, no eigenvector
    basis) has x1 = t^2/2, x2 = t for a unit step; exact for ZOH; 1e-12 relative."""
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    t = np.arange(1001) * 0.01
    x = lsim_zoh(A, B, np.ones((t.size, 1)), t, backend=backend)
    _rel_close(x, np.column_stack([t ** 2 / 2, t]), rel=1e-12)


def test_no_input_free_response():
    """Validation: free response x(t) = expm(A t) x0 (definition); 1e-10 relative."""
    t = np.arange(601) * 0.01
    x0 = np.array([0.0, 0.0, 0.1, 0.0])
    x = lsim_zoh(F, np.zeros((4, 0)), np.zeros((t.size, 0)), t, x0)
    ref = np.array([scipy.linalg.expm(F * tk) @ x0 for tk in t])
    _rel_close(x, ref)


def test_lsim_errors():
    t = np.arange(11) * 0.1
    with pytest.raises(DataError, match="constant step"):
        lsim_zoh(F, G, np.zeros((11, 2)), np.r_[t[:-1], 2.0])
    with pytest.raises(DataError, match="11 samples"):
        lsim_zoh(F, G, np.zeros((10, 2)), t)
    with pytest.raises(DataError, match="finite"):
        lsim_zoh(F, G, np.full((11, 2), np.nan), t)
    with pytest.raises(DataError, match="backend"):
        lsim_zoh(F, G, np.zeros((11, 2)), t, backend="fortran")
    with pytest.raises(DataError, match="x0"):
        lsim_zoh(F, G, np.zeros((11, 2)), t, np.zeros(3))


_ONE_RUN = ("import sys, numpy as np; from phugoid.linear.response import simulate_linear; "
            "from phugoid.linear.model import LinearModel; "
            "m = LinearModel(np.array([[-1.0]]), np.array([[1.0]]), ('x',), ('m',), ('elevator',), ('rad',)); "
            "t = np.arange(12001) * 0.025; th = simulate_linear(m, t, {{'elevator': np.ones(t.size)}}{kw}); ")


def test_single_run_imports_neither_numba_nor_scipy_signal():
    """backend="numpy" (the fallback, and the choice of a caller who wants no start-up cost)
    imports neither numba nor scipy.signal, and says it ran numpy."""
    code = (_ONE_RUN.format(kw=", backend='numpy'")
            + "assert th.backend == 'numpy', th.backend; "
            "assert 'numba' not in sys.modules, 'numba imported'; "
            "assert 'scipy.signal' not in sys.modules, 'scipy.signal imported'")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_single_run_auto_uses_numba_when_installed_and_says_so():
    """backend="auto" runs the compiled kernel when numba is installed (its result says
    "numba"), else numpy; neither imports scipy.signal."""
    code = (_ONE_RUN.format(kw="")
            + f"assert th.backend == {'numba' if HAVE_NUMBA else 'numpy'!r}, th.backend; "
            + "assert 'scipy.signal' not in sys.modules, 'scipy.signal imported'")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr


def test_single_run_auto_without_numba_runs_numpy():
    """Where numba cannot be imported, backend="auto" runs numpy (and says so); backend="numba"
    raises a DataError naming the extra to install."""
    code = ("import sys; sys.modules['numba'] = None; "
            + _ONE_RUN.format(kw="")
            + "assert th.backend == 'numpy', th.backend; "
            "from phugoid.errors import DataError\n"
            "try:\n    simulate_linear(m, t, {'elevator': 1.0}, backend='numba')\n"
            "except DataError as e:\n    assert 'phugoid[fast]' in str(e)\n"
            "else:\n    raise SystemExit('no error')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


# ---------------------------------------------------------------------------
# simulate_linear on real models
# ---------------------------------------------------------------------------

def test_747_b747_study_response_matches_lsim(b747):
    """Validation: scipy.signal.lsim (interp=False) on the 747 cruise-high model
    and Gehlot et al. (2019) manoeuvre 1 (single doublet impulse); 1e-10 relative."""
    t, de = I.b747_study_maneuver("b747-study-1")
    th = simulate_linear(b747, t, {"elevator": de})
    B = b747.B[:, [b747.input_index("elevator")]]
    _, _, x_ref = scipy.signal.lsim((b747.A, B, np.eye(4), np.zeros((4, 1))), de, t, interp=False)
    _rel_close(th.states, x_ref)
    assert th.input_names[:1] == ("elevator",)
    np.testing.assert_array_equal(th.get("elevator"), de)


def test_step_steady_state_equals_dc_gain():
    """Validation: final-value theorem, x_ss = -A^-1 B u for a stable model
    (bizjet, elevator step); after 2000 s the slowest mode (sigma = -8.43e-3/s,
    Stengel (2012), bizjet slide) has decayed to 5e-8, so tolerance 1e-6 relative. The
    whole history also equals the closed form A^-1 (expm(A t) - I) B u, 1e-9."""
    t = np.arange(40001) * 0.05
    th = simulate_linear(BIZJET, t, {"elevator": np.full(t.size, 0.01)})
    dc = -np.linalg.solve(F, G[:, 0]) * 0.01
    np.testing.assert_allclose(th.states[-1], dc, rtol=1e-6, atol=1e-6 * np.abs(dc).max())
    for k in (100, 1000, 20000):
        ref = np.linalg.solve(F, (scipy.linalg.expm(F * t[k]) - np.eye(4)) @ G[:, 0]) * 0.01
        np.testing.assert_allclose(th.states[k], ref, rtol=1e-9, atol=1e-9 * np.abs(dc).max())


def test_doublet_steady_state_is_zero(b747):
    """Validation: a doublet ends at zero input, so x_ss = -A^-1 B * 0 = 0
    (final-value theorem); 747 cruise-high, 3000 s (phugoid T1/2 = 21 s); 1e-9 of the peak."""
    t = np.arange(30001) * 0.1
    de = I.doublet(t, amplitude=np.radians(-2.0), start=5.0, width=1.0)
    th = simulate_linear(b747, t, {"elevator": de})
    peak = np.max(np.abs(th.states), axis=0)
    assert np.all(np.abs(th.states[-1]) <= 1e-9 * peak)


def test_throttle_step_dc_gain_with_throttle_input():
    """Validation: final-value theorem for the second input (bizjet throttle); 1e-6."""
    t = np.arange(40001) * 0.05
    th = simulate_linear(BIZJET, t, {"throttle": 0.1})
    dc = -np.linalg.solve(F, G[:, 1]) * 0.1
    np.testing.assert_allclose(th.states[-1], dc, rtol=1e-6, atol=1e-6 * np.abs(dc).max())


def test_initial_condition_responses():
    """Stengel's four unit initial conditions (Stengel (2012)/001) on the 0-6 s scale."""
    t = np.arange(601) * 0.01
    res = initial_condition_responses(BIZJET, t)
    assert len(res) == 4
    for k, h in enumerate(res):
        expected = np.zeros(4)
        expected[k] = 1.0
        np.testing.assert_array_equal(h.states[0], expected)
        _rel_close(h.states[-1], scipy.linalg.expm(F * 6.0) @ expected, rel=1e-10)
    assert "V=1 m/s" in res[0].name


def test_short_period_block_is_a_submodel():
    """The 2nd-order approximation simulates like any model (overlay use)."""
    sp = BIZJET.submodel(("q", "alpha"))
    t = np.arange(601) * 0.01
    h = simulate_linear(sp, t, {"elevator": I.step(t, amplitude=-0.01, start=0.5)})
    assert h.state_names == ("q", "alpha") and h.output_names == ()


# ---------------------------------------------------------------------------
# derived outputs
# ---------------------------------------------------------------------------

def test_derived_outputs_consistent_with_states(b747):
    """Validation: definitions (Stengel Stengel (2014a): n_z = (V/g)(q - alpha_dot);
    gamma = theta - alpha; h_dot = V gamma; n_z at x ahead adds x q_dot / g),
    checked against central differences and trapezoidal integration of the
    simulated states; free response (smooth), dt = 0.01 s, tolerance 1e-4 of the peak."""
    dt = 0.01
    t = np.arange(6001) * dt
    x_ahead = 20.0
    th = simulate_linear(b747, t, x0={"alpha": 0.01, "u": 1.0}, nz_x=x_ahead)
    V0, g = b747.V0, b747.g
    a, q, theta = th["alpha"], th["q"], th["theta"]
    gamma = th["gamma"]
    np.testing.assert_allclose(gamma, theta - a, rtol=0, atol=1e-15)
    adot = np.gradient(a, dt, edge_order=2)
    nz_ref = V0 / g * (q - adot)
    nz = th["n_z"]
    assert np.max(np.abs(nz - nz_ref)[1:-1]) <= 1e-4 * np.max(np.abs(nz))
    qdot = np.gradient(q, dt, edge_order=2)
    dnz = th["n_z_x"] - nz
    assert np.max(np.abs(dnz - x_ahead / g * qdot)[1:-1]) <= 1e-4 * np.max(np.abs(dnz))
    h_ref = np.concatenate([[0.0], np.cumsum((gamma[1:] + gamma[:-1]) / 2) * dt]) * V0
    assert np.max(np.abs(th["h"] - h_ref)) <= 1e-4 * np.max(np.abs(th["h"]))
    assert th.unit("n_z") == "g" and th.unit("h") == "m"


def test_nz_jumps_with_elevator_step(b747):
    """Validation: n_z = (V/g)(q - alpha_dot) has a direct elevator term, so an
    elevator step gives n_z(0) = -(V0/g) B[alpha, elevator] de at once (Stengel,
    Stengel (2014a): n_z = (V_N/g)(L_alpha/V_N alpha + L_dE/V_N dE)); 1e-12 relative."""
    t = np.arange(101) * 0.01
    de = 0.01
    th = simulate_linear(b747, t, {"elevator": np.full(t.size, de)}, outputs=("n_z",))
    b_alpha = b747.B[b747.state_index("alpha"), b747.input_index("elevator")]
    assert th["n_z"][0] == pytest.approx(-b747.V0 / b747.g * b_alpha * de, rel=1e-12)


def test_forms_agree_alpha_from_w(b747):
    """The same 747 condition in the stability form (u, w, q, theta): alpha
    derived as w/V0 equals the napolitano-form state; 1e-9 relative."""
    ac = phugoid.load_aircraft("boeing747")
    stab = phugoid.longitudinal_model(ac, "cruise_high", form="stability")
    t, de = I.b747_study_maneuver("b747-study-3")
    h1 = simulate_linear(b747, t, {"elevator": de})
    h2 = simulate_linear(stab, t, {"elevator": de})
    for name in ("alpha", "theta", "q", "n_z", "h"):
        _rel_close(h2[name], h1[name], rel=1e-9)


# ---------------------------------------------------------------------------
# wind inputs
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("wind, state, scale", [("u_wind", "u", 1.0), ("alpha_wind", "alpha", 1.0),
                                                ("w_wind", "alpha", None)])
def test_constant_wind_equals_initial_air_relative_offset(b747, wind, state, scale):
    """Validation: with L = -A[:, u] and L = -A[:, alpha] (Stengel Stengel (2012):
    df/dV_wind = -df/dV, df/dalpha_wind = -df/dalpha), a wind step w0 from t = 0
    is the free response of the air-relative state x - w0 e_state from
    x(0) = 0: x(t) = w0 e + expm(A t)(-w0 e); 1e-10 relative."""
    t = np.arange(4001) * 0.05
    w0 = 2.0 if wind != "alpha_wind" else 0.01
    th = simulate_linear(b747, t, {wind: np.full(t.size, w0)})
    eq = w0 if scale else w0 / b747.V0
    e = np.zeros(4)
    e[b747.state_index(state)] = eq
    free = simulate_linear(b747, t, x0=-e)
    _rel_close(th.states, free.states + e)
    assert wind in th.input_names


def test_wind_errors(b747):
    t = np.arange(11) * 0.1
    with pytest.raises(ModelError, match="beta_wind"):
        simulate_linear(b747, t, {"beta_wind": 0.01})
    with pytest.raises(ModelError, match="no input 'aileron'"):
        simulate_linear(b747, t, {"aileron": 0.01})


# ---------------------------------------------------------------------------
# TimeHistory
# ---------------------------------------------------------------------------

def test_csv_columns_and_units(b747, tmp_path):
    t, de = I.b747_study_maneuver("b747-study-1")
    th = simulate_linear(b747, t[:401], {"elevator": de[:401]})
    for units, ucol, f in (("SI", "u_mps", 1.0), ("imperial", "u_ftps", 1 / 0.3048)):
        path = tmp_path / f"r_{units}.csv"
        th.to_csv(path, units=units)
        header = path.read_text().splitlines()[0].split(",")
        assert header[0] == "t_s"
        for col in ("alpha_deg", "theta_deg", "q_degps", ucol, "de_deg", "gamma_deg", "nz_g"):
            assert col in header, col
        data = np.loadtxt(path, delimiter=",", skiprows=1)
        assert data.shape == (401, len(header))
        np.testing.assert_allclose(data[:, header.index("alpha_deg")], np.degrees(th["alpha"]), rtol=1e-9,
                                   atol=1e-12)
        np.testing.assert_allclose(data[:, header.index(ucol)], th["u"] * f, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(data[:, header.index("de_deg")], de[:401] * 180 / np.pi, rtol=1e-9)
    assert "h_ft" in th.columns("imperial") and "h_m" in th.columns("SI")
    with pytest.raises(DataError, match="units"):
        th.columns("metric")


def test_time_history_is_immutable_and_exports():
    t = np.arange(11) * 0.1
    th = simulate_linear(BIZJET, t, {"elevator": 0.01})
    with pytest.raises(ValueError):
        th.states[0, 0] = 1.0
    with pytest.raises(AttributeError):
        th.name = "x"
    d = th.to_dict()
    assert d["states"]["alpha"]["unit"] == "rad" and len(d["t"]) == 11
    assert "throttle" in d["inputs"] and d["inputs"]["elevator"]["values"][0] == 0.01
    assert "alpha" in repr(th) and "11 samples" in repr(th)
    assert th.peak("elevator") == (0.01, 0.0)
    with pytest.raises(DataError, match="no variable"):
        th.get("beta")


def test_to_dataframe_needs_pandas_or_works():
    t = np.arange(11) * 0.1
    th = simulate_linear(BIZJET, t, {"elevator": 0.01})
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(PhugoidError, match="pandas"):
            th.to_dataframe()
    else:  # pragma: no cover - pandas not in the dev environment
        df = th.to_dataframe(units="imperial")
        assert list(df.columns)[:2] == ["t_s", "V_ftps"]


def test_simulate_errors():
    t = np.arange(11) * 0.1
    with pytest.raises(DataError, match="11 samples"):
        simulate_linear(BIZJET, t, {"elevator": np.zeros(5)})
    with pytest.raises(ModelError, match="unknown output"):
        simulate_linear(BIZJET, t, outputs=("mach",))
    with pytest.raises(ModelError, match="V0"):
        simulate_linear(BIZJET, t, outputs=("n_z",))       # the lecture gives no airspeed
    with pytest.raises(DataError, match="x0"):
        simulate_linear(BIZJET, t, x0=[1.0, 2.0])
    with pytest.raises(ModelError, match="no state"):
        simulate_linear(BIZJET, t, x0={"beta": 1.0})
    with pytest.raises(ModelError, match="LinearModel"):
        simulate_linear("bizjet", t)
    with pytest.raises(DataError, match="TimeHistory states"):
        TimeHistory(t=t, states=np.zeros((10, 1)), outputs=np.zeros((11, 0)), inputs=np.zeros((11, 0)),
                    state_names=("x",), state_units=("m",))


def test_nz_x_requires_distance(b747):
    t = np.arange(11) * 0.1
    with pytest.raises(ModelError, match="nz_x"):
        simulate_linear(b747, t, outputs=("n_z_x",))


# ---------------------------------------------------------------------------
# command line: phugoid simulate
# ---------------------------------------------------------------------------

def _cli(*argv):
    from phugoid.cli.main import main

    return main(list(argv))


def test_cli_simulate_doublet_csv(tmp_path, capsys):
    out = tmp_path / "results.csv"
    rc = _cli("simulate", "boeing747", "--condition", "cruise_high", "--input", "doublet", "--amplitude-deg", "2",
              "--start", "5", "--width", "1", "--t-end", "300", "--units", "SI", "--out", str(out))
    assert rc == 0
    header = out.read_text().splitlines()[0].split(",")
    assert header[:5] == ["t_s", "u_mps", "alpha_deg", "q_degps", "theta_deg"] and "de_deg" in header
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    assert data.shape[0] == 12001
    de = data[:, header.index("de_deg")]
    assert de.max() == pytest.approx(2.0) and de.min() == pytest.approx(-2.0)
    assert data[200, header.index("de_deg")] == pytest.approx(2.0)        # t = 5 s
    assert "alpha" in capsys.readouterr().out


def test_cli_simulate_maneuver_imperial_matches_library(tmp_path, b747):
    out = tmp_path / "m.csv"
    assert _cli("simulate", "boeing747", "-c", "cruise_high", "--maneuver", "b747-study-2", "--units", "imperial",
                "--out", str(out)) == 0
    header = out.read_text().splitlines()[0].split(",")
    assert "u_ftps" in header and "h_ft" in header
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    t, de = I.b747_study_maneuver("b747-study-2")
    np.testing.assert_allclose(data[:, 0], t, rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.radians(data[:, header.index("de_deg")]), de, rtol=1e-9, atol=1e-14)
    th = simulate_linear(b747, t, {"elevator": de})
    np.testing.assert_allclose(data[:, header.index("u_ftps")], th["u"] / 0.3048, rtol=1e-8,
                               atol=1e-9 * np.abs(th["u"]).max() / 0.3048)


def test_cli_simulate_input_csv_and_refusals(tmp_path, capsys):
    src = tmp_path / "pilot.csv"
    src.write_text("t_s,de_deg\n0,0\n2,-1\n3,1\n4,0\n")
    out = tmp_path / "r.csv"
    assert _cli("simulate", "boeing747", "-c", "cruise_high", "--input-csv", str(src), "--t-end", "20",
                "--out", str(out)) == 0
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    header = out.read_text().splitlines()[0].split(",")
    de = data[:, header.index("de_deg")]
    assert de[79] == 0 and de[80] == pytest.approx(-1.0) and de[120] == pytest.approx(1.0) and de[160] == 0
    before = src.read_text()
    capsys.readouterr()
    assert _cli("simulate", "boeing747", "-c", "cruise_high", "--input-csv", str(src), "--out", str(src)) == 2
    assert "refusing to overwrite" in capsys.readouterr().err and src.read_text() == before
    ac_file = tmp_path / "bj.toml"
    from phugoid.io.aircraft_toml import builtin_path

    ac_file.write_text(builtin_path("bizjet").read_text())
    before = ac_file.read_text()
    assert _cli("simulate", str(ac_file), "--input", "step", "--amplitude-deg", "1", "--out", str(ac_file)) == 2
    assert "aircraft file" in capsys.readouterr().err and ac_file.read_text() == before


@pytest.mark.parametrize("argv, match", [
    (("--input", "doublet"), "--amplitude-deg"),
    (("--input", "step", "--amplitude-deg", "1", "--control", "u_wind"), "--amplitude"),
    (("--maneuver", "b747-study-7"), "b747-study-1"),
    ((), "nothing to simulate"),
    (("--maneuver", "b747-study-1", "--input", "step"), "one of"),
    (("--x0", "beta=1"), "no state 'beta'"),
])
def test_cli_simulate_errors(argv, match, capsys):
    assert _cli("simulate", "boeing747", "-c", "cruise_high", *argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("phugoid: error:") and match in err and "Traceback" not in err


def test_cli_simulate_aircraft_errors_come_from_loader(capsys):
    assert _cli("simulate", "no_such_plane", "--maneuver", "b747-study-1") == 2
    assert "no built-in aircraft" in capsys.readouterr().err
    assert _cli("simulate", "boeing747", "-c", "cruise_mid", "--maneuver", "b747-study-1") == 2
    assert "unknown condition" in capsys.readouterr().err
