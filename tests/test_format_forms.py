"""The alternative input forms of the aircraft file (issue 15) give the models of the forms they replace.

For each form, the same aircraft written in the new form and in an existing one gives the same
state matrices to 1e-12 relative: an algebraic identity (each conversion is exact), not a
validation.  Published cases, where one is at hand, are named in their tests; bad input is refused
with one line naming the key(s).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import phugoid
from phugoid.core import derivative_forms as DF
from phugoid.core.linear import LON_KEYS, body_to_stability_lat
from phugoid.errors import DataError
from phugoid.io import schema_forms as F

# A small SI jet in form a (as tests/test_loader_bad_input.py), body-axis inertias, alpha 2 deg,
# with alpha-dot drag and lateral controls so that every derivative family is exercised.
HEAD = """\
name = "myjet"
units = "SI"
source = "test file"

[geometry]
S = 511.0
c = 8.324
b = 59.64

[conditions.cruise]
altitude = 12192.0
mach = 0.8
alpha_deg = 2.0
mass = 2.83176e5
Ix = 2.47e7
Iy = 4.49e7
Iz = 6.74e7
Ixz = -2.12e6
"""
FORM_A = HEAD + """coefficients = { CL = 0.654, CD = 0.0430 }

[conditions.cruise.nondimensional]
CL_u = 0.0
CD_u = 0.0
Cm_u = 0.0
CTx_u = -0.086
CL_alpha = 4.92
CD_alpha = 0.22
Cm_alpha = -1.033
CL_alphadot = 5.91
Cm_alphadot = -6.31
CD_alphadot = 0.4
CL_q = 5.45
Cm_q = -20.7
CL_de = 0.3
Cm_de = -1.2
CY_beta = -0.9
CY_r = 0.3
Cl_beta = -0.16
Cn_beta = 0.16
Cl_p = -0.34
Cn_p = -0.026
Cl_r = 0.13
Cn_r = -0.28
Cl_da = 0.013
Cn_da = 0.0018
CY_dr = 0.12
Cl_dr = 0.008
Cn_dr = -0.09
"""


def load(tmp_path, text, name="ac.toml"):
    p = tmp_path / name
    p.write_text(text)
    return phugoid.load_aircraft(p)


def table(header, d, **options):
    """A TOML table ``[header]`` with the options and the numbers of ``d`` (full precision)."""
    lines = [f"[{header}]"] + [f'{k} = "{v}"' for k, v in options.items()]
    return "\n".join(lines + [f"{k} = {float(v)!r}" for k, v in d.items()]) + "\n"


def refused(tmp_path, text, *must, key=None):
    with pytest.raises(DataError) as err:
        load(tmp_path, text)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(str(tmp_path)), msg
    if key is not None:
        assert f"key '{key}'" in msg, msg
    for m in must:
        assert m in msg, (m, msg)
    return msg


def assert_same_models(a, b, *, lon=True, lat=True):
    """The same A and B (every model form) to 1e-12 of the largest entry."""
    pairs = []
    if lon:
        pairs += [(phugoid.longitudinal_model(x, "cruise", form=f) for x in (a, b)) for f in ("stability", "body")]
    if lat:
        pairs += [(phugoid.lateral_model(x, "cruise", form=f) for x in (a, b)) for f in ("v", "fifth")]
    for ma, mb in pairs:
        assert ma.states == mb.states and ma.inputs == mb.inputs
        assert ma.B.shape == mb.B.shape
        for X, Y in ((ma.A, mb.A), (ma.B, mb.B)):
            if X.size:
                assert np.max(np.abs(X - Y)) <= 1e-12 * np.max(np.abs(X)), (X, Y)


@pytest.fixture
def jet(tmp_path):
    """The form-a jet and its absolute SI dimensional derivatives (stability axes)."""
    ac = load(tmp_path, FORM_A, "form_a.toml")
    return ac, phugoid.dimensional_derivatives(ac, "cruise")


def _split(d):
    lon = {k: v for k, v in d.items() if k[0] in "XZM"}
    return lon, {k: v for k, v in d.items() if k[0] in "YLN"}


# --- CD_alphadot (form a) ------------------------------------------------------------------------
def test_cd_alphadot_gives_x_wdot(jet):
    ac, d = jet
    c = ac.condition("cruise")
    # Roskam Part I Table 5.1 (by analogy with Z_alphadot): X_alphadot = -qS c C_D_alphadot/(2 U1), X_wdot = X_alphadot/U1
    assert d["Xw_dot"] == pytest.approx(-c.qbar * 511.0 * 8.324 * 0.4 / (2 * c.V * c.V), rel=1e-14)


def test_form_a_and_form_b_agree_with_cd_alphadot(tmp_path, jet):
    ac, d = jet
    b = load(tmp_path, HEAD + table("conditions.cruise.dimensional", d))
    assert_same_models(ac, b)


# --- Nelson's alpha/beta-based dimensional derivatives --------------------------------------------
def test_alpha_beta_keys_are_u0_times_the_w_v_keys(tmp_path, jet):
    ac, d = jet
    V = ac.condition("cruise").V
    alt = {a: d[w] * V for a, w in DF.ALPHA_BETA.items() if w in d}   # Nelson: Z_alpha = u0 Z_w ...
    rest = {k: v for k, v in d.items() if k not in DF.ALPHA_BETA.values()}
    assert {"Z_alpha", "M_alphadot", "Y_beta", "L_beta", "N_beta"} <= set(alt)
    b = load(tmp_path, HEAD + table("conditions.cruise.dimensional", {**rest, **alt}))
    assert_same_models(ac, b)


#: Nelson (1998), Examples 4.3 and 5.3, the Navion's state matrices as printed on pp. 158 and 199,
#: as transcribed in huynguyen2909/Navion-linear-model (nelson_reference.py), one of the two
#: transcriptions examples/navion.toml cites, the entries as printed (text: the printed digits count).
#: Longitudinal (u, w, q, theta) [ft, s, rad]; lateral (beta, p, r, phi); the last rows are 0, 1.
NELSON_LON = [["-0.045", "0.036", "0.0", "-32.2"], ["-0.369", "-2.02", "176.0", "0.0"],
              ["0.0019", "-0.0396", "-2.948", "0.0"]]
NELSON_LAT = [["-0.254", "0.0", "-1.0", "0.182"], ["-16.02", "-8.40", "2.19", "0.0"],
              ["4.488", "-0.350", "-0.760", "0.0"]]
#: exact printed entries (g, u0 and the kinematic -1), not rounded
EXACT = {"-32.2", "176.0", "-1.0", "0.0"}
#: Nelson's published roots, as in tests/test_examples.py::test_own_aircraft (same transcription)
NELSON_ROOTS = {"short_period": -2.50 + 2.59j, "phugoid": -0.0171 + 0.213j, "dutch_roll": -0.487 + 2.335j,
                "roll": -8.435 + 0j, "spiral": -0.00877 + 0j}
NAVION_HEAD = """\
name = "navion_nelson"
units = "imperial"
source = "Nelson (1998) pp. 158 and 199, as transcribed (see tests/test_format_forms.py)"

