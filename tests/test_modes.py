"""Mode naming, metrics and the `phugoid modes` / `phugoid list` commands."""
import dataclasses
import json
import math

import numpy as np
import pytest

import phugoid
from phugoid.linear.model import LinearModel


def test_metrics_follow_the_xv5a_definitions():
    # XV-5A Table 3.7 row M 0.40 SL, short period -2.511 +/- j2.407: wn 3.478, zeta 0.722,
    # T1/2 0.276 s, P 2.61 s (GE (1964) definitions of Tables 3.7-3.13, docs/equations.md "Mode metrics"; printed digits).
    # (The M 0.177 row prints P = 5.75 s for omega_d = 1.111, where 2 pi/1.111 = 5.655: a misprint.)
    A = np.array([[-2.511, 2.407], [-2.407, -2.511]])
    m = LinearModel(A, np.zeros((2, 0)), ("alpha", "q"), ("rad", "rad/s"), axes="longitudinal")
    mode = phugoid.find_modes(m).modes[0]
    assert round(mode.wn, 3) == 3.478 and round(mode.zeta, 3) == 0.722
    assert round(mode.t_half_s, 3) == 0.276 and round(mode.period_s, 2) == 2.61
    assert mode.cycles_to_half == pytest.approx(mode.t_half_s / mode.period_s)


def test_time_to_double_for_unstable_real_root():
    # Table 3.7 M 0.75 40,000 ft: +0.0125 -> T2 = 55.4 s (printed as -55.4)
    m = LinearModel([[0.0125]], np.zeros((1, 0)), ("phi",), ("rad",), axes="lateral")
    mode = phugoid.find_modes(m).modes[0]
    assert round(mode.t_double_s, 1) == 55.5  # ln2/0.0125 = 55.45; the table's 55.4 is from the unrounded root
    assert mode.t_half_s is None and mode.tau_s == pytest.approx(-80.0)


def _747(**changes):
    ac = phugoid.load_aircraft("boeing747")
    c = ac.condition("cruise_low")
    d = dict(c.derivatives)
    d.update(changes)
    return ac, dataclasses.replace(c, derivatives=d)


def test_short_period_split_is_not_forced():
    # Very heavy pitch damping: the short period becomes two real roots (as XV-5A Table 3.7,
    # 94.6 kt flaps down); the phugoid pair must still be found and the reals left unnamed.
    ac, c = _747(Cm_q=-400.0)
    t = phugoid.find_modes(phugoid.longitudinal_model(ac, c))
    names = [m.name for m in t.modes]
    assert names.count("phugoid") == 1 and names.count("aperiodic") == 2 and "short_period" not in names
    assert all("short_period" in m.note for m in t.modes if m.name == "aperiodic")


def test_phugoid_split_is_not_forced():
    ac = phugoid.load_aircraft("xv5a")
    t = phugoid.find_modes(phugoid.longitudinal_model(ac, "m08_sl"))
    assert [m.name for m in t.modes] == ["short_period", "aperiodic", "aperiodic"]
    assert all("phugoid" in m.note for m in t.modes if m.name == "aperiodic")


def test_lateral_names_and_roll_slip():
    ac = phugoid.load_aircraft("xv5a")
    t = phugoid.find_modes(phugoid.lateral_model(ac, "m06_sl"))
    assert [m.name for m in t.modes] == ["dutch_roll", "roll", "spiral"]
    assert abs(t["roll"].eigenvalue) > abs(t["spiral"].eigenvalue)
    dr = t["dutch_roll"]
    assert dr.roll_slip_ratio is not None and dr.shape()["beta"] == (pytest.approx(1.0), pytest.approx(0.0))


def test_fifth_and_sixth_order_name_neutral_roots():
    ac = phugoid.load_aircraft("xv5a")
    t5 = phugoid.find_modes(phugoid.lateral_model(ac, "m06_sl", form="fifth"))
    assert "heading" in [m.name for m in t5.modes]
    t6 = phugoid.find_modes(phugoid.longitudinal_model(ac, "m06_sl", form="sixth"))
    assert {"range", "altitude"} <= {m.name for m in t6.modes}


def test_statespace_conversion():
    control = pytest.importorskip("control")
    m = phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_high")
    ss = m.to_statespace()
    assert np.allclose(np.sort_complex(control.poles(ss)), np.sort_complex(m.eigenvalues()))


def test_cli_json_shape(run_cli):
    code, out, err = run_cli("modes", "boeing747", "--condition", "cruise_high", "--format", "json")
    assert code == 0, err
    d = json.loads(out)
    assert d["aircraft"] == "boeing747" and d["condition"] == "cruise_high"
    assert len(d["lateral"]["eigenvalues"]) == 4
    lon = d["longitudinal"]
    assert len(lon["eigenvalues"]) == 4 and all(len(e) == 2 for e in lon["eigenvalues"])
    sp = lon["modes"][0]
    assert sp["name"] == "short_period"
    for k in ("eigenvalues", "wn", "zeta", "period_s", "t_half_s", "t_double_s", "cycles_to_half"):
        assert k in sp
    # regression (our stability-axis model; Gehlot et al. (2019) Table 4.1 prints 1.3201, 0.3555, see
    # docs/validation.md): 1.322, 0.355, P 5.08, T1/2 1.48, C1/2 0.29
    assert round(sp["wn"], 3) == 1.322 and round(sp["zeta"], 3) == 0.355
    assert round(sp["period_s"], 2) == 5.08 and round(sp["t_half_s"], 2) == 1.48
    assert round(sp["cycles_to_half"], 2) == 0.29 and sp["t_double_s"] is None


def test_cli_all_gives_list_and_csv(run_cli):
    code, out, _ = run_cli("modes", "xv5a", "--all", "--format", "json")
    assert code == 0
    docs = json.loads(out)
    assert [d["condition"] for d in docs] == ["m06_sl", "m08_sl", "m06_20k", "m08_20k"]
    assert all("lateral" in d and "longitudinal" in d for d in docs)
    code, out, _ = run_cli("modes", "xv5a", "--condition", "m06_sl", "--format", "csv")
    rows = out.strip().splitlines()
    assert rows[0].startswith("aircraft,condition,axes,mode") and len(rows) == 1 + 2 + 3


def test_cli_axis_without_data_is_omitted(run_cli):
    code, out, _ = run_cli("modes", "bizjet", "--condition", "cruise", "--format", "json")
    assert code == 0 and "lateral" not in json.loads(out)


def test_cli_table_and_list(run_cli):
    code, out, _ = run_cli("modes", "bizjet", "--condition", "cruise")
    assert code == 0 and "short_period" in out and "omega_n [rad/s]" in out
    code, out, _ = run_cli("list")
    assert code == 0 and all(n in out for n in ("boeing747", "bizjet", "xv5a", "cruise_high", "m08_20k"))
