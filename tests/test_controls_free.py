"""Controls-free models (issue 6) against GE report R64FPD151, XV-5A (GE (1964)).

Inputs: the built-in ``xv5a`` (Tables 3.3, 3.4, 3.6 derivatives and inertias as for
Tables 3.8/3.11, plus the ``[controls]`` data: Table 3.5 hinge-moment derivatives,
Table 3.6 hinge inertias and gearing, section 6.3 areas and chords; every inferred
reading is listed in the data file's notes).  Published results, elastic airframe:

* Table 3.9, elevator free (6th-order longitudinal);
* Table 3.12, rudder free; Table 3.13, ailerons free (aileron following its tab).

Tolerances (issue 6): airframe roots 5 %, control-surface roots 10 %, on the real and
the imaginary part separately.  The dutch roll's phi/v_e [deg per ft/s] is compared at
10 %: it is printed to two significant digits (0.022 is +-2.3 % by rounding alone) and
the issue sets no tolerance for it.  Rows that the text's data cannot reproduce are
``xfail(strict=True)`` with the reason.
"""
import dataclasses

import numpy as np
import pytest

import phugoid
from phugoid.linear.controls_free import (controls_data, controls_free_model, free_lateral_model,
                                          free_longitudinal_model)
from phugoid.surfaces import Controls
from phugoid.core import controls_free as CF
from phugoid.errors import DataError, ModelError

PHUGOID_REASON = ("phugoid roots need the trim drag coefficient and dT/du (report Fig. 3.12), which the "
                  "text does not contain; the built-in data assume C_D1 = 0.025 and constant thrust, as "
                  "for Table 3.8 (tests/test_validation_xv5a.py). Not tuned.")
RUDDER_M08_SL_REASON = (
    "Table 3.12 M 0.8 sea level prints the controls-fixed dutch roll of Table 3.11 (-1.374 +- j4.909 vs "
    "-1.375 +- j4.913, phi/v_e unchanged), yet Table 3.5's rudder data (C_h_beta/C_h_delta = 0.173, "
    "C_n_dr = -0.037) float the rudder enough to raise the effective C_n_beta by about 11 % and the "
    "frequency by about 5 %, as the report itself shows at M 0.8 20,000 ft (3.719 -> 3.904). The data in "
    "the text do not reproduce this row; ours is -1.40 +- j5.20.")

# Table 3.9 (elevator free): per condition, (kind, root) with kind 'sp' (airframe), 'ph'
# (phugoid, xfail), 'elev' (control surface); complex roots as (sigma, omega_d).
TABLE_3_9 = {
    "m06_sl": [("sp", (-3.372, 1.822)), ("ph", (-0.0151, 0.0140)), ("elev", (-77.4, 100.70))],
    "m08_sl": [("sp", -5.669), ("sp", -2.996), ("ph", -0.220), ("ph", +0.0163), ("elev", (-103.7, 161.0))],
    "m06_20k": [("sp", (-1.742, 1.955)), ("ph", (-0.0064, 0.0625)), ("elev", (-38.3, 77.0))],
    "m08_20k": [("sp", (-2.335, 2.410)), ("ph", -0.139), ("ph", +0.0336), ("elev", (-51.3, 119.3))],
}
# Tables 3.12 / 3.13: dutch roll (sigma, omega_d), roll, spiral, surface (sigma, omega_d), phi/v_e
TABLE_3_12 = {"m06_sl": ((-1.109, 5.766), -6.947, +0.0030, (-35.96, 66.38), 0.064),
              "m08_sl": ((-1.374, 4.909), -9.690, +0.0120, (-46.73, 91.42), 0.023),
              "m06_20k": ((-0.573, 4.078), -3.515, +0.0029, (-17.78, 47.96), 0.119),
              "m08_20k": ((-0.721, 3.904), -4.930, +0.0114, (-23.12, 65.61), 0.022)}
