"""Tests of phugoid.envelope.study (parameter studies and condition variation).

Most checks are physics identities of the documented model (qbar = rho V^2/2 at
constant density, C_L1 = W/(qbar S), C_m_alpha = -C_L_alpha (h_n - h)); the
density ratio for altitude changes is checked against the U.S. Standard
Atmosphere 1976 (NOAA-S/T 76-1562, Table I: rho(0) = 1.2250 kg/m^3,
rho(10 km) = 0.41351 kg/m^3, rel. 1e-4).  Stengel (2012)'s fighter tables cannot be
reproduced (the fighter's data are not in the seeds); only their layout is
followed.
"""
from __future__ import annotations

import dataclasses
import math

import pytest

import phugoid
from phugoid.errors import ModelError, PhugoidError
from phugoid.envelope.study import MAX_POINTS, PARAMETERS, parameter_study, parse_range
from phugoid.linear.conditions import vary_condition
from phugoid.units import FT, KT


@pytest.fixture(scope="module")
def b747():
    return phugoid.load_aircraft("boeing747")


def test_parse_range():
    n, v = parse_range("airspeed=100:300:20")
    assert n == "airspeed" and v[0] == 100 and v[-1] == 300 and len(v) == 11
    assert parse_range("mass_pct=-50,0,50")[1].tolist() == [-50, 0, 50]
    assert parse_range("xcg=0.25")[1].tolist() == [0.25]
    assert parse_range("a=1:0:-0.5")[1].tolist() == [1.0, 0.5, 0.0]
    assert len(parse_range("a=0:1:0.3")[1]) == 4  # stop not on the grid: last point 0.9
    for bad in ("airspeed", "airspeed=", "=1:2:1", "a=1:2", "a=1:2:0", "a=2:1:1", "a=x:2:1", "a=1,b",
                "a=0:1e9:1", "a=nan"):
        with pytest.raises(PhugoidError) as e:
            parse_range(bad)
        assert "\n" not in str(e.value)


def test_nominal_point_reproduced(b747):
    """Consistency: varying to the nominal values returns the nominal modes."""
    c = b747.condition("cruise_high")
    ref = phugoid.find_modes(phugoid.longitudinal_model(b747, c))
    for spec in (("airspeed", [c.V]), ("altitude", [c.altitude]), ("mass_pct", [0.0]), ("xcg", [0.25]),
                 ("Iyy_pct", [0.0]), ("mach", [c.mach])):
        r = parameter_study(b747, c, vary=spec)
        for name in ("short_period", "phugoid"):
            assert r.points[0].modes[name].eigenvalue == pytest.approx(ref[name].eigenvalue, rel=1e-9), spec


def test_airspeed_constant_altitude(b747):
    c = b747.condition("cruise_high")
    for V in (150.0, 300.0):
        v = vary_condition(b747, c, V=V)
        assert v.rho == c.rho and v.altitude == c.altitude
        assert v.qbar == pytest.approx(c.qbar * (V / c.V) ** 2, rel=1e-14)
        assert v.coefficients["CL"] == pytest.approx(c.coefficients["CL"] * (c.V / V) ** 2, rel=1e-14)
        assert v.mach == pytest.approx(c.mach * V / c.V, rel=1e-14)
        K = (c.coefficients["CD"] - c.derivatives["CD0"]) / c.coefficients["CL"] ** 2
        assert v.coefficients["CD"] == pytest.approx(c.derivatives["CD0"] + K * v.coefficients["CL"] ** 2)
        assert v.coefficients["CTx"] == pytest.approx(v.coefficients["CD"])  # level flight
        assert v.alpha0 == pytest.approx(c.alpha0 + (v.coefficients["CL"] - c.coefficients["CL"])
                                         / c.derivatives["CL_alpha"])
        assert dict(v.derivatives) == dict(c.derivatives)
    kt = parameter_study(b747, c, vary=("airspeed_kt", [500.0]))
    assert kt.points[0].condition.V == pytest.approx(500 * KT)


