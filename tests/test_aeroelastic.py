"""Aeroelastic corrections (issue 6): elastic/rigid ratios of GE report R64FPD151 (XV-5A,
GE (1964)) Tables 3.1 and 3.2, applied to derivatives by the expressions of its sections 3.1
and 3.2 (``phugoid.linear.aeroelastic``).

The report's rigid-airframe derivatives are plotted (Figs. 3.1-3.28), not tabulated, so the
tests use (a) the report's own statements about the effect of elasticity, (b) the elastic
Table 3.3/3.4 data turned back into rigid derivatives, checked against independent facts
(rigid derivatives depend on Mach only; Table 3.7's rigid short-period roots), and
(c) synthetic cases.
"""
import dataclasses
import math

import numpy as np
import pytest

import phugoid
from phugoid.linear.aeroelastic import (aeroelastic_data, correct_derivatives, elastic_aircraft, rigid_aircraft,
                                        static_margin)
from phugoid.surfaces import AeroelasticData, ElasticRatios
from phugoid.errors import DataError, ModelError

FT = 0.3048


@pytest.fixture(scope="module")
def ac():
    return phugoid.load_aircraft("xv5a")


@pytest.fixture(scope="module")
def rigid(ac):
    return rigid_aircraft(ac)


# --- the report's statements -----------------------------------------------------
def test_static_margin_change_quoted_in_section_3_1(ac, rigid):
    """Section 3.1: 'At a nominal flight condition (Mach 0.8 at 20,000 feet) the static margin is
    reduced from about -0.06 to -0.035 ... (Mach 0.8 at sea level) ... reduced from about -0.06 to
    -0.01.'  'About' is taken as +-0.01 for the rigid value, +-0.005 for the elastic ones."""
    for cname, elastic in (("m08_20k", -0.035), ("m08_sl", -0.01)):
        assert static_margin(ac.condition(cname)) == pytest.approx(elastic, abs=0.005)
        assert static_margin(rigid.condition(cname)) == pytest.approx(-0.06, abs=0.01)


def test_pitch_damping_reduction_quoted_in_section_3_1(ac, rigid):
    """Section 3.1: 'C_m_q and C_m_alphadot are both reduced approximately 25 % at Mach 0.8 at sea
    level and about 13 % at ... Mach 0.8 at 20,000 feet' (within 2 percentage points)."""
    for cname, cut in (("m08_sl", 0.25), ("m08_20k", 0.13)):
        for k in ("Cm_q", "Cm_alphadot"):
            r = ac.condition(cname).derivatives[k] / rigid.condition(cname).derivatives[k]
            assert 1 - r == pytest.approx(cut, abs=0.02)


def test_control_effectiveness_reduction_quoted_in_section_3_2(ac):
    """Section 3.2: 'rudder effectiveness C_n_dr was reduced by 18 % and the aileron effectiveness
    C_l_da by 27 % at the worst aeroelastic condition' (M 0.8, sea level), read from the tables
    as loaded (to the printed 3 digits)."""
    r = aeroelastic_data(ac).ratios.at(0.8, 0.0)
    assert 1 - r["VT_Cn_dr"] == pytest.approx(0.18, abs=0.005)
    assert 1 - r["MT_Cl_da"] == pytest.approx(0.27, abs=0.005)


def test_rigid_derivatives_depend_on_mach_only(rigid):
    """Cross-check of Tables 3.1-3.4 as read: the rigid clean-airplane derivatives 'are presented as
    functions of Mach number' (section 3.1), so the rigid values recovered from the sea-level and the
    20,000 ft elastic columns must agree.  3 % (the printed values have 2-3 digits: C_l_dr 0.012 is
    +-4 %); C_L_q, C_m_q 5 %, because treating them wholly as tail terms is our assumption (the
    report adds an M-T part whose size the text does not give)."""
    tol = {"CL_q": 0.05, "Cm_q": 0.05}
    for m in ("06", "08"):
        sl, hi = rigid.condition(f"m{m}_sl").derivatives, rigid.condition(f"m{m}_20k").derivatives
        for k in ("CL_alpha", "Cm_alpha", "CL_q", "Cm_q", "CL_alphadot", "Cm_alphadot", "CL_de", "Cm_de",
                  "CY_dr", "Cn_dr", "Cl_dr", "Cl_da", "Cl_p"):
            assert sl[k] == pytest.approx(hi[k], rel=tol.get(k, 0.03)), (m, k)


# Table 3.7 (rigid airframe, controls fixed): short-period roots (sigma, omega_d)
TABLE_3_7_SP = {"m06_sl": (-3.762, 3.608), "m08_sl": (-5.207, 4.981),
                "m06_20k": (-1.865, 2.652), "m08_20k": (-2.583, 3.683)}