TABLE_3_13 = {"m06_sl": ((-1.095, 5.597), -6.814, +0.0031, (-50.19, 171.1), 0.0673),
              "m08_sl": ((-1.376, 4.914), -9.587, +0.0127, (-66.78, 223.1), 0.0233),
              "m06_20k": ((-0.565, 3.961), -3.443, +0.0031, (-24.82, 118.2), 0.125),
              "m08_20k": ((-0.710, 3.720), -4.868, +0.0121, (-33.06, 154.4), 0.0251)}
AIRFRAME, SURFACE, PHI_VE = 0.05, 0.10, 0.10


@pytest.fixture(scope="module")
def ac():
    return phugoid.load_aircraft("xv5a")


@pytest.fixture(scope="module")
def elev_tables(ac):
    return {c: phugoid.find_modes(free_longitudinal_model(ac, c)) for c in TABLE_3_9}


@pytest.fixture(scope="module")
def lat_tables(ac):
    return {(c, s): phugoid.find_modes(free_lateral_model(ac, c, surfaces=(s,)))
            for c in TABLE_3_12 for s in ("rudder", "aileron")}


def _closest(vals, target):
    t = complex(*target) if isinstance(target, tuple) else complex(target, 0.0)
    return min(vals, key=lambda v: abs(v - t))


def _assert_root(lam, target, rel):
    if isinstance(target, tuple):
        assert lam.real == pytest.approx(target[0], rel=rel)
        assert abs(lam.imag) == pytest.approx(target[1], rel=rel)
    else:
        assert abs(lam.imag) < 1e-9 and lam.real == pytest.approx(target, rel=rel)


# --- Table 3.9 -----------------------------------------------------------------
_rows_3_9 = []
for _c, _rows in TABLE_3_9.items():
    for _k, _r in _rows:
        marks = [pytest.mark.xfail(strict=True, reason=PHUGOID_REASON)] if _k == "ph" else []
        _rows_3_9.append(pytest.param(_c, _k, _r, marks=marks, id=f"{_c}-{_k}-{_r}"))


@pytest.mark.parametrize("cname, kind, root", _rows_3_9)
def test_table_3_9_elevator_free(elev_tables, cname, kind, root):
    """XV-5A Table 3.9 (elastic airframe, elevator free), every root: short period 5 %,
    elevator 10 % (phugoid rows xfail, see PHUGOID_REASON)."""
    t = elev_tables[cname]
    lam = _closest(t.eigenvalues, root)
    _assert_root(lam, root, SURFACE if kind == "elev" else AIRFRAME)
    if kind == "elev":
        assert t["elevator"].eigenvalue == pytest.approx(lam)


def test_table_3_9_structure(elev_tables):
    """Table 3.9 / section 3.4.1: at M 0.8 sea level the short period becomes two real roots with
    the elevator free (T1/2 0.12 and 0.23 s); elsewhere it stays a pair; the phugoid is a pair at
    M 0.6 and two real roots (one unstable) at M 0.8."""
    t = elev_tables["m08_sl"]
    assert t.get("short_period") is None and t.get("phugoid") is None
    reals = sorted(m.eigenvalue.real for m in t.modes if m.name == "aperiodic")
    assert len(reals) == 4 and reals[0] < reals[1] < reals[2] < 0 < reals[3]
    fast = sorted((m for m in t.modes if m.name == "aperiodic"), key=lambda m: m.eigenvalue.real)[:2]
    assert [round(m.t_half_s, 2) for m in fast] == [0.12, 0.23]
    for c in ("m06_sl", "m06_20k", "m08_20k"):
        assert elev_tables[c]["short_period"].oscillatory
    for c in ("m06_sl", "m06_20k"):
        assert elev_tables[c]["phugoid"].stable
    reals = sorted(m.eigenvalue.real for m in elev_tables["m08_20k"].modes if m.name == "aperiodic")
    assert len(reals) == 2 and reals[0] < 0 < reals[1]


