"""Bad aircraft files are refused at load time with one clean line.

Regression tests for the loader items of issue 10 ("loading" and "accepted
although wrong"): every error is a one-line ``DataError`` that names the file,
the condition (where there is one) and the key, and says what is expected;
nothing crashes with another exception, and nothing wrong loads.
"""
import math

import numpy as np
import pytest

import phugoid

# A small SI aircraft in form a with both axes (the format document's example, plus
# lateral derivatives and one elevator derivative).
FORM_A = """\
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
coefficients = { CL = 0.654, CD = 0.0430 }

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
CL_q = 5.45
Cm_q = -20.7
CL_de = 0.3
Cm_de = -1.2
CY_beta = -0.9
Cl_beta = -0.16
Cn_beta = 0.16
Cl_p = -0.34
Cn_p = -0.026
Cl_r = 0.13
Cn_r = -0.28
"""

# Form b: dimensional derivatives, per unit mass (Etkin-like numbers).
FORM_B = """\
name = "dimjet"
units = "SI"
source = "test file"

[geometry]
S = 511.0
c = 8.324
b = 59.64

[conditions.cruise]
altitude = 12192.0
V = 236.0
alpha_deg = 2.0
mass = 2.83176e5
Iy = 4.49e7

[conditions.cruise.dimensional]
per_unit = "mass"
Xu = -0.0069
Xw = 0.0139
Zu = -0.0905
Zw = -0.3149
Mu = 0.000119
Mw = -0.00159
Mq = -0.4165
Xq = 0.0
"""

# Form c: Stengel's business-jet matrix, hybrid states.
FORM_C = """\
name = "matjet"
units = "SI"
source = "test file"

[conditions.cruise]
V = 100.0

[conditions.cruise.matrix.longitudinal]
states = ["V", "gamma", "q", "alpha"]
state_units = ["m/s", "rad", "rad/s", "rad"]
inputs = ["elevator", "throttle"]
input_units = ["rad", "-"]
A = [
  [-0.0185, -9.8067, 0.0, 0.0],
  [0.0019, 0.0, 0.0, 1.2709],
  [0.0, 0.0, -1.2794, -7.9856],
  [-0.0019, 0.0, 1.0, -1.2709],
]
B = [
  [0.0, 4.6645],
  [0.0, 0.0],
  [-9.069, 0.0],
  [0.0, 0.0],
]
"""

HUGE = "1" + "0" * 400  # an integer beyond the range of a float


def write(tmp_path, text, name="ac.toml"):
    p = tmp_path / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="utf-8")
    return str(p)


def sub(text, old, new):
    assert text.count(old) == 1, old
    return text.replace(old, new)


def line_of(text, s):
    """The 1-based number of the line of ``text`` where ``s`` starts."""
    return text[:text.index(s)].count("\n") + 1


def refused(tmp_path, text, *must, key=None, condition=None):
    """Load ``text``; it must be refused with one line naming the file, the key and condition."""
    path = write(tmp_path, text)
    with pytest.raises(phugoid.DataError) as ei:
        phugoid.load_aircraft(path)
    msg = str(ei.value)
    assert "\n" not in msg and "\r" not in msg, msg
    assert msg.startswith(path), msg
    if key is not None:
        assert f"key '{key}'" in msg, msg
    if condition is not None:
        assert f"condition '{condition}'" in msg, msg
    for m in must:
        assert m in msg, (m, msg)
    return msg


def test_base_files_load(tmp_path):
    for text in (FORM_A, FORM_B, FORM_C):
        ac = phugoid.load_aircraft(write(tmp_path, text))
        model = phugoid.longitudinal_model(ac, "cruise")
        assert np.all(np.isfinite(model.A))


