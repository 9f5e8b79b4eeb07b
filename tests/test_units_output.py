"""Units in the ``modes`` and ``qualities`` output (issue 15, "Units").

Rule: the output follows the aircraft file's unit system unless ``--units`` says
otherwise, and every number shown has its unit.

* modes: the dutch roll's roll/slip ratio phi/v_e is in deg/(ft/s) for an imperial
  file, deg/(m/s) for an SI one. Validation: the XV-5A (an imperial file) against GE
  report R64FPD151 (GE (1964)) Table 3.11, phi/v_e [deg per ft/s], 5 % (the tolerance
  of tests/test_validation_xv5a.py), read from the CLI table, and in deg/(m/s) with
  ``--units SI`` (the same published number / 0.3048, NIST SP 811's exact foot).
  Consistency: the 747 file rewritten in SI units (exact NIST factors) gives the
  same table with phi/v = (imperial value) / 0.3048, to the table's 3 digits.
* qualities: a unit column (rad/s, -, s, 1/(g s^2) for CAP) and a "units" map in JSON.
"""
import json
import math
import re

import pytest

import phugoid
from phugoid.errors import DataError
from phugoid.io.tables import mode_header, mode_table_text, roll_slip_ratio
from phugoid.qualities.criteria import CRITERION_UNITS
from phugoid.units import FT, G0, LBF, SLUG

# GE (1964) Table 3.11: dutch roll phi/v_e [deg/(ft/s)]
TABLE_3_11_PHI_VE = {"m06_sl": 0.067, "m08_sl": 0.023, "m06_20k": 0.125, "m08_20k": 0.025}


def _dutch_roll_cell(out: str) -> tuple[str, float]:
    """(phi/v header, value) of the dutch-roll row of a lateral mode table in ``out``."""
    lines = out.splitlines()
    head = next(l for l in lines if l.startswith("mode ") and "phi/v" in l)
    unit = re.search(r"phi/v \[([^\]]+)\]", head).group(1)
    row = next(l for l in lines if l.startswith("dutch_roll "))
    return unit, float(row.split()[-1])


@pytest.mark.parametrize("cname", list(TABLE_3_11_PHI_VE))
def test_xv5a_imperial_file_prints_ge1964_phi_v_in_deg_per_ftps(run_cli, cname):
    assert phugoid.load_aircraft("xv5a").units == "imperial"
    code, out, err = run_cli("modes", "xv5a", "-c", cname, "--axes", "lateral")
    assert code == 0, err
    unit, value = _dutch_roll_cell(out)
    assert unit == "deg/(ft/s)"
    assert value == pytest.approx(TABLE_3_11_PHI_VE[cname], rel=0.05)
    assert "deg per ft/s" in out and "rad per m/s" in out


@pytest.mark.parametrize("cname", list(TABLE_3_11_PHI_VE))
def test_units_si_overrides_the_file(run_cli, cname):
    code, out, err = run_cli("modes", "xv5a", "-c", cname, "--axes", "lateral", "--units", "SI")
    assert code == 0, err
    unit, value = _dutch_roll_cell(out)
    assert unit == "deg/(m/s)" and "deg per m/s" in out and "deg per ft/s" not in out
    # the published deg per ft/s, in deg per m/s: 1 ft/s = 0.3048 m/s
    assert value == pytest.approx(TABLE_3_11_PHI_VE[cname] / FT, rel=0.05)


# --- an SI file: the built-in 747 cruise-high case rewritten in SI -----------------
_TO_SI = {"S": FT ** 2, "c": FT, "b": FT, "altitude": FT, "V": FT, "qbar": LBF / FT ** 2,
          "weight": LBF, "g": FT, "Ix": SLUG * FT ** 2, "Iy": SLUG * FT ** 2, "Iz": SLUG * FT ** 2,
          "Ixz": SLUG * FT ** 2}


@pytest.fixture(scope="module")
def b747_si(tmp_path_factory):
    """boeing747.toml with only cruise_high, its dimensional numbers converted to SI (exact factors)."""
    import importlib.resources

    text = (importlib.resources.files("phugoid") / "data" / "aircraft" / "boeing747.toml").read_text()
    head, rest = text.split("[conditions.approach]", 1)
    cond = "[conditions.cruise_high]" + rest.split("[conditions.cruise_high]", 1)[1]
    out = []
    for line in (head + cond).splitlines():
        m = re.match(r"^(\w+) = ([-+0-9.eE]+)$", line)
        if line.startswith("units = "):
            line = 'units = "SI"'
        elif line.startswith("name = "):
            line = 'name = "b747si"'
        elif m and m.group(1) in _TO_SI:
            line = f"{m.group(1)} = {float(m.group(2)) * _TO_SI[m.group(1)]!r}"
        out.append(line)
    p = tmp_path_factory.mktemp("si") / "b747si.toml"
    p.write_text("\n".join(out) + "\n")
    return p


