"""Linear-model defects of the bad-input issue: regression tests (each failed before its fix).

Independent numbers: the eigenvalues of the matrix as given (numpy), not phugoid's own output.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import phugoid
from phugoid.errors import ModelError

# A body-axis lateral matrix (v, p, r, phi, psi) at a pitch attitude theta_e = 10 deg: v-dot carries
# g sin(theta_e) psi, so the heading is not neutral (Cook, Flight Dynamics Principles, 3rd ed.,
# ch. 4, the lateral equations in body axes).  Numbers chosen for the test, SI.
G, TH = 9.80665, math.radians(10.0)
A5 = [
    [-0.12, 0.0, -150.0, G * math.cos(TH), G * math.sin(TH)],
    [-0.03, -1.6, 0.45, 0.0, 0.0],
    [0.012, -0.05, -0.35, 0.0, 0.0],
    [0.0, 1.0, math.tan(TH), 0.0, 0.0],
    [0.0, 0.0, 1.0 / math.cos(TH), 0.0, 0.0],
]


def _toml(A, states=("v", "p", "r", "phi", "psi")):
    units = {"v": "m/s", "p": "rad/s", "r": "rad/s", "phi": "rad", "psi": "rad"}
    rows = ",\n".join("  [" + ", ".join(repr(float(x)) for x in row) + "]" for row in A)
    return f'''name = "lat5"
units = "SI"
source = "test"
[geometry]
S = 50.0
b = 10.0
c = 5.0
[conditions.c]
V = 152.0
[conditions.c.matrix.lateral]
states = {list(states)!r}
state_units = {[units[s] for s in states]!r}
inputs = ["aileron"]
input_units = ["rad"]
A = [
{rows}
]
B = [[0.0], [-2.0], [0.1], [0.0], [0.0]]
'''.replace("'", '"')


def test_a_psi_column_is_never_dropped(tmp_path):
    f = tmp_path / "lat5.toml"
    f.write_text(_toml(A5))
    ac = phugoid.load_aircraft(f)
    with pytest.raises(ModelError, match="psi"):
        phugoid.lateral_model(ac, "c", form="beta")
    m = phugoid.lateral_model(ac, "c", form="fifth")
    ours = np.sort_complex(np.linalg.eigvals(m.A))
    given = np.sort_complex(np.linalg.eigvals(np.array(A5)))
    np.testing.assert_allclose(ours, given, rtol=1e-10, atol=1e-12)
    # the modes table uses the 5-state model by default, so the spiral is the given matrix's
    from phugoid.cli.commands.modes import analyse
    spiral = analyse(ac, ac.condition("c"), "lateral")["lateral"]["spiral"].eigenvalue.real
    real = [x.real for x in given if abs(x.imag) < 1e-9 and abs(x.real) < 0.1 and abs(x.real) > 1e-9]
    assert spiral == pytest.approx(min(real, key=abs), rel=1e-9)


def test_a_zero_psi_column_still_gives_the_four_state_model(tmp_path):
    A = np.array(A5)
    A[0, 4] = 0.0
    f = tmp_path / "lat5.toml"
    f.write_text(_toml(A))
    m = phugoid.lateral_model(phugoid.load_aircraft(f), "c", form="v")
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(m.A)),
                               np.sort_complex(np.linalg.eigvals(A[:4, :4])), rtol=1e-10, atol=1e-12)


def test_a_round_off_heading_root_is_neutral(tmp_path):
    """A heading root of 5.7e-17 1/s (round-off of a given matrix) has no time to double."""
    A = np.array(A5)
    A[0, 4] = 0.0
    A[4, 4] = 5.7e-17
    f = tmp_path / "lat5.toml"
    f.write_text(_toml(A))
    t = phugoid.find_modes(phugoid.lateral_model(phugoid.load_aircraft(f), "c", form="fifth"))
    h = t["heading"]
    assert h.eigenvalue == 0 and h.t_double_s is None and h.t_half_s is None and h.tau_s is None


ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]
B747 = (ROOT / "src/phugoid/data/aircraft/boeing747.toml").read_text(encoding="utf-8")


def _b747(tmp_path, old, new):
    assert old in B747
    f = tmp_path / "b747.toml"
    f.write_text(B747.replace(old, new, 1))
    return f, phugoid.load_aircraft(f)


def test_zero_lift_gives_no_nan_approximation(tmp_path):
    """CL = 0 at cruise_high: the Lanchester phugoid (L/D = 0) is "not defined here", not NaN."""
    import warnings

    _, ac = _b747(tmp_path, "CL = 0.52,", "CL = 0.0,")
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        table = phugoid.approximations(ac, "cruise_high")
    for a in table.approximations:
        for x in (a.wn, a.zeta, a.tau_s):
            assert x is None or math.isfinite(x)
    lan = table.get("phugoid", "lanchester")
    assert lan.wn is None and lan.note.startswith("not defined here")


def test_a_huge_coefficient_names_file_condition_and_key(tmp_path):
    f = tmp_path / "b747.toml"
    f.write_text(B747.replace("CL = 0.52,", "CL = 1e200,", 1))
    with pytest.raises(phugoid.PhugoidError) as e:      # refused at load (range check) or at the model
        phugoid.longitudinal_model(phugoid.load_aircraft(f), "cruise_high")
    msg = str(e.value)
    assert str(f) in msg and "cruise_high" in msg and "'CL'" in msg and "\n" not in msg


def test_routh_array_overflow_is_an_error():
    with pytest.raises(phugoid.DataError, match="overflows"):
        phugoid.routh_hurwitz([1.0, 1e-160, 1e154, 1e154, 1e154])


def test_dc_gain_of_a_zero_response_is_zero_and_of_an_integrator_unbounded():
    m = phugoid.LinearModel(np.array([[0.0, 1.0], [0.0, -1.0]]), np.array([[0.0, 0.0], [1.0, 0.0]]),
                            ("x", "v"), ("m", "m/s"), ("f", "g"), ("N", "N"))
    tf = phugoid.transfer_function(m, output="v", input="g")
    assert tf.dc_gain == 0.0
    tf = phugoid.transfer_function(m, output="x", input="f")
    assert math.isinf(tf.dc_gain) and tf.dc_gain_text().startswith("unbounded")


def test_a_tiny_derivative_has_a_finite_sensitivity(tmp_path):
    _, ac = _b747(tmp_path, "Cm_q = -25.5", "Cm_q = 1e-320") if "Cm_q = -25.5" in B747 else (None, None)
    if ac is None:
        pytest.skip("747 file layout changed")
    t = phugoid.mode_sensitivities(ac, "cruise_high", "short_period", kinds=("nondimensional",))
    s = t.get("Cm_q")
    assert math.isfinite(s.dlambda.real) and math.isfinite(s.dlambda.imag) and abs(s.dlambda) > 0


def test_a_model_too_large_to_analyse_names_the_key(tmp_path):
    """A model whose matrix overflows (here built from a given matrix with an entry of 1e200) is refused
    with the file, the condition and the key, not passed on to the eigenvalue solver."""
    A = np.array(A5)
    A[1, 1] = -1e200
    f = tmp_path / "lat5.toml"
    f.write_text(_toml(A))
    try:
        ac = phugoid.load_aircraft(f)
    except phugoid.DataError as exc:          # the loader's range check may refuse it first
        assert str(f) in str(exc) and "\n" not in str(exc)
        return
    with pytest.raises(ModelError) as e:
        phugoid.lateral_model(ac, "c", form="fifth")
    assert str(f) in str(e.value) and "'c'" in str(e.value)


def _lat_dim(tmp_path, name, *, inertia_axes, Ix, Iz, Ixz, per_unit, d):
    rows = "\n".join(f"{k} = {v!r}" for k, v in d.items())
    text = f'''name = "{name}"
units = "SI"
source = "test"
[geometry]
S = 50.0
b = 15.0
c = 3.5
[conditions.c]
V = 150.0
altitude = 3000.0
alpha_deg = 8.0
mass = 20000.0
inertia_axes = "{inertia_axes}"
Ix = {Ix!r}
Iy = 250000.0
Iz = {Iz!r}
Ixz = {Ixz!r}
[conditions.c.dimensional]
axes = "stability"
per_unit = "{per_unit}"
{rows}
'''
    f = tmp_path / f"{name}.toml"
    f.write_text(text)
    return phugoid.load_aircraft(f)


def test_per_unit_mass_moments_use_the_inertias_of_the_derivatives_axes(tmp_path):
    """Stability-axis derivatives per unit inertia (L/I_x, N/I_z) with body-axis inertias at alpha0 = 8 deg
    are scaled by the stability-axis inertias (the rotation of aircraft.rotate_inertia, Etkin & Reid eq.
    4.8), as the model itself uses them: the modes equal those of the same aircraft with its inertias
    given in stability axes (tolerance 1e-10). Before, the roll root differed by 0.8 %."""
    from phugoid.aircraft import rotate_inertia

    Ixb, Izb, Ixzb = 150000.0, 400000.0, 5000.0
    Ixs, Izs, Ixzs = rotate_inertia(Ixb, Izb, Ixzb, math.radians(8.0))
    per_mass = {"Yv": -0.12, "Lv": -0.02, "Lp": -1.5, "Lr": 0.4, "Nv": 0.008, "Np": -0.05, "Nr": -0.3,
                "L_da": 0.9, "N_dr": -0.6}
    body = _lat_dim(tmp_path, "body", inertia_axes="body", Ix=Ixb, Iz=Izb, Ixz=Ixzb, per_unit="mass",
                    d=per_mass)
    stab = _lat_dim(tmp_path, "stab", inertia_axes="stability", Ix=Ixs, Iz=Izs, Ixz=Ixzs, per_unit="mass",
                    d=per_mass)
    eb = np.sort_complex(np.linalg.eigvals(phugoid.lateral_model(body, "c").A))
    es = np.sort_complex(np.linalg.eigvals(phugoid.lateral_model(stab, "c").A))
    np.testing.assert_allclose(eb, es, rtol=1e-10, atol=1e-12)
    # and both equal the absolute derivatives scaled by hand with the stability-axis inertias
    scale = {"Y": 20000.0, "L": Ixs, "N": Izs}
    absolute = {k: v * scale[k[0]] for k, v in per_mass.items()}
    ab = _lat_dim(tmp_path, "abs", inertia_axes="stability", Ix=Ixs, Iz=Izs, Ixz=Ixzs, per_unit="absolute",
                  d=absolute)
    ea = np.sort_complex(np.linalg.eigvals(phugoid.lateral_model(ab, "c").A))
    np.testing.assert_allclose(eb, ea, rtol=1e-10, atol=1e-12)


def test_participation_factors_of_a_defective_matrix_are_finite():
    """A Jordan block has parallel eigenvectors (singular R): the participation factors that name the
    control-surface modes are still finite, each column summing to 1 (least-squares left vectors)."""
    from phugoid.core.controls_free import participation

    _, vecs = np.linalg.eig(np.array([[0.0, 1.0], [0.0, 0.0]]))
    P = participation(vecs)
    assert np.all(np.isfinite(P))
    np.testing.assert_allclose(P.sum(axis=0), 1.0, rtol=1e-12)