# --- text that is not a valid TOML document ------------------------------------------
@pytest.mark.parametrize("depth", [1000, 5000])
@pytest.mark.parametrize("kind", ["array", "table"])
def test_deep_nesting(tmp_path, depth, kind):
    nested = ("[" * depth + "1.0" + "]" * depth) if kind == "array" else ("{a = " * depth + "1.0" + "}" * depth)
    refused(tmp_path, sub(FORM_A, "mass = 2.83176e5", f"mass = {nested}"), "nested",
            f"line {line_of(FORM_A, 'mass = ')}", key="mass", condition="cruise")


def test_nesting_within_reason_is_a_type_error(tmp_path):
    refused(tmp_path, sub(FORM_A, "mass = 2.83176e5", "mass = " + "[" * 40 + "1.0" + "]" * 40),
            "expected a number", key="mass", condition="cruise")


def test_deep_nesting_in_a_multiline_matrix(tmp_path):
    text = sub(FORM_C, "  [0.0, 0.0, -1.2794, -7.9856],", "  " + "[" * 900 + "]" * 900 + ",")
    refused(tmp_path, text, "nested", f"line {line_of(FORM_C, '  [0.0, 0.0, -1.2794')}", key="A",
            condition="cruise")


def test_deep_nesting_in_a_text_field(tmp_path):
    refused(tmp_path, sub(FORM_A, 'source = "test file"', 'source = ' + "[" * 1000 + "]" * 1000),
            "nested", f"line {line_of(FORM_A, 'source = ')}")


def test_integer_with_too_many_digits_for_the_parser(tmp_path):
    refused(tmp_path, sub(FORM_A, "Iy = 4.49e7", "Iy = 1" + "0" * 5000), "digits",
            f"line {line_of(FORM_A, 'Iy = ')}", key="Iy", condition="cruise")


