"""Input library: standard shapes, the Gehlot et al. (2019) manoeuvres, CSV user inputs."""
from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest

from phugoid.core import inputs as I
from phugoid.errors import DataError
from phugoid.io.inputs_csv import read_input_csv

#: The study's five manoeuvres as the numbers of its script's loops, with their pages (tests/data).
STUDY = tomllib.loads((Path(__file__).parent / "data" / "b747_study_maneuvers.toml").read_text(encoding="utf-8"))


# ---------------------------------------------------------------------------
# Gehlot et al. (2019) Appendix A manoeuvres
# ---------------------------------------------------------------------------

def _script_vectors() -> dict[int, np.ndarray]:
    """Run the script's loops (``for i = a:b  de(i,1) = v/57.3; end``, transcribed in
    tests/data/b747_study_maneuvers.toml) with MATLAB's 1-based inclusive indexing, in order."""
    g, out = STUDY["grid"], {}
    for m in STUDY["maneuver"]:
        de = np.zeros(g["samples"])
        for first, last, value_deg in m["loops"]:
            de[first - 1:last] = value_deg / g["deg_per_rad"]
        out[m["number"]] = de
    return out


def test_b747_study_vectors_equal_the_script_exactly():
    """Validation: Gehlot et al. (2019), Appendix A ("Small Library of pilot maneuvers",
    pp. 33-36), its MATLAB loops executed here; tolerance 0 (bit-for-bit equality of every
    one of the 12001 samples)."""
    ref = _script_vectors()
    assert sorted(ref) == [1, 2, 3, 4, 5]
    for m in STUDY["maneuver"]:
        t, de = I.b747_study_maneuver(m["name"])
        assert de.shape == (STUDY["grid"]["samples"],) and np.count_nonzero(de) == m["nonzero_samples"]
        assert np.array_equal(de, ref[m["number"]]), f"{m['name']} differs from the script"


def test_b747_study_time_vector():
    """Validation: Gehlot et al. (2019) script ``t = [0:0.025:300]`` (12001 time steps), tol 1e-12 s."""
    t = I.b747_study_time()
    assert t.size == 12001
    assert t[0] == 0.0 and t[-1] == 300.0
    np.testing.assert_allclose(np.diff(t), 0.025, rtol=0, atol=1e-12)


@pytest.mark.parametrize("num, nonzero, checks", [
    # Gehlot et al. (2019) Appendix A, read by hand: (MATLAB index, degrees)
    (1, 10, [(200, 0), (201, -4), (205, -4), (206, 0), (1201, 4), (1205, 4), (1206, 0)]),
    # 216:400 then 400:415: sample 400 ends at +4 deg (the later loop wins)
    (2, 61, [(201, -4), (215, -4), (216, 0), (399, 0), (400, 4), (415, 4), (416, 0), (801, -2),
             (815, -2), (1001, 2), (1015, 2), (1016, 0)]),
    # 201:400 then 400:1200: sample 400 ends at 0
    (3, 399, [(201, -2), (399, -2), (400, 0), (1200, 0), (1201, 2), (1400, 2), (1401, 0)]),
    (4, 400, [(201, -2), (300, -2), (301, 0), (1601, 2), (1700, 2), (3001, -1), (3100, -1),
              (4401, 1), (4500, 1), (4501, 0)]),
    (5, 2300, [(200, 0), (201, -2), (500, -2), (501, 2), (800, 2), (801, -2), (1101, 2), (1401, -2),
               (1701, 2), (2000, 2), (2001, -2), (2500, -2), (2501, 0), (12001, 0)]),
])
def test_b747_study_samples_by_hand(num, nonzero, checks):
    """Validation: Gehlot et al. (2019) Appendix A loop ranges read by hand (MATLAB 1-based),
    amplitudes value/57.3 as in the script; exact equality."""
    _, de = I.b747_study_maneuver(num)
    assert np.count_nonzero(de) == nonzero
    for k, deg in checks:
        assert de[k - 1] == deg / 57.3, (num, k)


def test_b747_study_names_aliases_and_errors():
    assert list(I.B747_STUDY_MANEUVERS) == [f"b747-study-{k}" for k in range(1, 6)]
    t1, d1 = I.b747_study_maneuver("B747-STUDY-2")
    _, d0 = I.b747_study_maneuver("SEED003-2")      # the 0.1 name, a hidden alias
    assert np.array_equal(d0, d1) and I.maneuver_name("seed003-2") == "b747-study-2"
    _, d2 = I.b747_study_maneuver(2)
    assert np.array_equal(d1, d2)
    with pytest.raises(DataError, match="b747-study-1"):
        I.b747_study_maneuver("b747-study-6")
    with pytest.raises(DataError):
        I.b747_study_maneuver(0)


# ---------------------------------------------------------------------------
# standard shapes
# ---------------------------------------------------------------------------

T = np.arange(0, 20.0001, 0.025)


def test_step_and_pulse_edges_on_grid():
    u = I.step(T, amplitude=0.1, start=5.0)
    assert u[199] == 0 and u[200] == 0.1 and u[-1] == 0.1     # 200 * 0.025 = 5 (tolerant compare)
    p = I.pulse(T, amplitude=-0.2, start=5.0, width=1.0)
    assert np.count_nonzero(p) == 40 and p[200] == -0.2 and p[240] == 0