@pytest.mark.parametrize("cname", list(TABLE_3_7_SP))
def test_table_3_7_rigid_short_period(rigid, cname):
    """XV-5A Table 3.7 (rigid airframe, controls fixed), short period, 5 %: the rigid derivatives
    recovered from the elastic Table 3.3 by the inverse of the report's expressions (M-T rows of
    Table 3.3, ratios of Tables 3.1 and 3.2) reproduce the report's rigid roots."""
    sp = phugoid.find_modes(phugoid.longitudinal_model(rigid, cname))["short_period"].eigenvalue
    sigma, wd = TABLE_3_7_SP[cname]
    assert sp.real == pytest.approx(sigma, rel=0.05)
    assert sp.imag == pytest.approx(wd, rel=0.05)


# --- the transformation ----------------------------------------------------------
def test_round_trip_and_immutability(ac, rigid):
    again = elastic_aircraft(rigid)
    for c in ac.conditions:
        for k, v in c.derivatives.items():
            assert again.condition(c.name).derivatives[k] == pytest.approx(v, rel=1e-12, abs=1e-15)
    assert aeroelastic_data(rigid).state == "rigid" and aeroelastic_data(again).state == "elastic"
    assert ac.condition("m06_sl").derivatives["Cm_alpha"] == -0.1205  # untouched
    with pytest.raises(ModelError, match="already elastic"):
        elastic_aircraft(ac)
    with pytest.raises(ModelError, match="already rigid"):
        rigid_aircraft(rigid)
    one = rigid_aircraft(ac, conditions="m06_sl")
    assert one.condition_names == ("m06_sl",)


def test_complete_model_derivatives_follow_report_expressions(rigid, ac):
    """*C_L_alpha(CM) = *C_L_alpha(M-T) + tail; *C_m_alpha(CM) = *C_m_alpha(M-T) - tail l_t/c: the
    M-T part scales with Table 3.1, the tail part with Table 3.2's C_L_alpha ratio."""
    d_r = rigid.condition("m08_sl").derivatives
    r = aeroelastic_data(ac).ratios.at(0.8, 0.0)
    mt_cl, mt_cm = 3.27 / r["MT_CL_alpha"], 0.540 / r["MT_Cm_alpha"]  # rigid M-T parts
    tail_cl, tail_cm = d_r["CL_alpha"] - mt_cl, d_r["Cm_alpha"] - mt_cm
    assert 3.27 + tail_cl * r["HT_CL_alpha"] == pytest.approx(3.55, rel=1e-12)
    assert 0.540 + tail_cm * r["HT_CL_alpha"] == pytest.approx(-0.0435, rel=1e-9)
    # implied tail arm l_t/c = -tail_cm/tail_cl: the F.S. geometry gives 2.19 (c.g. to tail a.c.)
    assert -tail_cm / tail_cl == pytest.approx(2.19, abs=0.12)


def test_synthetic_parts_and_remainder():
    """Synthetic: D* = sum r_c D_c + r_rest (D - sum D_c)."""
    d = {"CL_alpha": 5.0, "Cm_alpha": -1.0, "Cn_beta": 0.10, "Cn_r": -0.2, "CY_dr": 0.2, "CD_u": 0.1}
    ratios = {"MT_CL_alpha": 1.1, "MT_Cm_alpha": 0.9, "HT_CL_alpha": 0.5, "VT_CY_beta": 0.8,
              "VT_CY_dr": 0.7}
    parts = {"CL_alpha_MT": 4.0, "Cm_alpha_MT": 0.5, "Cn_beta_VT": 0.25}
    e = correct_derivatives(d, ratios, parts)
    assert e["CL_alpha"] == pytest.approx(4.0 * 1.1 + 1.0 * 0.5)
    assert e["Cm_alpha"] == pytest.approx(0.5 * 0.9 - 1.5 * 0.5)
    assert e["Cn_beta"] == pytest.approx(0.25 * 0.8 - 0.15)       # body part unchanged
    assert e["Cn_r"] == -0.2                                        # no fin part given: unchanged
    assert e["CY_dr"] == pytest.approx(0.14)                        # wholly the fin's
    assert e["CD_u"] == 0.1                                         # drag untouched
    back = correct_derivatives(e, ratios, {k: v * ratios[{"CL_alpha_MT": "MT_CL_alpha",
                                                           "Cm_alpha_MT": "MT_Cm_alpha",
                                                           "Cn_beta_VT": "VT_CY_beta"}[k]]
                                           for k, v in parts.items()}, inverse=True)
    for k in d:
        assert back[k] == pytest.approx(d[k])
    # all ratios 1: identity
    ones = {k: 1.0 for k in ratios} | {"HT_CL_de": 1, "MT_Cl_p": 1, "MT_Cl_da": 1}
    assert correct_derivatives(d, ones, parts) == pytest.approx(d)
    with pytest.raises(DataError, match="unknown derivative part"):
        correct_derivatives(d, ratios, {"CL_alpha_WING": 1.0})
    with pytest.raises(DataError, match="has no 'Cl_p'"):
        correct_derivatives(d, ratios, {"Cl_p_MT": 1.0})
    with pytest.raises(DataError, match="no elastic/rigid ratio 'VT_Cn_dr'"):
        correct_derivatives({"Cn_dr": -0.05}, ratios)