@pytest.mark.parametrize("text, must", [
    (FORM_A[: len(FORM_A) // 2] + "CL = [1.0,", ("not valid TOML", "line")),       # truncated
    (FORM_A + "Cm_q = -20.7\n", ("not valid TOML", f"line {FORM_A.count(chr(10)) + 1}")),  # duplicate key
    (FORM_A.replace("[geometry]", "[geometry]\nS = 1.0", 1), ("not valid TOML", "line")),
    (bytes(range(256)) * 4, ("UTF-8",)),                                              # random bytes
    (b"\x89PNG\r\n\x1a\n\x00\x00", ("UTF-8",)),
])
def test_not_toml(tmp_path, text, must):
    refused(tmp_path, text, *must)


def test_byte_order_mark_is_accepted(tmp_path):
    ac = phugoid.load_aircraft(write(tmp_path, "\ufeff" + FORM_A))
    assert ac.name == "myjet"


def test_a_directory(tmp_path):
    with pytest.raises(phugoid.DataError, match="directory"):
        phugoid.load_aircraft(str(tmp_path))


# --- numbers out of float range, booleans, wrong types -------------------------------
@pytest.mark.parametrize("old, new, key", [
    ("Iy = 4.49e7", f"Iy = {HUGE}", "Iy"),
    ("Cm_q = -20.7", f"Cm_q = -{HUGE}", "Cm_q"),
    ("CL = 0.654", f"CL = {HUGE}", "CL"),
    ("S = 511.0", f"S = {HUGE}", "S"),
])
def test_integer_too_big_for_a_float(tmp_path, old, new, key):
    refused(tmp_path, sub(FORM_A, old, new), "float", key=key)


def test_integer_too_big_in_a_matrix(tmp_path):
    refused(tmp_path, sub(FORM_C, "[0.0019, 0.0, 0.0, 1.2709]", f"[0.0019, {HUGE}, 0.0, 1.2709]"),
            "float", "row 2", key="A", condition="cruise")
    refused(tmp_path, sub(FORM_C, "[-9.069, 0.0]", f"[-9.069, {HUGE}]"), "float", key="B", condition="cruise")


def _controls(**over):
    surf = {"area": "10.0", "chord": "1.0", "inertia": "0.2", "Ch_delta": "-0.4", "Ch_deltadot": "-4.0"}
    surf.update(over)
    return FORM_A + "\n[controls.elevator]\n" + "".join(f"{k} = {v}\n" for k, v in surf.items())


@pytest.mark.parametrize("over, key, must", [
    ({"Ch_delta": HUGE}, "controls.elevator.Ch_delta", "float"),
    ({"mach": "[0.5, 0.7]", "Ch_delta": f"[-0.4, {HUGE}]"}, "controls.elevator.Ch_delta", "float"),
    ({"inertia": HUGE}, "controls.elevator.inertia", "float"),
    ({"area": "true"}, "controls.elevator.area", "expected a number"),
    ({"Ch_delta": "[true]", "mach": "[0.5]"}, "controls.elevator.Ch_delta", "expected a number"),
    ({"Ch_mach_per_deg": "0.1"}, "controls.elevator.Ch_mach_per_deg", "_per_deg"),
    ({"Ch_alpha": "1e200"}, "controls.elevator.Ch_alpha", "between"),
    ({"area": "1e200"}, "controls.elevator.area", "between"),
])
def test_controls_bad_numbers(tmp_path, over, key, must):
    refused(tmp_path, _controls(**over), must, key=key)


def test_controls_base_and_per_deg(tmp_path):
    ac = phugoid.load_aircraft(write(tmp_path, _controls()))
    assert list(ac.controls.surfaces["elevator"].derivatives["Ch_delta"]) == [-0.4]
    ac = phugoid.load_aircraft(write(tmp_path, _controls(Ch_q_per_deg="-0.01")))
    assert ac.controls.surfaces["elevator"].derivatives["Ch_q"][0] == pytest.approx(-0.01 * 180 / math.pi)


@pytest.mark.parametrize("old, new, key", [
    ('states = ["V", "gamma", "q", "alpha"]', "states = true", "states"),
    ('inputs = ["elevator", "throttle"]', "inputs = true", "inputs"),
    ('state_units = ["m/s", "rad", "rad/s", "rad"]', "state_units = 5", "state_units"),
    ('input_units = ["rad", "-"]', "input_units = 5", "input_units"),
    ('state_units = ["m/s", "rad", "rad/s", "rad"]', 'state_units = [["m/s"], "rad", "rad/s", "rad"]',
     "state_units"),
    ('states = ["V", "gamma", "q", "alpha"]', 'states = [["V"], "gamma", "q", "alpha"]', "states"),
    ('inputs = ["elevator", "throttle"]', 'inputs = [["elevator"], "throttle"]', "inputs"),
    ('input_units = ["rad", "-"]', 'input_units = [{ a = "rad" }, "-"]', "input_units"),
    ("[0.0, 0.0, -1.2794, -7.9856]", "[0.0, [0.0], -1.2794, -7.9856]", "A"),
    ("[0.0, 0.0, -1.2794, -7.9856]", "[[0.0, 0.0, -1.2794, -7.9856]]", "A"),
    ("[0.0, 0.0, -1.2794, -7.9856]", "[0.0, true, -1.2794, -7.9856]", "A"),
    ("[0.0, 0.0, -1.2794, -7.9856]", "[0.0, false, -1.2794, -7.9856]", "A"),
    ("[0.0, 0.0, -1.2794, -7.9856]", '[0.0, "0", -1.2794, -7.9856]', "A"),
    ("[-9.069, 0.0]", "[-9.069, true]", "B"),
    ("[-9.069, 0.0]", '["1.0", 0.0]', "B"),
    ("[-9.069, 0.0]", "true", "B"),
    ("[-9.069, 0.0]", "[true, true]", "B"),
    ("[0.0, 0.0, -1.2794, -7.9856]", "[0.0, 0.0, -1.2794, 1e200]", "A"),
    ("[-9.069, 0.0]", "[-9.069, 1.7976931348623157e308]", "B"),
])
def test_matrix_table_wrong_types(tmp_path, old, new, key):
    refused(tmp_path, sub(FORM_C, old, new), key=key, condition="cruise")


def test_booleans_are_not_numbers_anywhere(tmp_path):
    refused(tmp_path, sub(FORM_A, "Cm_q = -20.7", "Cm_q = true"), "expected a number", key="Cm_q")
    refused(tmp_path, sub(FORM_A, "mass = 2.83176e5", "mass = false"), "expected a number", key="mass")
    refused(tmp_path, sub(FORM_A, "S = 511.0", "S = true"), "expected a number", key="S")


@pytest.mark.parametrize("states, units", [
    ('["V", "V", "q", "alpha"]', '["m/s", "m/s", "rad/s", "rad"]'),     # a state twice
    ('["V", "x", "q", "alpha"]', '["m/s", "m", "rad/s", "rad"]'),       # no attitude
    ('["V", "w", "q", "alpha"]', '["m/s", "m/s", "rad/s", "rad"]'),     # w and alpha are one state
    ('["V", "gamma", "r", "alpha"]', '["m/s", "rad", "rad/s", "rad"]'),  # a lateral state
    ('["V", "gamma", "alpha"]', '["m/s", "rad", "rad"]'),                # no pitch rate (and 3 < 4 rows)
])
def test_matrix_states_must_be_a_complete_set(tmp_path, states, units):
    text = sub(FORM_C, '["V", "gamma", "q", "alpha"]', states)
    text = sub(text, '["m/s", "rad", "rad/s", "rad"]', units)
    refused(tmp_path, text, key="states", condition="cruise")


# --- state and input units of the wrong kind -----------------------------------------
@pytest.mark.parametrize("units, bad", [
    ('["-", "rad", "rad/s", "rad"]', "'-' for V"),
    ('["m/s", "rad", "m/s", "rad"]', "'m/s' for q"),
    ('["m/s", "rad/s", "rad/s", "rad"]', "'rad/s' for gamma"),
    ('["m/s", "rad", "rad/s", "ft"]', "'ft' for alpha"),
    ('["deg", "rad", "rad/s", "rad"]', "'deg' for V"),
])
def test_state_units_of_the_wrong_kind(tmp_path, units, bad):
    msg = refused(tmp_path, sub(FORM_C, '["m/s", "rad", "rad/s", "rad"]', units), bad,
                  key="state_units", condition="cruise")
    assert "expected" in msg


def test_input_units_of_the_wrong_kind(tmp_path):
    refused(tmp_path, sub(FORM_C, 'input_units = ["rad", "-"]', 'input_units = ["rad", "rad"]'),
            "'rad' for throttle", key="input_units", condition="cruise")
    refused(tmp_path, sub(FORM_C, 'input_units = ["rad", "-"]', 'input_units = ["-", "-"]'),
            "'-' for elevator", key="input_units", condition="cruise")


def test_units_of_the_right_kind_load(tmp_path):
    text = sub(FORM_C, '["m/s", "rad", "rad/s", "rad"]', '["kt", "deg", "deg/s", "deg"]')
    text = sub(text, 'input_units = ["rad", "-"]', 'input_units = ["deg", "1"]')
    ac = phugoid.load_aircraft(write(tmp_path, text))
    assert ac.condition("cruise").matrices["longitudinal"].state_units == ("m/s", "rad", "rad/s", "rad")


# --- [dimensional] -----------------------------------------------------------------------
@pytest.mark.parametrize("key", ["Xq_per_deg", "Xw_per_deg", "Mq_per_deg"])
def test_per_deg_in_dimensional_is_refused(tmp_path, key):
    text = sub(FORM_B, f"{key[:-8]} = ", f"{key} = ")
    refused(tmp_path, text, "_per_deg", key=key, condition="cruise")


# --- flight condition: derived quantities and physical ranges --------------------------
@pytest.mark.parametrize("old, new, key, must", [
    ("mach = 0.8", "mach = 1e200", "mach", "between"),
    ("mach = 0.8", "mach = 1e-308", "mach", "between"),
    ("mach = 0.8", "mach = 1e308", "mach", "between"),
    ("mass = 2.83176e5", "mass = 5e-324", "mass", "between"),
    ("mass = 2.83176e5", "mass = 1e200", "mass", "between"),
    ("mass = 2.83176e5", "weight = 5e-324", "weight", "between"),
    ("mass = 2.83176e5", "weight = 1e300", "weight", "between"),
    ("Iz = 6.74e7", "Iz = 1e200", "Iz", "between"),
    ("Ix = 2.47e7", "Ix = 5e-324", "Ix", "between"),
    ("Ixz = -2.12e6", "Ixz = 1e200", "Ixz", "Ixz^2 < Ix Iz"),
    ("Ixz = -2.12e6", "Ixz = -5e7", "Ixz", "Ixz^2 < Ix Iz"),
    ("S = 511.0", "S = 1e-300", "S", "between"),
    ("b = 59.64", "b = 1e300", "b", "between"),
    ("alpha_deg = 2.0", "alpha = 30.0", "alpha", "alpha_deg"),
    ("alpha_deg = 2.0", "alpha_deg = 1e300", "alpha_deg", "90"),
    ("alpha_deg = 2.0", "alpha_deg = 2.0\ngamma_deg = -120.0", "gamma_deg", "90"),
    ("alpha_deg = 2.0", "alpha_deg = 2.0\ng = 1e-300", "g", "between"),
    ("alpha_deg = 2.0", "alpha_deg = 2.0\nrho = 1e300", "rho", "between"),
    ("alpha_deg = 2.0", "alpha_deg = 2.0\nrho = 1e-300", "rho", "between"),
    ("Cm_q = -20.7", "Cm_q = -1e200", "Cm_q", "between"),
    ("CL = 0.654", "CL = 1e20", "CL", "between"),
])
def test_condition_out_of_range(tmp_path, old, new, key, must):
    msg = refused(tmp_path, sub(FORM_A, old, new), must, key=key)
    if key not in ("S", "b"):
        assert "condition 'cruise'" in msg


@pytest.mark.parametrize("new, key", [
    ("V = 1e-300", "V"), ("V = 1e300", "V"), ("V_kt = 1e-300", "V_kt"), ("qbar = 1e-300", "qbar"),
])
def test_speed_out_of_range(tmp_path, new, key):
    text = sub(FORM_A, "mach = 0.8", new)
    if key == "qbar":
        text = text.replace("altitude = 12192.0", "rho = 0.3")
    refused(tmp_path, text, "between", key=key, condition="cruise")


def test_speed_from_qbar_and_rho_out_of_range(tmp_path):
    text = sub(sub(FORM_A, "mach = 0.8", "qbar = 1e300"), "altitude = 12192.0", "rho = 1e-7")
    refused(tmp_path, text, key="qbar", condition="cruise")


def test_default_lift_coefficient_out_of_range(tmp_path):
    text = sub(FORM_A, "coefficients = { CL = 0.654, CD = 0.0430 }", "coefficients = { CD = 0.0430 }")
    text = sub(text, "mach = 0.8", "V = 0.2")
    msg = refused(tmp_path, text, key="CL", condition="cruise")
    assert "'V'" in msg and "'S'" in msg


def test_the_checks_do_not_refuse_the_built_ins():
    for name in phugoid.builtin_names():
        phugoid.load_aircraft(name)


# --- the _per_deg suffix ---------------------------------------------------------------
@pytest.mark.parametrize("old, new, key", [
    ("alpha_deg = 2.0", "alpha_deg = 2.0\ngamma_per_deg = 30.0", "gamma_per_deg"),
    ("mass = 2.83176e5", "mass_per_deg = 2.83176e5", "mass_per_deg"),
    ("S = 511.0", "S_per_deg = 511.0", "S_per_deg"),
    ("coefficients = { CL = 0.654, CD = 0.0430 }", "coefficients = { CL_per_deg = 0.654, CD = 0.0430 }",
     "CL_per_deg"),
    ("CL_u = 0.0", "CL_u_per_deg = 0.0", "CL_u_per_deg"),
    ("CTx_u = -0.086", "CTx_u = -0.086\nCTx_dT_per_deg = 0.1", "CTx_dT_per_deg"),
    ("CL_u = 0.0", "CL_u = 0.0\nCL0_per_deg = 0.3", "CL0_per_deg"),
    ('units = "SI"', 'units = "SI"\nunits_per_deg = "SI"', "units_per_deg"),
    ("alpha_deg = 2.0", "alpha_deg_per_deg = 2.0", "alpha_deg_per_deg"),
])
def test_per_deg_only_on_angle_derivatives(tmp_path, old, new, key):
    refused(tmp_path, sub(FORM_A, old, new), "_per_deg", key=key)


def test_per_deg_and_per_rad_both_given(tmp_path):
    refused(tmp_path, sub(FORM_A, "Cm_alpha = -1.033", "Cm_alpha = -1.033\nCm_alpha_per_deg = -0.018"),
            "given twice", key="Cm_alpha_per_deg", condition="cruise")


@pytest.mark.parametrize("key, value", [
    ("Cm_alpha", -1.033), ("CL_alpha", 4.92), ("Cm_q", -20.7), ("Cm_alphadot", -6.31), ("CL_de", 0.3),
    ("Cm_de", -1.2), ("Cn_beta", 0.16), ("Cl_p", -0.34), ("Cn_r", -0.28),
])
def test_per_deg_is_honoured(tmp_path, key, value):
    ref = phugoid.load_aircraft(write(tmp_path, FORM_A, "ref.toml"))
    x = value * math.pi / 180  # the same derivative per degree
    per_rad = sub(FORM_A, f"{key} = {value}", f"{key} = {x * 180 / math.pi!r}")
    per_deg = sub(FORM_A, f"{key} = {value}", f"{key}_per_deg = {x!r}")
    a = phugoid.load_aircraft(write(tmp_path, per_rad, "rad.toml"))
    b = phugoid.load_aircraft(write(tmp_path, per_deg, "deg.toml"))
    assert b.condition("cruise").derivatives[key] == pytest.approx(ref.condition("cruise").derivatives[key])
    for build in (phugoid.longitudinal_model, phugoid.lateral_model):
        np.testing.assert_allclose(build(b, "cruise").A, build(a, "cruise").A, rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(build(b, "cruise").B, build(a, "cruise").B, rtol=1e-13, atol=1e-15)


def test_angle_keys_in_degrees_stay(tmp_path):
    ac = phugoid.load_aircraft(write(tmp_path, sub(FORM_A, "alpha_deg = 2.0", "alpha_deg = 2.0\ngamma_deg = 3.0")))
    assert ac.condition("cruise").gamma0 == pytest.approx(3.0 * math.pi / 180)
    assert ac.condition("cruise").alpha0 == pytest.approx(2.0 * math.pi / 180)


# --- "did you mean" hints ----------------------------------------------------------------
def test_no_misleading_suggestion_for_axes(tmp_path):
    msg = refused(tmp_path, sub(FORM_A, "CL_u = 0.0", 'axes = "body"\nCL_u = 0.0'), "unknown key",
                  key="axes", condition="cruise")
    assert "did you mean" not in msg


@pytest.mark.parametrize("foreign, must", [
    ("CZ_alpha", ("CL", "-CZ")), ("CZ_q", ("CL", "-CZ")), ("CX_u", ("CD", "CX")), ("Cz_alpha", ("CL",)),
])
def test_foreign_force_coefficients_get_an_explicit_hint(tmp_path, foreign, must):
    msg = refused(tmp_path, sub(FORM_A, "CL_u = 0.0", f"CL_u = 0.0\n{foreign} = -5.0"), *must,
                  key=foreign, condition="cruise")
    assert "did you mean" not in msg and "Cm_alpha" not in msg


@pytest.mark.parametrize("typo, meant", [
    ("Cmq", "Cm_q"), ("Cm_alpa", "Cm_alpha"), ("cm_q", "Cm_q"), ("CM_Q", "Cm_q"), ("Cma", "Cm_alpha"),
    ("CLa", "CL_alpha"), ("Cnb", "Cn_beta"), ("Cmad", "Cm_alphadot"),
])
def test_close_suggestions_are_kept(tmp_path, typo, meant):
    refused(tmp_path, sub(FORM_A, "CL_u = 0.0", f"CL_u = 0.0\n{typo} = -5.0"), f"did you mean '{meant}'",
            key=typo, condition="cruise")


def test_no_suggestion_when_nothing_is_close(tmp_path):
    msg = refused(tmp_path, sub(FORM_A, "CL_u = 0.0", "CL_u = 0.0\nwingspan = 3.0"), key="wingspan")
    assert "did you mean" not in msg


def test_key_with_a_line_break_keeps_the_message_on_one_line(tmp_path):
    msg = refused(tmp_path, sub(FORM_A, "S = 511.0", '"S\\nsecond line" = 511.0'), "unknown key")
    assert "S\\nsecond line" in msg


def test_empty_key_names_the_missing_one(tmp_path):
    refused(tmp_path, sub(FORM_A, "Cm_q = -20.7", '"" = -20.7'), "empty", "'Cm_q'", condition="cruise")
    refused(tmp_path, sub(FORM_A, "mass = 2.83176e5", '"" = 2.83176e5'), "empty", "'mass' or 'weight'",
            condition="cruise")


def test_a_key_with_a_tab_is_named_as_it_is(tmp_path):
    refused(tmp_path, sub(FORM_A, "S = 511.0", 'S = 511.0\n"\tS2" = 1.0'), key="\tS2")


@pytest.mark.parametrize("old, new, key", [
    ("[conditions.cruise.nondimensional]", "nondimensional = {}\n[conditions.cruise.unused]", "nondimensional"),
    ("[conditions.cruise.matrix.longitudinal]", "matrix = {}\n[conditions.cruise.unused]", "matrix"),
])
def test_a_derivative_table_without_derivatives(tmp_path, old, new, key):
    text = sub(FORM_A if key == "nondimensional" else FORM_C, old, new)
    text = text[:text.index("[conditions.cruise.unused]")]
    refused(tmp_path, text, "no ", key=key, condition="cruise")


def test_text_fields_must_be_text(tmp_path):
    refused(tmp_path, sub(FORM_A, 'source = "test file"', "source = 5"), "expected a string", key="source")
    refused(tmp_path, sub(FORM_A, "altitude = 12192.0", "altitude = 12192.0\ntitle = [1, 2]"),
            "expected a string", key="title", condition="cruise")


# --- values that overflow or underflow in the conversion to SI ---------------------------
def _builtin_text(name):
    return open(phugoid.load_aircraft(name).path, encoding="utf-8").read()


def test_a_value_that_overflows_in_the_conversion_to_si(tmp_path):
    text = sub(_builtin_text("boeing747"), "qbar = 58.0", "qbar = 1.7976931348623157e308")
    refused(tmp_path, text, "float range", key="qbar", condition="approach")


def test_dynamic_pressure_out_of_range(tmp_path):
    refused(tmp_path, sub(_builtin_text("boeing747"), "qbar = 58.0", "qbar = 1e-300"), "between",
            key="qbar", condition="approach")


def test_ratio_altitudes_that_underflow_in_the_conversion(tmp_path):
    text = sub(_builtin_text("xv5a"), "altitude = [0.0, 20000.0]", "altitude = [0.0, 5e-324]")
    refused(tmp_path, text, "increasing", key="controls.aeroelastic.altitude")


def test_dimensional_derivative_out_of_range_names_the_mass_too(tmp_path):
    refused(tmp_path, sub(FORM_B, "Zw = -0.3149", "Zw = -3e7"), "Zw/m", "'mass'", key="Zw", condition="cruise")
    refused(tmp_path, sub(FORM_B, "Mq = -0.4165", "Mq = -1e300"), "Mq/Iy", "'Iy'", key="Mq", condition="cruise")