def test_si_file_prints_deg_per_mps_and_agrees_with_the_imperial_file(run_cli, b747_si):
    ac = phugoid.load_aircraft(str(b747_si))
    assert ac.units == "SI"
    code, out_si, err = run_cli("modes", str(b747_si), "-c", "cruise_high", "--axes", "lateral")
    assert code == 0, err
    code, out_imp, err = run_cli("modes", "boeing747", "-c", "cruise_high", "--axes", "lateral")
    assert code == 0, err
    unit_si, v_si = _dutch_roll_cell(out_si)
    unit_imp, v_imp = _dutch_roll_cell(out_imp)
    assert (unit_si, unit_imp) == ("deg/(m/s)", "deg/(ft/s)")
    assert v_si == pytest.approx(v_imp / FT, rel=5e-3)          # 3 printed digits each
    # the SI file shown in imperial units prints the imperial file's table
    code, out_back, _ = run_cli("modes", str(b747_si), "-c", "cruise_high", "--axes", "lateral",
                                "--units", "imperial")
    assert _dutch_roll_cell(out_back) == (unit_imp, v_imp)
    # the library function: deg per m/s = deg per ft/s / 0.3048 exactly
    dr = phugoid.find_modes(phugoid.lateral_model(ac, "cruise_high"))["dutch_roll"]
    assert roll_slip_ratio(dr, "SI") * FT == pytest.approx(roll_slip_ratio(dr, "imperial"), rel=1e-12)
    assert roll_slip_ratio(dr, "imperial") == pytest.approx(dr.roll_slip_ratio_deg_per_ftps, rel=1e-12)
    assert math.degrees(dr.roll_slip_ratio_equivalent) == pytest.approx(roll_slip_ratio(dr, "SI"), rel=1e-12)


def test_json_and_csv_give_both_units(run_cli, b747_si):
    for src, units in (("xv5a", "imperial"), (str(b747_si), "SI")):
        cname = "m06_20k" if src == "xv5a" else "cruise_high"
        code, out, err = run_cli("modes", src, "-c", cname, "--format", "json")
        assert code == 0, err
        d = json.loads(out)
        assert d["units"] == units
        dr = next(m for m in d["lateral"]["modes"] if m["name"] == "dutch_roll")
        assert dr["roll_slip_ratio_deg_per_mps"] * FT == pytest.approx(dr["roll_slip_ratio_deg_per_ftps"],
                                                                       rel=1e-5)
        code, out, _ = run_cli("modes", src, "-c", cname, "--format", "json", "--units", "SI")
        assert json.loads(out)["units"] == "SI"
    code, out, _ = run_cli("modes", "xv5a", "-c", "m06_20k", "--axes", "lateral", "--format", "csv")
    rows = [r.split(",") for r in out.strip().splitlines()]
    i, j = rows[0].index("roll_slip_deg_per_mps"), rows[0].index("roll_slip_deg_per_ftps")
    dr = next(r for r in rows[1:] if r[3] == "dutch_roll")
    assert float(dr[i]) * FT == pytest.approx(float(dr[j]), rel=1e-5)
    assert float(dr[j]) == pytest.approx(TABLE_3_11_PHI_VE["m06_20k"], rel=0.05)   # GE (1964) Table 3.11


def test_mode_table_text_units_keyword():
    ac = phugoid.load_aircraft("xv5a")
    t = phugoid.find_modes(phugoid.lateral_model(ac, "m06_sl"))
    assert "phi/v [deg/(ft/s)]" in mode_table_text(t) == repr(t)      # default: GE (1964)'s unit
    assert "phi/v [deg/(m/s)]" in mode_table_text(t, units="SI")
    assert mode_header("SI")[-1] == "phi/v [deg/(m/s)]"
    lon = phugoid.find_modes(phugoid.longitudinal_model(ac, "m06_sl"))
    assert "phi/v" not in mode_table_text(lon, units="SI")
    with pytest.raises(DataError, match="units"):
        mode_table_text(t, units="metric")


def test_modes_units_option_is_checked(run_cli):
    code, _, err = run_cli("modes", "xv5a", "-c", "m06_sl", "--units", "metric")
    assert code == 2 and "--units" in err


# --- qualities -------------------------------------------------------------------
EXPECTED_UNITS = {"zeta": "-", "cap": "1/(g s^2)", "omega_n": "rad/s", "zeta_omega_n": "rad/s",
                  "tau": "s", "t_double": "s"}