def test_bilinear_interpolation_synthetic():
    """Synthetic: a ratio linear in Mach and altitude is interpolated exactly; nodes exact; no
    extrapolation."""
    mach, alt = (0.3, 0.6, 0.8), (0.0, 6096.0)
    f = lambda m, h: 1.0 - 0.2 * m - 1e-5 * h  # noqa: E731
    rows = {"HT_CL_alpha": [[f(m, h) for m in mach] for h in alt]}
    r = ElasticRatios(mach=mach, altitude=alt, rows=rows)
    for m, h in ((0.3, 0.0), (0.8, 6096.0), (0.45, 1000.0), (0.7, 5000.0), (0.6, 3048.0)):
        assert r.at(m, h)["HT_CL_alpha"] == pytest.approx(f(m, h), rel=1e-12)
    with pytest.raises(ModelError, match="Mach 0.3 to 0.8"):
        r.at(0.9, 0.0)
    with pytest.raises(ModelError, match="altitude"):
        r.at(0.6, 12000.0)
    single = ElasticRatios(mach=(0.6,), altitude=(0.0,), rows={"HT_CL_alpha": [[0.9]]})
    assert single.at(0.6, 0.0)["HT_CL_alpha"] == 0.9
    with pytest.raises(ModelError):
        single.at(0.61, 0.0)


def test_xv5a_tables_midpoint(ac):
    """Bilinear at the centre of a cell is the mean of its four corners (Table 3.2 C_L_alpha HT:
    0.865, 0.745, 0.933, 0.864 at M 0.6/0.8, sea level/20,000 ft)."""
    r = aeroelastic_data(ac).ratios.at(0.7, 10000 * FT)
    assert r["HT_CL_alpha"] == pytest.approx((0.865 + 0.745 + 0.933 + 0.864) / 4, rel=1e-12)


# --- file format and command line --------------------------------------------------
RIGID_FILE = '''
name = "toy"
units = "SI"
source = "synthetic"
[geometry]
S = 20.0
c = 2.0
b = 10.0
[conditions.fast]
altitude = 0.0
mach = 0.6
alpha_deg = 1.0
mass = 5000.0
Iy = 20000.0
coefficients = { CD = 0.03 }
[conditions.fast.nondimensional]
CL_alpha = 5.0
Cm_alpha = -0.8
CL_q = 6.0
Cm_q = -15.0
CL_alphadot = 1.5
Cm_alphadot = -5.0
CL_u = 0.0
Cm_u = 0.0
CD_u = 0.0
CTx_u = -0.06
CD_alpha = 0.2
[controls.aeroelastic]
mach = [0.3, 0.8]
altitude = [0.0, 10000.0]
[controls.aeroelastic.ratios]
MT_CL_alpha = [[1.0, 1.0], [1.0, 1.0]]
MT_Cm_alpha = [[1.0, 1.0], [1.0, 1.0]]
HT_CL_alpha = [[0.9, 0.7], [0.95, 0.85]]
[controls.aeroelastic.parts.fast]
CL_alpha_MT = 4.5
Cm_alpha_MT = 0.6
'''


def test_cli_elastic(tmp_path, run_cli):
    p = tmp_path / "toy.toml"
    p.write_text(RIGID_FILE)
    ac = phugoid.load_aircraft(p)
    e = elastic_aircraft(ac)
    r_ht = 0.9 + (0.7 - 0.9) * (0.3 / 0.5)
    assert e.condition("fast").derivatives["CL_alpha"] == pytest.approx(4.5 + 0.5 * r_ht)
    assert e.condition("fast").derivatives["Cm_q"] == pytest.approx(-15.0 * r_ht)
    code, out, _ = run_cli("modes", str(p), "-c", "fast", "--elastic", "--format", "json")
    assert code == 0
    import json
    sp = json.loads(out)["longitudinal"]["modes"][0]
    want = phugoid.find_modes(phugoid.longitudinal_model(e, "fast"))["short_period"].eigenvalue
    assert sp["eigenvalues"][0] == pytest.approx([want.real, want.imag], rel=1e-5)
    code, _, err = run_cli("modes", "xv5a", "-c", "m06_sl", "--elastic")
    assert code == 2 and "already elastic" in err
    bad = tmp_path / "bad.toml"
    bad.write_text(RIGID_FILE.replace("HT_CL_alpha =", "HT_CLalpha ="))
    code, _, err = run_cli("modes", str(bad), "-c", "fast", "--elastic")
    assert code == 2 and "controls.aeroelastic.ratios.HT_CLalpha" in err and "did you mean 'HT_CL_alpha'" in err
    bad.write_text(RIGID_FILE.replace("mach = 0.6", "mach = 0.9"))
    code, _, err = run_cli("modes", str(bad), "-c", "fast", "--elastic")
    assert code == 2 and "outside" in err and len(err.strip().splitlines()) == 1