def test_elevator_mode_range_as_in_text(elev_tables):
    """Section 3.4.1: 'The elevator frequency varied from about 12 to 26 cycles per second ...
    the longest period was about 0.08 seconds. The longest time to damp to half amplitude was
    0.018 seconds.'  The cycles per second are damped frequencies (Table 3.9: 77.0 and
    161.0 rad/s are 12.3 and 25.6 c/s)."""
    e = [t["elevator"] for t in elev_tables.values()]
    f = sorted(m.wd / (2 * np.pi) for m in e)  # damped frequency, as the text's numbers are
    assert f[0] == pytest.approx(12, abs=0.5) and f[-1] == pytest.approx(26, abs=0.5)
    assert max(m.period_s for m in e) == pytest.approx(0.08, abs=0.005)
    assert max(m.t_half_s for m in e) == pytest.approx(0.018, abs=0.001)


# --- Tables 3.12 and 3.13 ---------------------------------------------------------
def _lat_params(table, surface):
    out = []
    for c in table:
        for what in ("dutch_roll", "roll", "spiral", surface, "phi_ve"):
            marks = []
            if surface == "rudder" and c == "m08_sl" and what == "dutch_roll":
                marks = [pytest.mark.xfail(strict=True, reason=RUDDER_M08_SL_REASON)]
            out.append(pytest.param(c, what, marks=marks, id=f"{c}-{what}"))
    return out


def _check_lat(t, row, surface, what):
    dr, roll, spiral, surf, phi_ve = row
    if what == "dutch_roll":
        _assert_root(t["dutch_roll"].eigenvalue, dr, AIRFRAME)
    elif what == "roll":
        _assert_root(t["roll"].eigenvalue, roll, AIRFRAME)
    elif what == "spiral":
        _assert_root(t["spiral"].eigenvalue, spiral, AIRFRAME)
    elif what == surface:
        _assert_root(t[surface].eigenvalue, surf, SURFACE)
    else:
        assert t["dutch_roll"].roll_slip_ratio_deg_per_ftps == pytest.approx(phi_ve, rel=PHI_VE)


@pytest.mark.parametrize("cname, what", _lat_params(TABLE_3_12, "rudder"))
def test_table_3_12_rudder_free(lat_tables, cname, what):
    """XV-5A Table 3.12 (elastic airframe, rudder free), every row: dutch roll, roll, spiral 5 %,
    rudder 10 %, phi/v_e 10 %."""
    _check_lat(lat_tables[(cname, "rudder")], TABLE_3_12[cname], "rudder", what)


@pytest.mark.parametrize("cname, what", _lat_params(TABLE_3_13, "aileron"))
def test_table_3_13_ailerons_free(lat_tables, cname, what):
    """XV-5A Table 3.13 (elastic airframe, ailerons free: aileron following its tab,
    d delta_a/d delta_t = -2.0), every row: airframe 5 %, aileron 10 %, phi/v_e 10 %.

    The aileron rows' printed omega_n and zeta (105.6 / 0.476 at M 0.6 SL) contradict the
    printed roots (|-50.19 + j171.1| = 178.3) and periods (0.037 s = 2 pi/171); the roots are
    compared.
    """
    _check_lat(lat_tables[(cname, "aileron")], TABLE_3_13[cname], "aileron", what)


def test_free_surfaces_change_airframe_as_report(ac, lat_tables):
    """Tables 3.11 -> 3.13: freeing the ailerons lowers the roll-mode root magnitude
    (-6.944 -> -6.814 at M 0.6 SL, -3.514 -> -3.443 at M 0.6 20 kft)."""
    for c in ("m06_sl", "m06_20k", "m08_20k"):
        fixed = phugoid.find_modes(phugoid.lateral_model(ac, c))["roll"].eigenvalue.real
        free = lat_tables[(c, "aileron")]["roll"].eigenvalue.real
        assert fixed < free < 0