def test_altitude_holds(b747):
    """Altitude at constant qbar / Mach / TAS; density ratio from US76 (Table I: 1.2250 at 0 m,
    0.41351 kg/m^3 at 10 km)."""
    ap = b747.condition("approach")  # sea level
    v = vary_condition(b747, ap, altitude=10000.0, hold="qbar")
    assert v.rho / ap.rho == pytest.approx(0.41351 / 1.2250, rel=1e-4)
    assert v.qbar == ap.qbar and v.coefficients["CL"] == pytest.approx(ap.coefficients["CL"], rel=1e-14)
    assert v.V == pytest.approx(ap.V * math.sqrt(ap.rho / v.rho), rel=1e-12)
    m = vary_condition(b747, ap, altitude=10000.0, hold="mach")
    assert m.mach == pytest.approx(ap.mach, rel=1e-12)
    t = vary_condition(b747, ap, altitude=10000.0, hold="airspeed")
    assert t.V == ap.V and t.qbar == pytest.approx(ap.qbar * v.rho / ap.rho, rel=1e-12)
    r = parameter_study(b747, "cruise_high", vary=("altitude_ft", [30000.0]), hold="mach")
    assert r.points[0].condition.altitude == pytest.approx(30000 * FT)
    with pytest.raises(ModelError, match="unknown hold"):
        vary_condition(b747, ap, altitude=1000.0, hold="pressure")


def test_mass_inertia_xcg(b747):
    c = b747.condition("cruise_high")
    v = vary_condition(b747, c, mass=1.2 * c.mass)
    assert v.coefficients["CL"] == pytest.approx(1.2 * c.coefficients["CL"])
    assert (v.Ix, v.Iy, v.Iz) == (c.Ix, c.Iy, c.Iz)
    r = parameter_study(b747, c, vary=("Iyy_pct", [-20.0, 0.0, 20.0]))
    wn = r.loci("short_period")["wn"]
    assert wn[0] > wn[1] > wn[2]  # more pitch inertia, lower short-period frequency
    # neutral point: C_m_alpha = 0 at x_cg = 0.25 + 1.6/5.5
    xn = 0.25 + 1.6 / 5.5
    v = vary_condition(b747, c, xcg=xn)
    assert abs(v.derivatives["Cm_alpha"]) < 1e-12
    d = parameter_study(b747, c, vary=("dxcg", [0.1]))
    assert d.points[0].condition.derivatives["Cm_alpha"] == pytest.approx(-1.6 + 0.55)


def test_derivative_parameter_and_grid(b747):
    r = parameter_study(b747, "cruise_high", vary=("Cm_alpha", [-2.0, -1.0]), vary2=("mass_pct", [-10, 0, 10]))
    assert len(r.points) == 6 and r.parameters == ("Cm_alpha", "mass_pct")
    assert r.points[0].condition.derivatives["Cm_alpha"] == -2.0
    loc = r.loci("short_period")
    assert loc["values"].shape == (6, 2) and loc["eigenvalue"].shape == (6,)
    d = r.to_dict()
    assert set(d) >= {"vary", "hold", "held_fixed", "points"}
    p = d["points"][0]
    assert {"Cm_alpha", "mass_pct", "V_mps", "qbar_Pa", "alpha_deg", "modes"} <= set(p)
    assert "short_period" in p["modes"] and {"wn", "zeta", "period_s"} <= set(p["modes"]["short_period"])
    txt = r.to_text()
    assert "held fixed" in txt and "period [s]" in txt


def test_split_phugoid_labels(b747):
    """Where the 747 phugoid splits (C_Tx_u = -0.95 at 300 m/s) the two real roots are labelled."""
    r = parameter_study(b747, "cruise_high", vary=("airspeed", [300.0]))
    assert "aperiodic_2" in r.mode_names()
    assert math.isnan(r.loci("phugoid")["wn"][0])


def test_lateral_study():
    x = phugoid.load_aircraft("xv5a")
    r = parameter_study(x, "m06_sl", vary=("airspeed", [180.0, 204.0]), axes="lateral")
    assert {"dutch_roll", "roll", "spiral"} <= set(r.mode_names())