def test_qualities_table_has_a_unit_column(run_cli):
    code, out, err = run_cli("qualities", "boeing747", "-c", "cruise_high")
    assert code == 0, err
    lines = out.splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith("mode "))
    head = lines[k]
    assert head.split()[:5] == ["mode", "criterion", "value", "unit", "level"]
    a, b = head.index(" unit ") + 1, head.index(" level ") + 1    # the unit column's text
    seen = set()
    for line in lines[k + 2:]:
        if line.startswith(("note:", "*")) or not line.strip():
            continue
        crit = line.split()[0 if line.startswith(" ") else 1].rstrip("*")
        unit = line[a:b].strip()
        assert unit == ("" if crit == "overall" else EXPECTED_UNITS[crit]), line
        seen.add(crit)
    assert {"zeta", "cap", "zeta_omega_n", "omega_n", "tau", "t_double"} <= seen


def test_qualities_json_units(run_cli):
    code, out, err = run_cli("qualities", "boeing747", "-c", "cruise_high", "--format", "json")
    assert code == 0, err
    d = json.loads(out)
    assert list(d)[:4] == ["class", "category", "units", "modes"]
    crits = {e["criterion"] for e in d["modes"] if e["criterion"] != "overall"}
    assert set(d["units"]) == crits
    assert all(d["units"][c] == EXPECTED_UNITS[c] for c in crits)


def test_every_criterion_has_a_unit():
    ac = phugoid.load_aircraft("boeing747")
    r = phugoid.evaluate_modes(phugoid.find_modes(phugoid.longitudinal_model(ac, "cruise_high")),
                               phugoid.find_modes(phugoid.lateral_model(ac, "cruise_high")),
                               aircraft_class="III", category="B", n_alpha=30.0)
    for c in r.entries():
        assert c.criterion in CRITERION_UNITS
        assert c.unit == ("" if c.criterion == "overall" else EXPECTED_UNITS[c.criterion])
    assert CRITERION_UNITS["bandwidth"] == "rad/s"       # MIL-STD-1797A omega_BW
    assert r.units() == {c.criterion: c.unit for c in r.modes}
    assert "unit" in r.table().splitlines()[1]


# --- every command follows the file unless --units says otherwise ------------------
# Consistency checks: the same number in the two systems differs by the exact NIST SP 811 factor
# (1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N), to the digits the command prints.
def _rows(out):
    return {l.split()[0]: l.split()[1:] for l in out.splitlines() if l.startswith("  ") and len(l.split()) >= 3}


def test_trim_follows_the_file_and_reads_speed_in_it(run_cli):
    code, imp, err = run_cli("trim", "boeing747", "-c", "cruise_high")
    assert code == 0, err
    r = _rows(imp)
    # the 747 file gives V = 871 ft/s at 40,000 ft (Gehlot et al. (2019)); trim echoes them in ft
    assert r["V"] == ["871", "ft/s"] and r["h"] == ["40000", "ft"] and r["thrust"][1] == "lbf"
    code, si, _ = run_cli("trim", "boeing747", "-c", "cruise_high", "--units", "SI")
    s = _rows(si)
    assert s["V"][1] == "m/s" and float(s["V"][0]) == pytest.approx(871 * FT, rel=1e-6)
    assert float(s["thrust"][0]) == pytest.approx(float(r["thrust"][0]) * LBF, rel=1e-5)
    # --speed is read in the output system: 850 ft/s and 850 * 0.3048 m/s are the same trim
    _, a, _ = run_cli("trim", "boeing747", "-c", "cruise_high", "--speed", "850")
    _, b, _ = run_cli("trim", "boeing747", "-c", "cruise_high", "--speed", str(850 * FT), "--units", "SI")
    assert _rows(a)["alpha"] == _rows(b)["alpha"]
    d = json.loads(run_cli("trim", "boeing747", "-c", "cruise_high", "--format", "json")[1])
    assert d["units"] == "imperial" and d["V_ftps"] == pytest.approx(d["V_mps"] / FT, rel=1e-12)


def test_simulate_csv_follows_the_file(run_cli, tmp_path):
    cols = {}
    for units in (None, "SI"):
        out = tmp_path / f"{units}.csv"
        argv = ["simulate", "boeing747", "-c", "cruise_high", "--input", "doublet", "--amplitude-deg", "1",
                "--t-end", "20", "--out", str(out)] + (["--units", units] if units else [])
        code, _, err = run_cli(*argv)
        assert code == 0, err
        lines = out.read_text().splitlines()
        head = lines[0].split(",")
        cols[units] = dict(zip(head, map(float, lines[-1].split(","))))
    assert "u_ftps" in cols[None] and "u_mps" in cols["SI"]
    assert cols[None]["u_ftps"] == pytest.approx(cols["SI"]["u_mps"] / FT, rel=1e-8)