# --- reductions to the controls-fixed model --------------------------------------
@pytest.mark.parametrize("form", ["napolitano", "stability", "body", "hybrid"])
def test_locked_elevator_is_controls_fixed(ac, form):
    """Locking the elevator (delta_e = delta_e_dot = 0) removes its two states: what is left is
    exactly the controls-fixed model, with its elevator column as the coupling column."""
    fixed = phugoid.longitudinal_model(ac, "m06_sl", form=form)
    free = free_longitudinal_model(ac, "m06_sl", form=form)
    assert free.states[:4] == fixed.states and free.states[4:] == ("delta_e", "delta_e_dot")
    np.testing.assert_allclose(free.A[:4, :4], fixed.A, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(free.A[:4, 4], fixed.B[:, fixed.input_index("elevator")], rtol=1e-12, atol=1e-14)
    assert np.all(free.A[:4, 5] == 0)


@pytest.mark.parametrize("surfaces", [("rudder",), ("aileron",), ("rudder", "aileron")])
@pytest.mark.parametrize("form", ["beta", "v"])
def test_locked_lateral_surfaces_are_controls_fixed(ac, surfaces, form):
    fixed = phugoid.lateral_model(ac, "m08_20k", form=form)
    free = free_lateral_model(ac, "m08_20k", surfaces=surfaces, form=form)
    assert free.n_states == 4 + 2 * len(surfaces)
    np.testing.assert_allclose(free.A[:4, :4], fixed.A, rtol=1e-12, atol=1e-12)
    for k, s in enumerate(surfaces):
        np.testing.assert_allclose(free.A[:4, 4 + 2 * k], fixed.B[:, fixed.input_index(s)], rtol=1e-12,
                                   atol=1e-14)


def _stiffened(ctl: Controls, name, factor):
    s = ctl.surfaces[name]
    d = dict(s.derivatives)
    d["Ch_delta"] = tuple(v * factor for v in d["Ch_delta"])
    d["Ch_deltadot"] = tuple(v * np.sqrt(factor) for v in d["Ch_deltadot"])
    surfaces = dict(ctl.surfaces)
    surfaces[name] = dataclasses.replace(s, derivatives=d)
    return dataclasses.replace(ctl, surfaces=surfaces)


@pytest.mark.parametrize("surface", ["elevator", "rudder", "aileron"])
def test_stiff_hinge_spring_recovers_fixed_roots(ac, surface):
    """A hinge spring 10^6 times stiffer locks the surface: the airframe roots tend to the
    controls-fixed ones (error ~ 1/stiffness)."""
    ctl = _stiffened(controls_data(ac), surface, 1e6)
    cond = "m06_20k"
    if surface == "elevator":
        fixed = phugoid.longitudinal_model(ac, cond)
    else:
        fixed = phugoid.lateral_model(ac, cond)
    free = controls_free_model(ac, cond, free=surface, controls=ctl)
    ev = free.eigenvalues()
    for lam in fixed.eigenvalues():
        near = ev[np.argmin(np.abs(ev - lam))]
        assert abs(near - lam) < 1e-3 * max(abs(lam), 1e-2)


def test_uncoupled_surface_adds_its_own_roots():
    """core: with no aerodynamic coupling (b = 0, h = d = c = 0) the augmented eigenvalues are the
    airframe's plus the roots of s^2 - H_deltadot s - H_delta."""
    rng = np.random.default_rng(3)
    A = rng.normal(size=(4, 4))
    B = np.zeros((4, 1))
    z = np.zeros(4)
    Aa, Ba = CF.augment(A, B, 0, z, z, z, -900.0, -24.0, inertia=0.2)
    got = np.sort_complex(np.linalg.eigvals(Aa))
    want = np.sort_complex(np.concatenate([np.linalg.eigvals(A), np.roots([1.0, 24.0, 900.0])]))
    np.testing.assert_allclose(got, want, rtol=1e-10)
    assert Ba.shape == (6, 1) and Ba[5, 0] == pytest.approx(1 / 0.2)


def test_core_augment_broadcasts_over_conditions(ac):
    """One call for a stack of conditions equals separate calls."""
    rng = np.random.default_rng(0)
    A = rng.normal(size=(3, 4, 4))
    B = rng.normal(size=(3, 4, 2))
    h, d, c = rng.normal(size=(3, 4)), rng.normal(size=(3, 4)), np.array([0, 0, 1.0, 0])
    Hd, Hdd = -np.array([100.0, 200, 300]), -np.array([5.0, 6, 7])
    Aa, Ba = CF.augment(A, B, 1, h, d, c, Hd, Hdd, inertia=0.5)
    for k in range(3):
        a1, b1 = CF.augment(A[k], B[k], 1, h[k], d[k], c, Hd[k], Hdd[k], inertia=0.5)
        np.testing.assert_allclose(Aa[k], a1)
        np.testing.assert_allclose(Ba[k], b1)


def test_hinge_rows_follow_report_definitions():
    """Appendix 6.4: H_delta = K C_h_delta, H_q = K c/(2U0) C_h_q, alpha terms divided by U0,
    K = q0 (S c)/I; tab: delta_a = G delta_t multiplies the airframe terms by G."""
    K = CF.hinge_constant(500.0, 2.0, 0.5, 0.25)
    assert K == pytest.approx(2000.0)
    ch = {"Ch_delta": -0.4, "Ch_deltadot": -4.0, "Ch_alpha": -0.03, "Ch_alphadot": -0.8, "Ch_q": -2.0}
    h, d, c, Hd, Hdd = CF.elevator_hinge_rows(ch, K=K, chord=0.5, U0=200.0, a=340.0)
    k = 0.5 / 400.0
    np.testing.assert_allclose(h, [0, K * -0.03 / 200, K * -2.0 * k, 0])
    np.testing.assert_allclose(d, [0, K * -0.8 * k / 200, 0, 0])
    np.testing.assert_allclose(c, [0, 0, 1, 0])
    assert Hd == pytest.approx(-800.0) and Hdd == pytest.approx(K * k * -4.0)
    tab = {"Ch_delta": -0.32, "Ch_deltadot": -4.07, "Ch_delta_a": 0.132, "Ch_deltadot_a": 0.91,
           "Ch_beta": -0.0048, "Ch_p": -3.18}
    h, d, c, Hd, Hdd = CF.lateral_hinge_rows(tab, K=K, chord=0.5, U0=200.0, axis="none", gearing=-2.0)
    np.testing.assert_allclose(h, [-2 * K * -0.0048 / 200, -2 * K * -3.18 * k, 0, 0])
    assert np.all(c == 0)
    assert Hd == pytest.approx(K * (-0.32 - 2 * 0.132)) and Hdd == pytest.approx(K * k * (-4.07 - 2 * 0.91))


# --- models, naming, inputs ----------------------------------------------------------
def test_free_models_name_surface_modes_and_inputs(ac):
    m = free_lateral_model(ac, "m06_sl", surfaces=("rudder", "aileron"))
    assert m.states[-4:] == ("delta_r", "delta_r_dot", "delta_a", "delta_a_dot")
    assert m.inputs == ("rudder_hinge_moment", "aileron_hinge_moment")
    assert m.input_units == ("N m", "N m")
    t = phugoid.find_modes(m)
    names = [x.name for x in t.modes]
    assert names.count("rudder") == 1 and names.count("aileron") == 1
    assert {"dutch_roll", "roll", "spiral"} <= set(names)
    e = free_longitudinal_model(ac, "m06_sl")
    assert e.inputs == ("elevator_hinge_moment",) and e.form == "napolitano+free-elevator"
    # the surface mode's eigenvector is normalised on the deflection
    assert t["rudder"].shape()["delta_r"][0] == pytest.approx(1.0)


def test_controls_fixed_models_unchanged_by_controls_data(ac):
    """Adding CL_de/Cm_de and [controls] must not move the controls-fixed roots of Table 3.8."""
    sp = phugoid.find_modes(phugoid.longitudinal_model(ac, "m06_sl"))["short_period"].eigenvalue
    assert sp.real == pytest.approx(-3.487, rel=0.003) and sp.imag == pytest.approx(2.555, rel=0.003)


def test_errors(ac, tmp_path):
    with pytest.raises(DataError, match="no \\[controls\\] table"):
        free_longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_high")
    with pytest.raises(ModelError, match="not a lateral control surface"):
        free_lateral_model(ac, "m06_sl", surfaces=("elevator",))
    with pytest.raises(ModelError, match="one axis"):
        controls_free_model(ac, "m06_sl", free=("elevator", "rudder"))
    with pytest.raises(ModelError, match="unknown form"):
        free_longitudinal_model(ac, "m06_sl", form="sixth")
    # Mach outside the tabulated hinge data
    c = dataclasses.replace(ac.condition("m06_sl"), name="m05", mach=0.5)
    with pytest.raises(ModelError, match="Mach 0.6 to 0.8"):
        free_longitudinal_model(ac, c)


# --- the [controls] table -----------------------------------------------------------
from phugoid.io.controls import parse_controls  # noqa: E402

ELEV = {"area": 10.0, "chord": 1.0, "inertia": 0.2, "mach": [0.5, 0.7], "Ch_delta": [-0.4, -0.5],
        "Ch_deltadot": -4.0}


def _parse(**surfaces):
    return parse_controls(surfaces, system="imperial", source="my.toml")


def test_controls_parse_units_and_interpolation():
    c = _parse(elevator=dict(ELEV))
    e = c.surfaces["elevator"]
    assert e.area == pytest.approx(10.0 * 0.3048 ** 2) and e.chord == pytest.approx(0.3048)
    assert e.inertia == pytest.approx(0.2 * 14.593902937206 * 0.3048 ** 2)
    d = e.at(0.6)
    assert d["Ch_delta"] == pytest.approx(-0.45) and d["Ch_deltadot"] == -4.0
    si = parse_controls({"elevator": dict(ELEV)}, system="SI", source="x").surfaces["elevator"]
    assert si.area == 10.0
    per_deg = {k: v for k, v in ELEV.items() if k != "Ch_delta"} | {"Ch_delta_per_deg": [-0.01, -0.01]}
    deg = _parse(elevator=per_deg)
    assert deg.surfaces["elevator"].at(0.5)["Ch_delta"] == pytest.approx(-0.01 * 180 / np.pi)


@pytest.mark.parametrize("surfaces, key, match", [
    ({"elevator": {**ELEV, "Ch_alfa": 0.1}}, "controls.elevator.Ch_alfa", "did you mean 'Ch_alpha'"),
    ({"elevator": {**ELEV, "Ch_beta": 0.1}}, "controls.elevator.Ch_beta", "unknown key"),
    ({"flap": {}}, "controls.flap", "unknown key"),
    ({"elevator": {k: v for k, v in ELEV.items() if k != "inertia"}}, "controls.elevator.inertia", "missing"),
    ({"elevator": {**ELEV, "Ch_delta": [-0.4]}}, "controls.elevator.Ch_delta", "expected 2 values"),
    ({"elevator": {**ELEV, "mach": [0.7, 0.5]}}, "controls.elevator.mach", "increasing"),
    ({"elevator": {**ELEV, "area": -1}}, "controls.elevator.area", "positive"),
    ({"elevator": {**ELEV, "area": "big"}}, "controls.elevator.area", "expected a number"),
    ({"elevator": {**ELEV, "gearing": 2.0}}, "controls.elevator.gearing", "unknown key"),
    ({"aileron": {**ELEV, "free": "tab"}}, "controls.aileron.gearing", "missing"),
    ({"aileron": {**ELEV, "Ch_delta_a": 0.1}}, "controls.aileron.Ch_delta_a", "only with free = 'tab'"),
    ({"aileron": {**ELEV, "free": "spring"}}, "controls.aileron.free", "expected one of"),
    ({"rudder": {**{k: v for k, v in ELEV.items() if k != "mach"}}}, "controls.rudder.Ch_delta", "needs the 'mach'"),
])
def test_controls_bad_input_is_one_line_error(surfaces, key, match):
    surfaces = {k: {kk: vv for kk, vv in v.items() if vv is not None} for k, v in surfaces.items()}
    with pytest.raises(DataError, match=match) as ei:
        _parse(**surfaces)
    msg = str(ei.value)
    assert "\n" not in msg and msg.startswith("my.toml") and f"key '{key}'" in msg


def test_controls_error_names_the_file(tmp_path, run_cli):
    text = phugoid.io.aircraft_toml.builtin_path("xv5a").read_text()
    p = tmp_path / "bad.toml"
    p.write_text(text.replace("Ch_alphadot = [-0.857", "Ch_alphadott = [-0.857"))
    code, out, err = run_cli("modes", str(p), "-c", "m06_sl", "--free", "elevator")
    assert code == 2 and "bad.toml" in err and "controls.elevator.Ch_alphadott" in err
    assert "did you mean 'Ch_alphadot'" in err and len(err.strip().splitlines()) == 1


# --- command line ----------------------------------------------------------------
def test_cli_free_surfaces(run_cli):
    code, out, _ = run_cli("modes", "xv5a", "-c", "m06_sl", "--free", "elevator", "--free", "aileron")
    assert code == 0
    assert "napolitano+free-elevator" in out and "beta+free-aileron" in out
    assert "\nelevator " in out and "\naileron " in out and "[free: elevator, aileron]" in out
    assert "deg per ft/s" in out and "rad per m/s" in out
    code, out, _ = run_cli("modes", "xv5a", "-c", "m06_sl", "--free", "rudder", "--format", "csv")
    rows = out.strip().splitlines()
    assert rows[0].endswith("roll_slip_deg_per_ftps,roll_slip_rad_per_mps")
    assert any(r.split(",")[3] == "rudder" for r in rows[1:])
    code, out, _ = run_cli("modes", "xv5a", "-c", "m06_sl", "--free", "elevator", "--format", "json")
    import json
    names = [m["name"] for m in json.loads(out)["longitudinal"]["modes"]]
    assert "elevator" in names


def test_cli_free_errors(run_cli):
    code, _, err = run_cli("modes", "xv5a", "-c", "m06_sl", "--free", "elevator", "--axes", "lateral")
    assert code == 2 and "needs the longitudinal axes" in err
    code, _, err = run_cli("modes", "boeing747", "-c", "cruise_high", "--free", "elevator")
    assert code == 2 and "no [controls] table" in err
    code, _, err = run_cli("modes", "xv5a", "-c", "m06_sl", "--free", "flap")
    assert code == 2


def test_format_doc_lists_every_controls_key():
    """docs/aircraft-format.md documents every key of [controls] (as tests/test_docs.py does for
    the rest of the file)."""
    import pathlib

    from phugoid.surfaces import RATIO_NAMES
    from phugoid.io import controls as C

    text = (pathlib.Path(__file__).resolve().parents[1] / "docs" / "aircraft-format.md").read_text()
    keys = set(C.SURFACE_KEYS) | {k for v in C.HINGE.values() for k in v} | set(C.AERO_KEYS) | set(RATIO_NAMES)
    for k in sorted(keys):
        assert f"`{k}`" in text, k
