"""Command-line tests of `phugoid approx`, `tf`, `routh`, `sensitivity` and `study`.

JSON shapes are those of issue 3.  Validation values: Gehlot et al. (2019) Table 4.2
(phugoid 0.0452 rad/s, 0.7307; short period 1.3328 rad/s, 0.3530, printed digits,
theta1 = alpha1); the Routh verdict is checked against the eigenvalues (number of
sign changes = number of roots with positive real part).
"""
from __future__ import annotations

import json

import numpy as np
import pytest

import phugoid
from phugoid.cli.main import main


def run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def run_json(capsys, *argv):
    rc, out, err = run(capsys, *argv, "--format", "json")
    assert rc == 0, err
    return json.loads(out)


def test_approx_json_shape_and_table_4_2(capsys):
    d = run_json(capsys, "approx", "boeing747", "--condition", "cruise_high", "--theta1", "alpha")
    assert set(d) == {"exact", "approximations"}
    methods = {(a["mode"], a["method"]) for a in d["approximations"]}
    assert {("phugoid", m) for m in ("stengel", "napolitano", "literal", "lanchester")} <= methods
    assert {("short_period", m) for m in ("stengel", "napolitano", "literal")} <= methods
    for a in d["approximations"]:
        assert {"mode", "method", "wn", "zeta", "wn_error_pct", "zeta_error_pct"} <= set(a)
    get = {(a["mode"], a["method"]): a for a in d["approximations"]}
    assert round(get["phugoid", "napolitano"]["wn"], 4) == 0.0452
    assert round(get["phugoid", "napolitano"]["zeta"], 4) == 0.7307
    assert round(get["short_period", "nelson"]["wn"], 4) == 1.3328
    assert round(get["short_period", "nelson"]["zeta"], 4) == 0.3530
    assert {m["name"] for m in d["exact"]} == {"short_period", "phugoid"}


def test_approx_table_and_lateral(capsys):
    rc, out, _ = run(capsys, "approx", "boeing747", "-c", "cruise_high")
    assert rc == 0 and "omega_n error [%]" in out and "lanchester" in out
    d = run_json(capsys, "approx", "xv5a", "-c", "m06_sl", "--axes", "lateral")
    assert {a["method"] for a in d["approximations"]} == {"literal", "residual", "ratio", "beta_r", "beta_p_r"}
    assert all("tau_s" in a for a in d["approximations"] if a["mode"] in ("roll", "spiral"))


def test_tf_json_shape(capsys):
    d = run_json(capsys, "tf", "boeing747", "-c", "cruise_high", "--output", "alpha", "--input", "elevator")
    assert {"output", "input", "numerator", "denominator", "zeros", "poles", "gain", "dc_gain", "units"} <= set(d)
    assert d["output"] == "alpha" and d["input"] == "elevator"
    assert d["denominator"][0] == 1.0 and len(d["denominator"]) == 5
    assert all(len(z) == 2 for z in d["zeros"] + d["poles"])
    assert d["units"]["output"] == "rad" and d["units"]["input"] == "rad"
    docs = run_json(capsys, "tf", "bizjet", "--input", "throttle")
    assert isinstance(docs, list) and {x["output"] for x in docs} >= {"u", "alpha", "q", "theta", "gamma"}
    lat = run_json(capsys, "tf", "xv5a", "-c", "m06_sl", "--output", "phi", "--input", "aileron")
    assert lat["output"] == "phi" and lat["units"]["output"] == "rad"
    w = run_json(capsys, "tf", "boeing747", "-c", "cruise_high", "--output", "u", "--input", "wind_V", "--units", "SI")
    assert w["dc_gain"] == pytest.approx(1.0, rel=1e-6) and w["units"]["input"] == "m/s"


def test_tf_table_and_cramer(capsys):
    rc, out, _ = run(capsys, "tf", "boeing747", "-c", "cruise_high", "-y", "theta", "-u", "elevator", "--cramer",
                     "--script-typos", "--theta1", "alpha")
    assert rc == 0 and "Cramer" in out and "DC gain" in out and "Gehlot et al. (2019) quartic" in out


