"""`phugoid explore` without a browser: sliders, the modified condition, the page's numbers, save-as,
the URL state and the command's errors (phugoid.explore.state, compute, views, save; cli explore).

The browser test is tests/test_explore_browser.py.
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import phugoid
from phugoid.errors import DataError, ModelError
from phugoid.explore import compute as C
from phugoid.explore import save as SV
from phugoid.explore import state as S
from phugoid.explore import views as V
from phugoid.io.aircraft_toml import builtin_path

EXE = Path(sys.executable).with_name("phugoid")


@pytest.fixture(scope="module")
def b747():
    ac = phugoid.load_aircraft("boeing747")
    return ac, ac.condition("cruise_high")


def _slider(sl, key):
    return next(s for s in sl if s.key == key)


def modified_747_file(tmp_path, cm_alpha) -> Path:
    """The built-in 747 file with cruise_high's Cm_alpha replaced in its text (independent of save.py)."""
    text = builtin_path("boeing747").read_text(encoding="utf-8")
    head, tail = text.split("[conditions.cruise_high.nondimensional]", 1)
    assert tail.count("Cm_alpha = -1.60") == 1
    p = tmp_path / "b747_modified.toml"
    p.write_text(head + "[conditions.cruise_high.nondimensional]" + tail.replace("Cm_alpha = -1.60",
                                                                              f"Cm_alpha = {cm_alpha!r}"))
    return p