[geometry]
S = 184.0
c = 5.7
b = 33.4

[conditions.cruise]
altitude = 0.0
V = 176.0
rho = 0.002378
weight = 2750.0
g = 32.2
inertia_axes = "stability"
Ix = 1048.0
Iy = 3000.0
Iz = 3530.0
Ixz = 0.0
"""


def _nelson_keys():
    """Nelson's per-unit-mass alpha/beta-based derivatives from his printed matrices [ft, s, rad].

    The q row of the printed longitudinal matrix holds M + M_wdot Z (Z_q = Z_wdot = 0 in his
    example): it is split with M_alphadot = C_m_alphadot (c/2u0) Q S c/I_y from Appendix B's
    C_m_alphadot = -4.36 (as examples/navion.toml transcribes it), Nelson's formula.
    """
    u0 = 176.0
    Q = 0.5 * 0.002378 * u0 ** 2
    M_ad = -4.36 * (5.7 / (2 * u0)) * Q * 184.0 * 5.7 / 3000.0
    Mwd = M_ad / u0
    (xu, xw, _, _), (zu, zw, _, _), (mu, mw, mq, _) = (map(float, r) for r in NELSON_LON)
    lon = {"Xu": xu, "X_alpha": u0 * xw, "Zu": zu, "Z_alpha": u0 * zw, "Mu": mu - Mwd * zu,
           "M_alpha": u0 * (mw - Mwd * zw), "M_alphadot": M_ad, "Mq": mq - Mwd * u0}
    (yb, _, _, _), (lb, lp, lr, _), (nb, np_, nr, _) = (map(float, r) for r in NELSON_LAT)
    lat = {"Y_beta": u0 * yb, "L_beta": lb, "Lp": lp, "Lr": lr, "N_beta": nb, "Np": np_, "Nr": nr}
    return lon, lat


def _rounding_bound(printed, last, root):
    """First-order worst case of the change of ``root`` (an eigenvalue of the printed matrix) when every
    rounded printed entry moves by half a unit in its last printed digit."""
    A = np.array([[float(x) for x in r] for r in printed] + [last])
    lam = np.linalg.eigvals(A)
    lam0 = lam[np.argmin(np.abs(lam - root))]
    total = 0.0
    for i, row in enumerate(printed):
        for j, x in enumerate(row):
            if x in EXACT:
                continue
            B = A.copy()
            B[i, j] += 0.5 * 10.0 ** -len(x.split(".")[1])
            mu = np.linalg.eigvals(B)
            total += abs(mu[np.argmin(np.abs(mu - lam0))] - lam0)
    return total


def test_navion_in_nelsons_keys_reproduces_his_roots(tmp_path):
    lon, lat = _nelson_keys()
    # no alpha_deg: the inertias are stability-axis (Nelson's), so the trim alpha is not needed
    ac = load(tmp_path, NAVION_HEAD + table("conditions.cruise.dimensional", {**lon, **lat}, per_unit="mass"))
    lon_m, lat_m = phugoid.longitudinal_model(ac, "cruise"), phugoid.lateral_model(ac, "cruise")
    # the model has the printed lateral entries (and g/u0 = 0.18295 where Nelson prints 0.182)
    assert lat_m.states == ("beta", "p", "r", "phi")
    assert lat_m.A[:3, :3] == pytest.approx(np.array(NELSON_LAT, dtype=float)[:, :3], abs=1e-12)
    lon_modes, lat_modes = phugoid.find_modes(lon_m), phugoid.find_modes(lat_m)
    # Tolerance: 2 % of |root| as tests/test_examples.py::test_own_aircraft, plus the first-order worst
    # case of the root's change when each printed entry moves by half a unit in its last printed digit
    # (the spiral is that sensitive: about 1.6 % of its root).
    for name, ref in NELSON_ROOTS.items():
        found = lon_modes if name in ("short_period", "phugoid") else lat_modes
        root = complex(found[name].eigenvalues[0])
        lonlat = (NELSON_LON, [0, 0, 1, 0]) if name in ("short_period", "phugoid") else (NELSON_LAT, [0, 1, 0, 0])
        assert abs(root - ref) <= 0.02 * abs(ref) + _rounding_bound(*lonlat, ref), (name, root, ref)


def test_navion_nelson_keys_equal_the_w_v_keys(tmp_path):
    lon, lat = _nelson_keys()
    u0 = 176.0
    wv = {DF.ALPHA_BETA.get(k, k): (v / u0 if k in DF.ALPHA_BETA else v) for k, v in {**lon, **lat}.items()}
    a = load(tmp_path, NAVION_HEAD + table("conditions.cruise.dimensional", {**lon, **lat}, per_unit="mass"), "a.toml")
    b = load(tmp_path, NAVION_HEAD + table("conditions.cruise.dimensional", wv, per_unit="mass"), "b.toml")
    assert_same_models(a, b)


# --- primed lateral derivatives ------------------------------------------------------------------
def test_primed_hand_checked():
    # Ix = 2, Iz = 4, Ixz = 1, L = 3, N = 5: p_dot = (Iz L + Ixz N)/(Ix Iz - Ixz^2) = 17/7,
    # r_dot = (Ixz L + Ix N)/7 = 13/7 (Etkin & Reid eq. 4.9,19 solved by hand)
    Lp, Np = DF.primed(3.0, 5.0, Ix=2.0, Iz=4.0, Ixz=1.0)
    assert (Lp, Np) == (pytest.approx(17 / 7, rel=1e-15), pytest.approx(13 / 7, rel=1e-15))
    assert DF.unprimed(17 / 7, 13 / 7, Ix=2.0, Iz=4.0, Ixz=1.0) == (pytest.approx(3.0), pytest.approx(5.0))


def test_primed_rows_are_the_p_and_r_rows_of_the_model(tmp_path, jet):
    # a 2x2 check: with stability-axis inertias, the (p, r) x (p, r) block of the v-form A is
    # [[L'_p, L'_r], [N'_p, N'_r]] as given, whatever the inertias
    ac, d = jet
    lon, lat = _split(d)
    primed = {"Lv_prime": -0.02, "Nv_prime": 0.003, "Lp_prime": -1.1, "Lr_prime": 0.4, "Np_prime": -0.05,
              "Nr_prime": -0.2}
    head = HEAD.replace('Ix = ', 'inertia_axes = "stability"\nIx = ')
    m = phugoid.lateral_model(load(tmp_path, head + table("conditions.cruise.dimensional",
                                                          {**{k: lat[k] for k in ("Yv",)}, **primed})), "cruise",
                              form="v")
    assert m.A[1:3, 1:3] == pytest.approx(np.array([[-1.1, 0.4], [-0.05, -0.2]]), rel=1e-14)


def test_primed_form_equals_unprimed(tmp_path, jet):
    ac, d = jet
    lon, lat = _split(d)
    Ix, Iy, Iz, Ixz = ac.condition("cruise").stability_inertias()   # the derivatives' axes
    primed = {k: v for k, v in lat.items() if k[0] == "Y"}
    for x in DF.LATERAL_VARIABLES:
        if f"L{x}" in lat:
            primed[f"L{x}_prime"], primed[f"N{x}_prime"] = DF.primed(lat[f"L{x}"], lat[f"N{x}"], Ix=Ix, Iz=Iz, Ixz=Ixz)
    primed["L_beta_prime"] = primed.pop("Lv_prime") * ac.condition("cruise").V   # beta-based, Nelson's u0 factor
    b = load(tmp_path, HEAD + table("conditions.cruise.dimensional", {**lon, **primed}))
    assert_same_models(ac, b)


# --- Cook's nondimensional derivatives -----------------------------------------------------------
def _cook(ac, d):
    c = ac.condition("cruise")
    g = ac.geometry
    f = DF.cook_factors(rho=c.rho, V=c.V, S=g.S, c=g.c, b=g.b)
    return {k: v / f[k] for k, v in d.items()}


def test_cook_relations_to_roskam_hand_checked(jet):
    # Cook's normalisation: Mq = C_m_q/2 (q c/V against q c/2V), Zw = -(C_L_alpha + C_D1), Lv = C_l_beta,
    # Lp = C_l_p/2, Yv = C_Y_beta, M_de = C_m_de
    ac, d = jet
    cook = _cook(ac, d)
    assert cook["Mq"] == pytest.approx(-20.7 / 2, rel=1e-13)
    assert cook["Zw"] == pytest.approx(-(4.92 + 0.0430), rel=1e-13)
    assert cook["Lv"] == pytest.approx(-0.16, rel=1e-13)
    assert cook["Lp"] == pytest.approx(-0.34 / 2, rel=1e-13)
    assert cook["Yv"] == pytest.approx(-0.9, rel=1e-13)
    assert cook["M_de"] == pytest.approx(-1.2, rel=1e-13)


def test_cook_stability_axes_equal_roskam(tmp_path, jet):
    ac, d = jet
    b = load(tmp_path, HEAD + table("conditions.cruise.nondimensional", _cook(ac, d), axes="stability"))
    assert b.condition("cruise").form == "dimensional"
    assert_same_models(ac, b)


def test_cook_body_axes_equal_stability_axes(tmp_path, jet):
    # body-axis data made by rotating the stability-axis derivatives through -alpha0 (Cook's appendix
    # transformation, inverted); the loader keeps them in body axes and the model turns the state space
    # into stability axes (core.linear.body_to_stability_lon/lat): two independent routes.  Without
    # alpha-dot derivatives here (their rotation needs u-dot ones: see the u-dot tests).
    ac, d = jet
    quasi = {k: v for k, v in d.items() if not k.endswith("_dot")}
    ref = load(tmp_path, HEAD + table("conditions.cruise.dimensional", quasi), "ref.toml")
    body = DF.rotate_derivatives(quasi, -ac.condition("cruise").alpha0)
    assert body["Zu"] != pytest.approx(quasi["Zu"])
    b = load(tmp_path, HEAD + table("conditions.cruise.nondimensional", _cook(ac, body), axes="body"))
    assert b.condition("cruise").derivative_axes == "body"
    assert_same_models(ref, b)
    c = load(tmp_path, HEAD + table("conditions.cruise.dimensional", body, axes="body"), "dim_body.toml")
    assert_same_models(c, b)


def test_rotation_round_trip_and_cook_formula():
    d = {"Xu": 1.0, "Xw": 2.0, "Zu": 3.0, "Zw": 4.0, "Mu": 5.0, "Mw": 6.0, "Lp": 7.0, "Lr": 8.0, "Np": 9.0,
         "Nr": 10.0, "Xq": 11.0, "Zq": 12.0, "Mq": 13.0}
    e = 0.3
    r = DF.rotate_derivatives(d, e)
    c, s = math.cos(e), math.sin(e)
    # Cook's appendix (body to wind axes): Xu' = Xu cos^2 + (Xw + Zu) sin cos + Zw sin^2; Mq unchanged
    assert r["Xu"] == pytest.approx(c * c * 1.0 + s * c * (2.0 + 3.0) + s * s * 4.0, rel=1e-15)
    assert r["Mq"] == 13.0
    back = DF.rotate_derivatives(r, -e)
    assert all(back[k] == pytest.approx(v, rel=1e-14) for k, v in d.items())


# --- u-dot derivatives (body-axis dimensional form) ----------------------------------------------
UDOT = pytest.mark.skipif("Xu_dot" not in LON_KEYS, reason="core/linear.py does not read u-dot derivatives yet")


@UDOT
def test_body_axis_form_with_udot_equals_stability_axes(tmp_path, jet):
    # the stability-axis alpha-dot derivatives (Z_wdot, M_wdot, X_wdot) rotated into body axes need
    # X_udot, Z_udot, M_udot there; with them the body-axis file gives the stability-axis models
    ac, d = jet
    body = DF.rotate_derivatives(d, -ac.condition("cruise").alpha0)
    assert body["Mu_dot"] != 0.0 and body["Zu_dot"] != 0.0
    b = load(tmp_path, HEAD + table("conditions.cruise.dimensional", body, axes="body"))
    assert_same_models(ac, b)


def test_udot_refused_or_taken(tmp_path, jet):
    ac, d = jet
    lon, _ = _split(d)
    text = HEAD + table("conditions.cruise.dimensional", {**lon, "Mu_dot": -1.0e4})
    if "Xu_dot" in LON_KEYS:
        m = phugoid.longitudinal_model(load(tmp_path, text), "cruise", form="stability")
        m0 = phugoid.longitudinal_model(load(tmp_path, HEAD + table("conditions.cruise.dimensional", lon), "b.toml"),
                                        "cruise", form="stability")
        # q_dot = (... + M_udot u_dot)/Iy: the q row changes by M_udot (u row)/Iy
        assert m.A[2] == pytest.approx(m0.A[2] + (-1.0e4) * m0.A[0] / 4.49e7, rel=1e-12, abs=1e-15)
    else:
        refused(tmp_path, text, "u-dot", key="Mu_dot")


# --- matrices with their axes and angle convention -----------------------------------------------
def _matrix_table(ax, model, **options):
    rows = ",\n  ".join("[" + ", ".join(repr(float(x)) for x in r) + "]" for r in model.A)
    brows = ",\n  ".join("[" + ", ".join(repr(float(x)) for x in r) + "]" for r in model.B)
    opts = "".join(f'{k} = {v!r}\n'.replace("'", '"') for k, v in options.items())
    units = "" if "angles" in options else f"state_units = {list(model.state_units)!r}\n".replace("'", '"')
    return (f"[conditions.cruise.matrix.{ax}]\n{opts}states = {list(model.states)!r}\n".replace("'", '"') + units
            + f"inputs = {list(model.inputs)!r}\n".replace("'", '"') + f"A = [\n  {rows}]\nB = [\n  {brows}]\n")


MATRIX_HEAD = HEAD.split("mass =")[0]


def test_body_axis_matrix_equals_stability_matrix(tmp_path, jet):
    ac, _ = jet
    lon_b = phugoid.longitudinal_model(ac, "cruise", form="body")
    lat_s = phugoid.lateral_model(ac, "cruise", form="fifth")
    cond = ac.condition("cruise")
    T = body_to_stability_lat(cond.alpha0, cond.gamma0)
    Ti = np.linalg.inv(T)
    lat_b = type(lat_s)(Ti @ lat_s.A @ T, Ti @ lat_s.B, lat_s.states, lat_s.state_units, lat_s.inputs,
                        lat_s.input_units, axes="lateral")
    m = load(tmp_path, MATRIX_HEAD + _matrix_table("longitudinal", lon_b, axes="body")
             + _matrix_table("lateral", lat_b, axes="body"))
    lon = phugoid.longitudinal_model(m, "cruise", form="stability")
    lon0 = phugoid.longitudinal_model(ac, "cruise", form="stability")
    lat = phugoid.lateral_model(m, "cruise", form="fifth")
    for X, Y in ((lon.A, lon0.A), (lon.B, lon0.B), (lat.A, lat_s.A), (lat.B, lat_s.B)):
        assert np.max(np.abs(X - Y)) <= 1e-12 * np.max(np.abs(Y))


def test_matrix_in_degrees_declared_once(tmp_path, jet):
    ac, _ = jet
    lon = phugoid.longitudinal_model(ac, "cruise", form="napolitano")      # (u, alpha, q, theta) [m/s, rad ...]
    D = np.array([1.0, 180 / math.pi, 180 / math.pi, 180 / math.pi])       # to m/s, deg, deg/s, deg
    deg = type(lon)(D[:, None] * lon.A / D[None, :], D[:, None] * lon.B * math.pi / 180, lon.states,
                    ("m/s", "deg", "deg/s", "deg"), lon.inputs, ("deg",), axes="longitudinal")
    m = load(tmp_path, MATRIX_HEAD + _matrix_table("longitudinal", deg, angles="deg"))
    got = phugoid.longitudinal_model(m, "cruise", form="napolitano")
    for X, Y in ((got.A, lon.A), (got.B, lon.B)):
        assert np.max(np.abs(X - Y)) <= 1e-12 * np.max(np.abs(Y))


# --- alpha_deg optional with stability-axis inertias -----------------------------------------------
def test_alpha_optional_with_stability_inertias(tmp_path):
    # without alpha the body axes are taken along the stability axes (alpha0 = 0), as for form c
    text = FORM_A.replace("alpha_deg = 2.0\n", "").replace("Ix = ", 'inertia_axes = "stability"\nIx = ')
    ac = load(tmp_path, text)
    assert ac.condition("cruise").alpha0 == 0.0
    ref = load(tmp_path, text.replace("mach = 0.8", "mach = 0.8\nalpha_deg = 0.0"), "ref.toml")
    assert_same_models(ac, ref)


# --- bad input ---------------------------------------------------------------------------------
def test_two_forms_of_one_derivative_refused(tmp_path, jet):
    ac, d = jet
    lon, lat = _split(d)
    V = ac.condition("cruise").V
    msg = refused(tmp_path, HEAD + table("conditions.cruise.dimensional", {**lon, "Z_alpha": lon["Zw"] * V}),
                  "'Zw'", "'Z_alpha'", "not both", key="Z_alpha")
    assert "two forms" in msg
    refused(tmp_path, HEAD + table("conditions.cruise.dimensional", {**lat, "Nr_prime": -0.2}),
            "'Nr'", "'Nr_prime'", "not both", key="Nr_prime")
    unprimed_but_lp = {k: v for k, v in lat.items() if k != "Lp"}
    refused(tmp_path, HEAD + table("conditions.cruise.dimensional", {**unprimed_but_lp, "Lp_prime": -1.1}),
            "'Lp_prime' (primed)", "'Lv' (unprimed)", "all primed or all unprimed", key="Lv")
    refused(tmp_path, HEAD + table("conditions.cruise.nondimensional", {"Xu": -0.02, "CL_alpha": 4.9},
                                   axes="body"), "'Xu'", "'CL_alpha'", "not both", key="CL_alpha")


@pytest.mark.parametrize("where, option, value", [
    ("dimensional", "axes", "wind"), ("nondimensional", "axes", "wind"), ("matrix", "axes", "earth"),
    ("matrix", "angles", "grad"),
])
def test_unknown_axes_or_angle_convention(tmp_path, jet, where, option, value):
    ac, d = jet
    lon, _ = _split(d)
    if where == "dimensional":
        text = HEAD + table("conditions.cruise.dimensional", lon, **{option: value})
    elif where == "nondimensional":
        text = HEAD + table("conditions.cruise.nondimensional", _cook(ac, lon), **{option: value})
    else:
        text = MATRIX_HEAD + _matrix_table("longitudinal", phugoid.longitudinal_model(ac, "cruise"),
                                           **{option: value})
    refused(tmp_path, text, "expected one of", repr(value), key=option)


def test_alpha_missing_with_body_inertias_says_why(tmp_path):
    refused(tmp_path, FORM_A.replace("alpha_deg = 2.0\n", ""), "trim angle of attack", "body-axis inertias",
            "inertia_axes", key="alpha_deg")


def test_alpha_missing_with_body_axis_data_says_why(tmp_path, jet):
    ac, d = jet
    head = HEAD.replace("alpha_deg = 2.0\n", "").replace("Ix = ", 'inertia_axes = "stability"\nIx = ')
    refused(tmp_path, head + table("conditions.cruise.dimensional", d, axes="body"), "trim angle of attack",
            "body-axis derivatives", key="alpha_deg")
    lon_b = phugoid.longitudinal_model(ac, "cruise", form="body")
    refused(tmp_path, MATRIX_HEAD.replace("alpha_deg = 2.0\n", "") + _matrix_table("longitudinal", lon_b, axes="body"),
            "trim angle of attack", "body-axis", key="alpha_deg")


def test_cook_needs_its_axes(tmp_path, jet):
    ac, d = jet
    lon, _ = _split(d)
    refused(tmp_path, HEAD + table("conditions.cruise.nondimensional", _cook(ac, lon)), "Cook", "axes", key="axes")


def test_alpha_keys_refused_in_body_axes(tmp_path, jet):
    ac, d = jet
    lon, _ = _split(d)
    V = ac.condition("cruise").V
    body = {**{k: v for k, v in lon.items() if k != "Zw"}, "Z_alpha": lon["Zw"] * V}
    refused(tmp_path, HEAD + table("conditions.cruise.dimensional", body, axes="body"), "stability-axis", "'Zw'",
            key="Z_alpha")


@pytest.mark.parametrize("typo, meant", [("Z_alfa", "Z_alpha"), ("Lp_primed", "Lp_prime"), ("M_alpha_dot", None)])
def test_misspelt_keys_still_caught(tmp_path, jet, typo, meant):
    ac, d = jet
    lon, lat = _split(d)
    msg = refused(tmp_path, HEAD + table("conditions.cruise.dimensional", {**lon, typo: 1.0}), "unknown key", key=typo)
    if meant:
        assert f"did you mean '{meant}'" in msg


def test_format_doc_lists_every_new_key():
    import pathlib

    text = (pathlib.Path(__file__).resolve().parents[1] / "docs" / "aircraft-format.md").read_text()
    for tbl in (F.DIM_ALT_LON, F.DIM_ALT_LAT, F.DIM_PRIMED, F.NONDIM_AXES, F.COOK_LON, F.COOK_LAT, F.MATRIX_OPTIONS):
        for key in tbl:
            assert f"`{key}`" in text, key