def test_routh_json_shape(capsys):
    d = run_json(capsys, "routh", "boeing747", "-c", "cruise_high")
    assert set(d) == {"coefficients", "first_column", "sign_changes", "stable", "diagnosis"}
    assert d["stable"] is True and d["sign_changes"] == 0
    lat = run_json(capsys, "routh", "xv5a", "-c", "m06_sl", "--axes", "lateral")
    ev = phugoid.lateral_model(phugoid.load_aircraft("xv5a"), "m06_sl").eigenvalues()
    assert lat["sign_changes"] == int(np.sum(ev.real > 0))
    assert lat["stable"] is (lat["sign_changes"] == 0)
    rc, out, _ = run(capsys, "routh", "bizjet")
    assert rc == 0 and "Routh array" in out and "diagnosis" in out


def test_sensitivity_cli(capsys):
    d = run_json(capsys, "sensitivity", "boeing747", "-c", "cruise_high", "--mode", "phugoid",
                 "--kind", "nondimensional", "--top", "5")
    assert d["rank_by"] == "zeta" and len(d["sensitivities"]) == 5
    assert d["mode"]["name"] == "phugoid"
    assert all(s["kind"] == "nondimensional" for s in d["sensitivities"])
    rc, out, _ = run(capsys, "sensitivity", "xv5a", "-c", "m06_sl", "--mode", "spiral", "--top", "3")
    assert rc == 0 and "tau" in out


def test_study_cli(capsys):
    d = run_json(capsys, "study", "boeing747", "-c", "cruise_high", "--vary", "airspeed=200:260:30")
    assert [p["airspeed"] for p in d["points"]] == [200.0, 230.0, 260.0]
    assert d["vary"][0]["unit"] == "m/s" and d["held_fixed"]
    d2 = run_json(capsys, "study", "boeing747", "-c", "cruise_high", "--vary", "altitude_ft=30000,40000",
                  "--vary2", "mass_pct=-10,10", "--hold", "mach")
    assert len(d2["points"]) == 4
    rc, out, _ = run(capsys, "study", "boeing747", "-c", "cruise_high", "--vary", "airspeed_kt=450,500")
    assert rc == 0 and "short_period" in out and "period [s]" in out


@pytest.mark.parametrize("argv,needle", [
    (("tf", "boeing747", "-c", "cruise_high", "--output", "bogus"), "unknown output 'bogus'"),
    (("tf", "boeing747", "-c", "cruise_high", "--output", "alpha", "--input", "rudder"), "unknown input 'rudder'"),
    (("tf", "bizjet", "--output", "n_z", "--input", "elevator"), "needs the airspeed"),
    (("study", "boeing747", "-c", "cruise_high", "--vary", "airspeed=100:300:0"), "bad range"),
    (("study", "boeing747", "-c", "cruise_high", "--vary", "speed=100:300:50"), "unknown study parameter"),
    (("study", "bizjet", "--vary", "mass_pct=-50,0,50"), "cannot be varied"),
    (("study", "boeing747", "-c", "cruise_high", "--vary", "altitude=1000", "--hold", "x"), "unknown hold"),
    (("sensitivity", "boeing747", "-c", "cruise_high", "--mode", "wobble"), "unknown mode"),
    (("sensitivity", "boeing747", "-c", "cruise_high", "--kind", "bogus"), "unknown kind"),
    (("sensitivity", "boeing747", "-c", "cruise_high", "--by", "bogus"), "unknown ranking"),
    (("approx", "boeing747", "-c", "cruise_high", "--axes", "sideways"), "unknown axes"),
    (("approx", "boeing747", "-c", "cruise_high", "--theta1", "beta"), "unknown --theta1"),
    (("routh", "boeing747", "-c", "nowhere"), "unknown condition"),
])
def test_errors_are_one_liners(capsys, argv, needle):
    rc, out, err = run(capsys, *argv)
    assert rc == 2 and out == ""
    assert err.startswith("phugoid: error:") and needle in err
    assert err.count("\n") == 1 and "Traceback" not in err


@pytest.mark.parametrize("cmd", ["approx", "tf", "routh", "sensitivity", "study"])
def test_help(capsys, cmd):
    with pytest.raises(SystemExit) as e:
        main([cmd, "--help"])
    assert e.value.code == 0
    assert "--format" in capsys.readouterr().out