def cli_modes(path, condition="cruise_high") -> dict:
    p = subprocess.run([str(EXE), "modes", str(path), "-c", condition, "--format", "json"], capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


# -- sliders --------------------------------------------------------------------------------------

def test_sliders_cover_every_derivative_mass_inertia_cg_speed_altitude(b747):
    ac, cond = b747
    sl = S.sliders(ac, cond)
    keys = [s.key for s in sl]
    assert set(cond.derivatives) <= set(keys)
    assert {"V", "altitude", "mass", "Ix", "Iy", "Iz", "xcg"} <= set(keys)
    assert len(keys) == len(set(keys))
    assert [s.group for s in sl] == sorted((s.group for s in sl), key=S.GROUPS.index)


def test_slider_range_is_the_value_plus_minus_half_with_the_value_on_the_grid(b747):
    ac, cond = b747
    cma = _slider(S.sliders(ac, cond), "Cm_alpha")
    # the file's value -1.60 (Gehlot et al. 2019, Table 3.4, cruise-high), +-50 %, step 0.01
    assert (cma.value, cma.step) == (-1.6, 0.01)
    assert cma.start == pytest.approx(-2.4, abs=1e-12) and cma.end == pytest.approx(-0.8, abs=1e-12)
    for s in S.sliders(ac, cond):
        k = (s.value - s.start) / s.step
        assert abs(k - round(k)) < 1e-6, s
        assert s.start <= s.value <= s.end
    assert S.snap(cma, -2.4000000000000004) == -2.4


def test_zero_derivative_and_sea_level_get_a_usable_range(b747):
    ac, _ = b747
    appr = ac.condition("approach")
    sl = S.sliders(ac, appr)
    cdu = _slider(sl, "CD_u")            # 0.0 in the study's approach column
    assert (cdu.start, cdu.end) == (-S.ZERO_SPAN, S.ZERO_SPAN)
    alt = _slider(sl, "altitude")        # sea level
    assert alt.start == 0.0 and alt.end == pytest.approx(S.ALTITUDE_SPAN)


def test_a_matrix_condition_has_no_sliders():
    ac = phugoid.load_aircraft("bizjet")
    assert S.sliders(ac, ac.conditions[0]) == ()


# -- the modified condition -----------------------------------------------------------------------

def test_modified_condition_is_vary_condition(b747):
    ac, cond = b747
    assert S.modified_condition(ac, cond, {"Cm_alpha": -1.6}) is cond
    got = S.modified_condition(ac, cond, {"Cm_alpha": -2.4, "mass": 250000.0, "V": 250.0})
    want = phugoid.vary_condition(ac, cond, derivatives={"Cm_alpha": -2.4}, mass=250000.0, V=250.0)
    assert got == want


def test_altitude_slider_holds_true_airspeed(b747):
    ac, cond = b747
    c = S.modified_condition(ac, cond, {"altitude": 9000.0})
    assert c.V == pytest.approx(cond.V, rel=1e-12) and c.altitude == 9000.0
    assert c.qbar == pytest.approx(cond.qbar * c.rho / cond.rho, rel=1e-12)


def test_invalid_values_say_why(b747):
    ac, cond = b747
    with pytest.raises(ModelError, match="mass = 0 kg is outside the sensible range"):
        S.modified_condition(ac, cond, {"mass": 0.0})
    with pytest.raises(DataError, match="'Cmq' is not a parameter"):
        S.modified_condition(ac, cond, {"Cmq": -20.0})


def test_url_state_round_trips(b747):
    ac, cond = b747
    sl = S.sliders(ac, cond)
    vals = {s.key: s.value for s in sl} | {"Cm_alpha": -2.4, "mass": 300000.0}
    q = S.query_text("boeing747", "cruise_high", vals, sl)
    assert q == "aircraft=boeing747&condition=cruise_high&mass=300000&Cm_alpha=-2.4"
    from urllib.parse import parse_qsl
    got, errors = S.parse_assignments(parse_qsl(q), sl)
    assert got == {"mass": 300000.0, "Cm_alpha": -2.4} and errors == []
    got, errors = S.parse_assignments([("Cm_alpha", "abc"), ("nosuch", "1"), ("mass", "inf")], sl)
    assert got == {} and len(errors) == 3 and "not a number" in errors[0] and "not a parameter" in errors[1]


# -- the page's numbers ---------------------------------------------------------------------------

def test_page_numbers_are_phugoid_modes_of_the_modified_file(b747, tmp_path):
    """The short period the page shows at Cm_alpha = -2.4 is what `phugoid modes` gives for the file
    with Cm_alpha = -2.4 (the CLI prints 6 significant digits: rel 1e-5)."""
    ac, cond = b747
    snap = C.analyse(ac, S.modified_condition(ac, cond, {"Cm_alpha": -2.4}), aircraft_class="III",
                     category="B")
    cli = cli_modes(modified_747_file(tmp_path, -2.4))
    sp = next(m for m in cli["longitudinal"]["modes"] if m["name"] == "short_period")
    assert snap.lon["short_period"].wn == pytest.approx(sp["wn"], rel=1e-5)
    assert snap.lon["short_period"].zeta == pytest.approx(sp["zeta"], rel=1e-5)
    assert snap.lon["short_period"].wn != pytest.approx(1.322, rel=1e-2)   # it moved (file: 1.322 rad/s)


def test_level_changes_when_cm_alpha_crosses_the_damping_boundary(b747):
    """MIL-F-8785C 3.2.2.1.2 (Table IV), Category B: Level 1 needs 0.30 <= zeta_sp <= 2.0, Level 2
    0.20 <= zeta_sp.  The 747 cruise-high short period has zeta 0.355 at the file's Cm_alpha -1.6
    and 0.294 at -2.4 (the slider's end)."""
    ac, cond = b747
    rows = {}
    for cma in (-1.6, -2.4):
        snap = C.analyse(ac, S.modified_condition(ac, cond, {"Cm_alpha": cma}), aircraft_class="III",
                         category="B")
        rows[cma] = {r.name: r for r in C.mode_rows(snap)}
    assert rows[-1.6]["short_period"].level == 1 and rows[-2.4]["short_period"].level == 2
    assert rows[-2.4]["short_period"].criterion == "zeta"
    assert rows[-2.4]["short_period"].margin == pytest.approx(rows[-2.4]["short_period"].zeta - 0.30, abs=1e-12)
    html = V.mode_table_html(snap)
    assert 'id="level-short_period" class="level-2">2<' in html
    assert V.LEVEL_COLOURS[1] != V.LEVEL_COLOURS[2]


def test_snapshot_has_sensitivities_and_a_response(b747):
    ac, cond = b747
    inputs = C.response_inputs(ac, cond)
    labels = list(inputs)
    assert labels[0].startswith("elevator doublet") and any(k.startswith("b747-study-1") for k in labels)
    assert any(k.startswith("aileron doublet") for k in labels) and any(k.startswith("rudder") for k in labels)
    flown = inputs["b747-study-1: single doublet impulse"]
    snap = C.analyse(ac, cond, aircraft_class="III", category="B", mode="dutch_roll", flown=flown)
    assert snap.sensitivities.mode.name == "dutch_roll"
    assert snap.response.t.size == 12001 and np.all(np.isfinite(snap.response["q"]))
    # linear: the same input on the same model as simulate_linear gives the same response
    h = phugoid.simulate_linear(phugoid.longitudinal_model(ac, cond), flown.t, {"elevator": flown.u}, outputs=())
    assert np.array_equal(h["theta"], snap.response["theta"])
    assert "Cn_beta" in V.sensitivity_html(snap)


def test_no_class_or_category_means_no_levels():
    ac = phugoid.load_aircraft("xv5a")
    cond = ac.conditions[0]
    snap = C.analyse(ac, cond, aircraft_class=None, category=None)
    assert snap.quality is None and all(r.level is None for r in C.mode_rows(snap))
    assert any("not graded" in n for n in snap.notes)
    assert 'class="level-none"' in V.mode_table_html(snap)


def test_messages_are_escaped_one_line():
    out = V.message_html(["bad <file>\n line two"], ["a note"])
    assert 'id="error">bad &lt;file&gt; line two<' in out and "a note" in out


# -- save as --------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, condition, values", [
    ("boeing747", "cruise_high", {"Cm_alpha": -2.4, "mass": 250000.0, "altitude": 10000.0, "xcg": 0.3}),
    ("boeing747", "approach", {"V": 80.0, "Cn_beta": 0.2, "Iz": 5.0e7}),
    ("xv5a", None, {"Cl_p": -0.3, "mass": 4000.0}),
])
def test_saved_file_loads_and_gives_the_page_modes(tmp_path, name, condition, values):
    ac = phugoid.load_aircraft(name)
    cond = ac.condition(condition or ac.conditions[0].name)
    c2 = S.modified_condition(ac, cond, values)
    sl = S.sliders(ac, cond)
    changes = {k: (_slider(sl, k).value, v) for k, v in values.items()}
    out = SV.save_aircraft(ac, c2, tmp_path / "new.toml", changes)
    back = phugoid.load_aircraft(out)
    assert back.condition_names == ac.condition_names and back.units == ac.units
    for build in (phugoid.longitudinal_model, phugoid.lateral_model):
        page = np.sort_complex(build(ac, c2).eigenvalues())
        saved = np.sort_complex(build(back, cond.name).eigenvalues())
        np.testing.assert_allclose(saved, page, rtol=1e-9)
        assert not np.allclose(page, np.sort_complex(build(ac, cond).eigenvalues()), rtol=1e-6)   # it moved
    for other in ac.conditions:            # the other conditions as they were
        if other.name != cond.name:
            np.testing.assert_allclose(phugoid.longitudinal_model(back, other.name).A,
                                       phugoid.longitudinal_model(ac, other.name).A, rtol=1e-12)
    assert "modified in phugoid explore" in back.notes and next(iter(values)) in back.notes