def test_errors(b747, b747_lon):
    with pytest.raises(PhugoidError, match="unknown study parameter 'bogus'"):
        parameter_study(b747, "cruise_high", vary=("bogus", [1.0]))
    with pytest.raises(ModelError, match="state matrix directly"):
        parameter_study(phugoid.load_aircraft("bizjet"), "cruise", vary=("mass_pct", [0.0]))
    with pytest.raises(ModelError, match="no lateral data"):
        parameter_study(b747_lon, "cruise_high", vary=("airspeed", [200.0]), axes="lateral")
    with pytest.raises(ModelError, match="positive"):
        vary_condition(b747, "cruise_high", V=-1.0)
    with pytest.raises(ModelError, match="not both"):
        vary_condition(b747, "cruise_high", V=200.0, mach=0.8)
    with pytest.raises(PhugoidError, match="different parameters"):
        parameter_study(b747, "cruise_high", vary=("mass", [1e5]), vary2=("mass", [2e5]))
    c = b747.condition("cruise_high")
    dim = dataclasses.replace(c, form="dimensional", derivatives=phugoid.dimensional_derivatives(b747, c))
    with pytest.raises(ModelError, match="only mass and inertias"):
        vary_condition(b747, dim, V=200.0)
    assert vary_condition(b747, dim, mass=2e5).mass == 2e5
    assert all(u for _, _, u in PARAMETERS.values())


# ---------------------------------------------------------------------------
# issue 10: bad ranges on the command line are one-line DataErrors, exit 2
# ---------------------------------------------------------------------------
BAD_RANGES = {
    "airspeed=0:inf:1": "STOP",              # was OverflowError
    "airspeed=-inf:300:10": "START",
    "airspeed=nan:300:10": "START",          # was "expected numbers"
    "airspeed=100:nan:10": "STOP",
    "airspeed=100:300:nan": "STEP",
    "airspeed=100:300:inf": "STEP",
    "airspeed=100:300:0": "STEP",
    "airspeed=100:300:-10": "STEP",
    "airspeed=300:100:10": "STEP",
    "airspeed=0:1e308:1e-308": "points",     # count overflows: was OverflowError
    "airspeed=-1e308:1e308:1": "points",     # STOP - START overflows: was OverflowError
    "airspeed=0:1e308:1": "points",          # was a 309-digit point count
    "airspeed=100:300:1e-9": "points",
    "airspeed=200,1e400": "1e400",           # overflows to inf
    "airspeed=200,,300": "empty",
    "airspeed=1:2:3:4": "4 parts",
    "airspeed=a:300:10": "'a'",
    "airspeed": "=",
    "=1:2:1": "NAME",
    "airspeed=": "values",
}


@pytest.mark.parametrize("text,reason", list(BAD_RANGES.items()))
def test_cli_bad_range_is_one_line_error_naming_the_option(run_cli, text, reason):
    """`phugoid study --vary BAD` exits 2 with one line naming --vary, the text, the fault and the form."""
    code, out, err = run_cli("study", "boeing747", "-c", "cruise_high", "--vary", text)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and len(lines[0]) < 400, err
    assert lines[0].startswith("phugoid: error: --vary: bad range ")
    assert repr(text) in lines[0] and reason in lines[0] and "NAME=START:STOP:STEP" in lines[0]


def test_cli_list_longer_than_max_points_is_refused(run_cli):
    """A value list is bounded like a range (was accepted: one study point per value)."""
    values = ",".join(str(200 + 0.01 * k) for k in range(MAX_POINTS + 1))
    code, _, err = run_cli("study", "boeing747", "-c", "cruise_high", "--vary", f"airspeed={values}")
    assert code == 2 and f"{MAX_POINTS + 1} values, at most {MAX_POINTS}" in err
    assert len(err.strip().splitlines()) == 1


def test_parse_range_errors_are_data_errors_naming_the_option():
    for text in BAD_RANGES:
        with pytest.raises(phugoid.DataError) as e:
            parse_range(text, option="--vary2")
        msg = str(e.value)
        assert "\n" not in msg and msg.startswith("--vary2: bad range ") and repr(text) in msg
    with pytest.raises(phugoid.DataError, match=r"^--vary: bad range 'a=1\\n2'"):
        parse_range("a=1\n2")                          # the message stays on one line


def test_parse_range_edges_that_are_fine():
    assert parse_range("airspeed=100:300:1e308")[1].tolist() == [100.0]      # huge step: START only
    assert parse_range("a=-1e308:1e308:1e308")[1].tolist() == [-1e308, 0.0, 1e308]
    assert parse_range("a=5:5:-1")[1].tolist() == [5.0]
    assert parse_range("a=0:1:0.5")[1].tolist() == [0.0, 0.5, 1.0]
    assert len(parse_range("a=1:2000:1")[1]) == 2000                           # MAX_POINTS exactly