def test_doublet_has_zero_net_area_and_right_halves():
    d = I.doublet(T, amplitude=0.05, start=2.0, width=0.5)
    assert np.sum(d) == pytest.approx(0.0, abs=1e-15)
    assert np.count_nonzero(d == 0.05) == 20 and np.count_nonzero(d == -0.05) == 20
    assert d[np.argmax(d != 0)] == 0.05      # positive half first


def test_multi_doublet_and_3211():
    m = I.multi_doublet(T, amplitudes=(1.0, -0.5), start=1.0, width=0.5, spacing=3.0)
    assert np.count_nonzero(m) == 80 and m.max() == 1.0 and m.min() == -1.0
    u = I.three_two_one_one(T, amplitude=1.0, start=1.0, unit=0.5)
    # 3-2-1-1: +1 for 1.5 s, -1 for 1.0 s, +1 for 0.5 s, -1 for 0.5 s
    assert np.count_nonzero(u == 1.0) == 60 + 20 and np.count_nonzero(u == -1.0) == 40 + 20
    assert u[40] == 1 and u[100] == -1 and u[140] == 1 and u[160] == -1 and u[180] == 0


def test_impulse_area():
    u = I.impulse(T, area=0.01, start=3.0)
    assert np.count_nonzero(u) == 1
    assert np.sum(u) * 0.025 == pytest.approx(0.01, rel=1e-12)


def test_chirp_and_ramp():
    c = I.chirp(T, amplitude=0.1, f0_hz=0.1, f1_hz=2.0, start=2.0, duration=10.0)
    assert np.all(c[T < 2.0 - 1e-9] == 0) and np.all(c[T >= 12.0 - 1e-9] == 0)
    assert c[80] == pytest.approx(0.0, abs=1e-15)          # starts at zero phase
    assert np.max(np.abs(c)) == pytest.approx(0.1, rel=1e-3)
    r = I.ramp(T, amplitude=0.3, start=1.0, duration=2.0)
    assert r[40] == 0 and r[80] == pytest.approx(0.15) and r[120] == pytest.approx(0.3) and r[-1] == 0.3


def test_make_input_dispatch_and_errors():
    u = I.make_input("doublet", T, amplitude=0.1, start=1.0, width=1.0, unit=None)
    assert np.array_equal(u, I.doublet(T, amplitude=0.1, start=1.0, width=1.0))
    with pytest.raises(DataError, match="needs width"):
        I.make_input("pulse", T, amplitude=0.1, start=1.0)
    with pytest.raises(DataError, match="unknown input shape"):
        I.make_input("sawtooth", T, amplitude=0.1)
    with pytest.raises(DataError, match="width"):
        I.doublet(T, amplitude=0.1, start=1.0, width=0.0)
    with pytest.raises(DataError, match="increasing"):
        I.step([0.0, 1.0, 0.5], amplitude=1.0)


def test_from_samples_hold_and_linear():
    t = np.arange(0, 4.0001, 0.5)
    ts, vs = [0.0, 1.0, 2.0], [0.0, 2.0, -1.0]
    h = I.from_samples(t, ts, vs, kind="hold")
    assert list(h) == [0, 0, 2, 2, -1, -1, -1, -1, -1]
    lin = I.from_samples(t, ts, vs, kind="linear")
    assert lin[1] == pytest.approx(1.0) and lin[3] == pytest.approx(0.5)
    with pytest.raises(DataError):
        I.from_samples(t, ts, vs[:2])


# ---------------------------------------------------------------------------
# CSV user inputs
# ---------------------------------------------------------------------------

def test_read_input_csv_with_header_units(tmp_path):
    f = tmp_path / "de.csv"
    f.write_text("# pilot input\nt_s,de_deg\n0,0\n1,2\n2,-2\n3,0\n")
    tab = read_input_csv(f)
    assert tab.name == "de" and tab.unit == "rad"
    np.testing.assert_allclose(tab.values, np.radians([0, 2, -2, 0]), rtol=1e-15)
    np.testing.assert_array_equal(tab.t, [0, 1, 2, 3])


def test_read_input_csv_without_header_needs_unit(tmp_path):
    f = tmp_path / "w.csv"
    f.write_text("0,0\n10,3.0\n")
    with pytest.raises(DataError, match="unit"):
        read_input_csv(f)
    tab = read_input_csv(f, unit="ftps")
    assert tab.unit == "m/s" and tab.values[1] == pytest.approx(3 * 0.3048)


@pytest.mark.parametrize("body, match", [
    ("t_s,de_deg\n0,0\n0,1\n", "increase"),
    ("t_s,de_deg\n0,0\n1,x\n", "non-numeric"),
    ("t_s,de_deg\n0,0\n1\n", "columns"),
    ("t_s\n0\n1\n", "two columns"),
    ("", "no rows"),
])
def test_read_input_csv_errors(tmp_path, body, match):
    f = tmp_path / "bad.csv"
    f.write_text(body)
    with pytest.raises(DataError, match=match):
        read_input_csv(f)


def test_read_input_csv_missing_file(tmp_path):
    with pytest.raises(DataError, match="not found"):
        read_input_csv(tmp_path / "nope.csv")