def test_save_refuses_the_original_and_existing_files(tmp_path, b747):
    ac, cond = b747
    with pytest.raises(DataError, match="original aircraft file"):
        SV.save_aircraft(ac, cond, builtin_path("boeing747"), {})
    (tmp_path / "there.toml").write_text("OLD")
    with pytest.raises(DataError, match="exists; refusing"):
        SV.save_aircraft(ac, cond, tmp_path / "there.toml", {})
    assert (tmp_path / "there.toml").read_text() == "OLD"
    with pytest.raises(DataError, match="give a file name"):
        SV.save_aircraft(ac, cond, "  ", {})
    with pytest.raises(DataError, match="does not exist"):
        SV.save_aircraft(ac, cond, tmp_path / "nodir" / "x.toml", {})


# -- the command ----------------------------------------------------------------------------------

def _run(*argv, env=None):
    return subprocess.run([str(EXE), "explore", *argv], capture_output=True, text=True, timeout=60, env=env,
                          stdin=subprocess.DEVNULL)


@pytest.mark.parametrize("argv, message", [
    (("nosuch", "--no-browser"), "no built-in aircraft or file named 'nosuch'"),
    (("boeing747", "-c", "nosuch", "--no-browser"), "unknown condition"),
    (("boeing747", "--port", "70000", "--no-browser"), "--port must be between 0 and 65535"),
    (("plane.avl", "--no-browser"), "explore opens phugoid aircraft files"),
    (("jsbsim:c172p", "--no-browser"), "explore opens phugoid aircraft files"),
])
def test_command_errors_are_one_line(argv, message):
    p = _run(*argv)
    assert p.returncode == 2 and p.stdout == ""
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("phugoid: error:") and message in lines[0], p.stderr


def test_command_usage_errors_exit_2():
    p = _run("boeing747", "--port", "eighty")
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    assert p.stderr.startswith("phugoid explore: error: argument --port: invalid int value: 'eighty'")


def test_port_in_use_is_one_line(b747):
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        p = _run("boeing747", "--port", str(s.getsockname()[1]), "--no-browser")
    assert p.returncode == 2 and p.stderr.startswith("phugoid: error: --port") and "cannot listen" in p.stderr


def test_without_bokeh_the_command_says_install_the_extra(tmp_path):
    """A `bokeh` that cannot be imported (a stub package raising ImportError first on the path)."""
    stub = tmp_path / "bokeh"
    stub.mkdir()
    (stub / "__init__.py").write_text("raise ImportError('No module named bokeh')\n")
    import os
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    p = _run("boeing747", "--no-browser", env=env)
    assert p.returncode == 2 and "install phugoid[explore]" in p.stderr and len(p.stderr.strip().splitlines()) == 1


def test_state_and_compute_do_not_import_the_web_stack():
    code = ("import sys, phugoid.explore.state, phugoid.explore.compute, phugoid.explore.views, "
            "phugoid.explore.save, phugoid.cli.main; phugoid.cli.main.build_parser(); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('bokeh', 'tornado')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == "[]", out.stderr


def test_finite_numbers_everywhere_in_the_table(b747):
    ac, cond = b747
    for r in C.mode_rows(C.analyse(ac, cond, aircraft_class="III", category="B")):
        assert math.isfinite(r.eigenvalue.real) and (r.margin is None or math.isfinite(r.margin))