def test_tf_gain_of_a_speed_output(run_cli):
    docs = {}
    for units in ("imperial", "SI"):
        code, out, err = run_cli("tf", "boeing747", "-c", "cruise_high", "-y", "u", "-u", "elevator",
                                 "--format", "json", "--units", units)
        assert code == 0, err
        docs[units] = json.loads(out)
    assert docs["imperial"]["units"]["gain"] == "(ft/s)/(rad)" and docs["SI"]["units"]["gain"] == "(m/s)/(rad)"
    assert docs["imperial"]["dc_gain"] == pytest.approx(docs["SI"]["dc_gain"] / FT, rel=1e-9)
    assert docs["imperial"]["zeros"] == docs["SI"]["zeros"]
    code, out, _ = run_cli("tf", "boeing747", "-c", "cruise_high", "-y", "u", "-u", "elevator")
    assert "imperial units" in out and "[(ft/s)/(rad)]" in out and "[ft/s])" in out


def test_bode_gain_of_a_speed_output(run_cli):
    def first_gain(*extra):
        code, out, err = run_cli("bode", "boeing747", "-c", "cruise_high", "-y", "u", "-u", "elevator", *extra)
        assert code == 0, err
        return float(out.splitlines()[3].split()[1])
    # 20 log10(1/0.3048) = 10.3197 dB between ft/s and m/s
    assert first_gain() - first_gain("--units", "SI") == pytest.approx(20 * math.log10(1 / FT), abs=2e-4)


def test_gust_follows_the_file(run_cli):
    code, imp, err = run_cli("gust", "boeing747", "-c", "cruise_high")
    assert code == 0, err
    code, si, _ = run_cli("gust", "boeing747", "-c", "cruise_high", "--units", "SI")
    assert "h 40000 ft" in imp and "ft/s" in imp and " m/s" not in imp and "ft" not in si
    u_imp = next(l for l in imp.splitlines() if l.split()[:1] == ["u"]).split()
    u_si = next(l for l in si.splitlines() if l.split()[:1] == ["u"]).split()
    assert (u_imp[2], u_si[2]) == ("ft/s", "m/s") and float(u_imp[1]) == pytest.approx(float(u_si[1]) / FT, rel=1e-4)


def test_linearize_in_the_file_units(run_cli):
    docs = {u: json.loads(run_cli("linearize", "boeing747", "-c", "cruise_high", "--format", "json",
                                  "--units", u)[1]) for u in ("imperial", "SI")}
    i = docs["SI"]["states"].index("V")
    g = docs["SI"]["states"].index("gamma")
    assert docs["imperial"]["state_units"][i] == "ft/s" and docs["SI"]["state_units"][i] == "m/s"
    # dV_dot/dgamma = -g: in ft/s^2 = (m/s^2) / 0.3048; the eigenvalues are the same in both
    assert docs["imperial"]["F"][i][g] == pytest.approx(docs["SI"]["F"][i][g] / FT, rel=1e-12)
    flat = {u: [x for ev in d["eigenvalues"] for x in ev] for u, d in docs.items()}
    assert flat["imperial"] == pytest.approx(flat["SI"], rel=1e-9, abs=1e-12)


def test_sensitivity_values_in_the_file_units(run_cli):
    docs = {u: json.loads(run_cli("sensitivity", "boeing747", "-c", "cruise_high", "--kind", "physical",
                                  "--format", "json", "--units", u)[1]) for u in ("imperial", "SI")}
    v = {u: next(s for s in d["sensitivities"] if s["parameter"] == "V") for u, d in docs.items()}
    assert (v["imperial"]["unit"], v["SI"]["unit"]) == ("ft/s", "m/s")
    assert v["imperial"]["value"] == pytest.approx(v["SI"]["value"] / FT, rel=1e-5)
    assert v["imperial"]["dzeta_dlnp"] == pytest.approx(v["SI"]["dzeta_dlnp"], rel=1e-5)   # p dzeta/dp


def test_file_units_of_jsbsim_and_avl():
    from phugoid.cli.common import file_units

    ac = phugoid.load_aircraft("bizjet")
    assert file_units(ac) == "SI" and file_units(phugoid.load_aircraft("xv5a")) == "imperial"
    assert file_units(ac, "jsbsim:c172x") == "imperial"      # JSBSim's XML: ft, lbf, slug
    assert file_units(ac, "wing.avl") == "SI"                # AVL lengths read in metres
