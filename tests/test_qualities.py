"""Tests of phugoid.qualities (MIL-F-8785C, 5 Nov 1980).

Validation source for every expected limit below (typed here independently of
the data file, so a wrong number in src/phugoid/data/mil_f_8785c.toml fails):
transcriptions of the specification's text that cite its PDF pages (sources
S2/S3 of the data file): 3.2.1.2 (p. 12), Table IV (p. 13), Figures 1-3 CAP
values (pp. 14-16), Table VI (p. 22), Tables VII and VIII (p. 23); cross-checked
with the limits table of docs/flying-qualities.md. Figure 3's Level 2 CAP and the omega_n
floors are not verified (see docs/flying-qualities.md) and are marked so below.

Boundary tests evaluate each limit at (1 - EPS) and (1 + EPS) times its value
(EPS = 1e-6, absolute for a limit of 0) and assert the Level on each side;
the specification's limits are closed, so a value exactly on a limit takes
the better Level (tested separately).
"""
from __future__ import annotations

import json
import math
import sys
import types

import pytest

from phugoid.errors import DataError, PhugoidError
from phugoid.qualities import (
    MODES, Criterion, QualityReport, dutch_roll, evaluate, evaluate_modes, limits,
    normalize_class, phugoid, roll_mode, short_period, spiral,
)
from phugoid.qualities import mil_f_8785c as spec

EPS = 1e-6
ALL_CLASSES = ("I", "II", "II-L", "II-C", "III", "IV")
CATEGORIES = ("A", "B", "C")


def below(b: float) -> float:
    return b * (1 - EPS) if b != 0 else -EPS


def above(b: float) -> float:
    return b * (1 + EPS) if b != 0 else EPS


def pick(crits, name: str) -> Criterion:
    (c,) = [c for c in crits if c.criterion == name]
    return c


def sides(table):
    """(boundary, level just below, level just above) -> two (value, level) cases."""
    for b, lo_level, hi_level in table:
        yield below(b), lo_level
        yield above(b), hi_level


# ---------------------------------------------------------------------------
# 3.2.1.2 Phugoid: Level 1 zeta >= 0.04, Level 2 zeta >= 0, Level 3 T2 >= 55 s
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("zeta, level", list(sides([(0.04, 2, 1), (0.0, 4, 2)])))
def test_phugoid_zeta_boundaries(zeta, level):
    # t_double_s is used only when zeta < 0: 10 s < 55 s, so below zeta = 0
    # the phugoid is worse than Level 3.
    (c,) = phugoid(zeta, t_double_s=10.0)
    assert c.level == level
    assert c.paragraph == "3.2.1.2"


@pytest.mark.parametrize("t2, level", list(sides([(55.0, 4, 3)])))
def test_phugoid_level3_time_to_double(t2, level):
    (c,) = phugoid(-0.01, t_double_s=t2)
    assert c.level == level


def test_phugoid_t2_from_omega():
    # T2 = ln2 / (-zeta omega_n) = ln2 / 0.01 = 69.3 s >= 55 s -> Level 3
    (c,) = phugoid(-0.01, omega_n=1.0)
    assert c.level == 3
    (c,) = phugoid(-0.02, omega_n=1.0)  # 34.7 s -> worse than Level 3
    assert c.level == 4


def test_phugoid_unstable_needs_t2():
    with pytest.raises(DataError):
        phugoid(-0.01)


def test_phugoid_non_oscillatory():
    # Split phugoid: 3.2.1.1, no aperiodic airspeed divergence for Levels 1
    # and 2; Level 3 needs a time to double of at least 6 s (S2, p. 11).
    (c,) = phugoid(None)
    assert (c.criterion, c.level, c.margin, c.paragraph) == ("t_double", 1, None, "3.2.1.1")
    assert phugoid(None, t_double_s=60.0)[0].level == 3


@pytest.mark.parametrize("t2, level", list(sides([(6.0, 4, 3)])))
def test_phugoid_split_divergence_3211(t2, level):
    (c,) = phugoid(None, t_double_s=t2)
    assert c.level == level and c.paragraph == "3.2.1.1"


def test_phugoid_margin():
    (c,) = phugoid(0.1, 0.05)
    assert c.margin == pytest.approx(0.06)
    (c,) = phugoid(0.01, 0.05)
    assert c.level == 2 and c.margin == pytest.approx(-0.03)


# ---------------------------------------------------------------------------
# 3.2.2.1.2 Short-period damping, Table IV
# ---------------------------------------------------------------------------
SP_DAMPING_SIDES = {
    # boundary, Level below it, Level above it
    "A": [(0.35, 2, 1), (1.30, 1, 2), (0.25, 3, 2), (2.00, 2, 3), (0.15, 4, 3)],
    "B": [(0.30, 2, 1), (2.00, 1, 3), (0.20, 3, 2), (0.15, 4, 3)],
    "C": [(0.35, 2, 1), (1.30, 1, 2), (0.25, 3, 2), (2.00, 2, 3), (0.15, 4, 3)],
}


@pytest.mark.parametrize("cls", ALL_CLASSES)
@pytest.mark.parametrize("cat, zeta, level",
                         [(cat, z, lv) for cat, t in SP_DAMPING_SIDES.items()
                          for z, lv in sides(t)])
def test_short_period_damping_table_iv(cls, cat, zeta, level):
    c = pick(short_period(3.0, zeta, aircraft_class=cls, category=cat), "zeta")
    assert c.level == level
    assert c.paragraph == "3.2.2.1.2" and c.verified


# ---------------------------------------------------------------------------
# 3.2.2.1.1 Short-period frequency: CAP lines of Figures 1-3
# ---------------------------------------------------------------------------
CAP_SIDES = {
    "A": [(0.28, 2, 1), (3.6, 1, 2), (0.16, 4, 2), (10.0, 2, 3)],   # Figure 1
    "B": [(0.085, 2, 1), (3.6, 1, 2), (0.038, 4, 2), (10.0, 2, 3)],  # Figure 2
    # Figure 3; the Level 2/3 lower CAP 0.096 is NOT verified (sources conflict)
    "C": [(0.16, 2, 1), (3.6, 1, 2), (0.096, 4, 2), (10.0, 2, 3)],
}


@pytest.mark.parametrize("cls", ALL_CLASSES)
@pytest.mark.parametrize("cat, cap, level",
                         [(cat, x, lv) for cat, t in CAP_SIDES.items() for x, lv in sides(t)])
def test_short_period_cap_figures(cls, cat, cap, level):
    n_alpha = 25.0
    c = pick(short_period(math.sqrt(cap * n_alpha), 0.6, n_alpha, aircraft_class=cls,
                          category=cat), "cap")
    assert c.value == pytest.approx(cap)
    assert c.level == level
    assert c.paragraph == "3.2.2.1.1"
    assert c.verified == (cat != "C")


# omega_nsp floors (NOT verified: implementations S5/S6; II-L/III unsourced)
FLOOR_SIDES = {
    ("A", "I"): [(1.0, 2, 1), (0.6, 3, 2)],
    ("A", "II"): [(1.0, 2, 1), (0.6, 3, 2)],
    ("A", "II-L"): [(1.0, 2, 1), (0.6, 3, 2)],
    ("A", "II-C"): [(1.0, 2, 1), (0.6, 3, 2)],
    ("A", "III"): [(1.0, 2, 1), (0.6, 3, 2)],
    ("A", "IV"): [(1.0, 2, 1), (0.6, 3, 2)],
    ("C", "I"): [(0.87, 2, 1), (0.6, 4, 2)],
    ("C", "II-C"): [(0.87, 2, 1), (0.6, 4, 2)],
    ("C", "IV"): [(0.87, 2, 1), (0.6, 4, 2)],
    ("C", "II"): [(0.7, 2, 1), (0.4, 3, 2)],
    ("C", "II-L"): [(0.7, 2, 1), (0.4, 3, 2)],
    ("C", "III"): [(0.7, 2, 1), (0.4, 3, 2)],
}


@pytest.mark.parametrize("cat, cls, w, level",
                         [(cat, cls, w, lv) for (cat, cls), t in FLOOR_SIDES.items()
                          for w, lv in sides(t)])
def test_short_period_omega_floor(cat, cls, w, level):
    c = pick(short_period(w, 0.6, aircraft_class=cls, category=cat), "omega_n")
    assert c.level == level
    assert not c.verified and c.note


@pytest.mark.parametrize("cls", ALL_CLASSES)
def test_short_period_category_b_has_no_floor(cls):
    crits = short_period(0.05, 0.6, 1.0, aircraft_class=cls, category="B")
    assert [c.criterion for c in crits] == ["zeta", "cap"]


def test_cap_and_floor_combine_like_the_figure():
    # Category A, n/alpha = 2 g/rad, omega = 0.9 rad/s: CAP = 0.405 is inside
    # the Level 1 CAP band, but omega is below the 1.0 rad/s floor: the point is
    # in Figure 1's Level 2 region, so the mode is Level 2.
    r = evaluate(aircraft_class="IV", category="A", sp_omega_n=0.9, sp_zeta=0.6, n_alpha=2.0)
    assert pick(r.modes, "cap").level == 1
    assert pick(r.modes, "omega_n").level == 2
    assert r.level("short_period") == 2


# MIL-HDBK-1797 CAP form (S6, not verified): CAP bands, no floors
CAP1797_SIDES = {
    "A": [(0.28, 2, 1), (3.6, 1, 2), (0.16, 3, 2), (10.0, 2, 3)],
    "B": [(0.085, 2, 1), (3.6, 1, 2), (0.038, 3, 2), (10.0, 2, 3)],
    "C": [(0.16, 2, 1), (3.6, 1, 2), (0.05, 3, 2), (10.0, 2, 3)],
}


@pytest.mark.parametrize("cat, cap, level",
                         [(cat, x, lv) for cat, t in CAP1797_SIDES.items() for x, lv in sides(t)])
def test_short_period_cap_1797_form(cat, cap, level):
    crits = short_period(math.sqrt(cap * 4.0), 0.6, 4.0, aircraft_class="IV", category=cat,
                         cap_form="1797")
    assert [c.criterion for c in crits] == ["zeta", "cap"]
    c = pick(crits, "cap")
    assert c.level == level
    assert c.paragraph == "MIL-HDBK-1797 4.2.1.2" and not c.verified


# ---------------------------------------------------------------------------
# 3.3.1.1 Dutch roll, Table VI: Level 1 minimums (zeta, zeta*omega_n, omega_n)
# ---------------------------------------------------------------------------
DR_LEVEL1 = {
    ("A", "I"): (0.19, 0.35, 1.0), ("A", "IV"): (0.19, 0.35, 1.0),
    ("A", "II"): (0.19, 0.35, 0.4), ("A", "II-L"): (0.19, 0.35, 0.4),
    ("A", "II-C"): (0.19, 0.35, 0.4), ("A", "III"): (0.19, 0.35, 0.4),
    ("B", "I"): (0.08, 0.15, 0.4), ("B", "II"): (0.08, 0.15, 0.4),
    ("B", "II-L"): (0.08, 0.15, 0.4), ("B", "II-C"): (0.08, 0.15, 0.4),
    ("B", "III"): (0.08, 0.15, 0.4), ("B", "IV"): (0.08, 0.15, 0.4),
    ("C", "I"): (0.08, 0.15, 1.0), ("C", "II-C"): (0.08, 0.15, 1.0),
    ("C", "IV"): (0.08, 0.15, 1.0),
    ("C", "II"): (0.08, 0.10, 0.4), ("C", "II-L"): (0.08, 0.10, 0.4),
    ("C", "III"): (0.08, 0.10, 0.4),
}
DR_L2 = (0.02, 0.05, 0.4)   # all categories, all classes
DR_L3 = (0.0, None, 0.4)    # '-' for zeta*omega_n


def _dr_cases():
    for (cat, cls), (z1, zw1, w1) in DR_LEVEL1.items():
        for b, lo, hi in [(z1, 2, 1), (DR_L2[0], 3, 2), (DR_L3[0], 4, 3)]:
            for v, lv in sides([(b, lo, hi)]):
                yield cat, cls, "zeta", v, lv
        for v, lv in sides([(zw1, 2, 1), (DR_L2[1], 3, 2)]):
            yield cat, cls, "zeta_omega_n", v, lv
        w_table = [(w1, 2, 1), (0.4, 4, 2)] if w1 > 0.4 else [(0.4, 4, 1)]
        for v, lv in sides(w_table):
            yield cat, cls, "omega_n", v, lv


@pytest.mark.parametrize("cat, cls, name, value, level", list(_dr_cases()))
def test_dutch_roll_table_vi(cat, cls, name, value, level):
    # Hold the other two quantities well inside Level 1 (omega = 2 rad/s).
    if name == "zeta":
        w, z = 2.0, value
    elif name == "zeta_omega_n":
        w, z = 2.0, value / 2.0
    else:
        w, z = value, 0.5
    c = pick(dutch_roll(w, z, aircraft_class=cls, category=cat), name)
    assert c.value == pytest.approx(value)
    assert c.level == level
    assert c.paragraph == "3.3.1.1" and c.verified


def test_dutch_roll_combat_row_class_iv():
    # Table VI Level 1, Category A (CO and GA), Class IV: zeta 0.4, omega_n 1.0, no zeta*omega_n.
    crits = dutch_roll(2.0, 0.39, aircraft_class="IV", category="A", flight_phase="CO")
    assert pick(crits, "zeta").level == 2
    crits = dutch_roll(2.0, 0.41, aircraft_class="IV", category="A", flight_phase="GA")
    assert pick(crits, "zeta").level == 1
    assert pick(dutch_roll(0.99, 0.5, aircraft_class="IV", category="A",
                           flight_phase="CO"), "omega_n").level == 2
    # the row applies to Class IV only; other phases use the plain row
    assert pick(dutch_roll(2.0, 0.3, aircraft_class="I", category="A",
                           flight_phase="CO"), "zeta").level == 1


def test_dutch_roll_class_iii_zeta_cap():
    # Table VI footnote: zeta_d of 0.7 is the maximum required for Class III,
    # so at omega = 0.45 rad/s, zeta = 0.7 meets zeta*omega_n although 0.315 < 0.35.
    c3 = pick(dutch_roll(0.45, 0.7, aircraft_class="III", category="A"), "zeta_omega_n")
    c2 = pick(dutch_roll(0.45, 0.7, aircraft_class="II", category="A"), "zeta_omega_n")
    assert (c3.level, c2.level) == (1, 2)
    assert c3.margin == pytest.approx(0.0, abs=1e-12)
    assert pick(dutch_roll(0.45, 0.69, aircraft_class="III", category="A"),
                "zeta_omega_n").level == 2


def test_dutch_roll_phi_beta_increment():
    # omega^2 |phi/beta| = 4 * 10 = 40 > 20: minimum zeta*omega_n rises by
    # 0.014*20 = 0.28 (L1 -> 0.43), 0.009*20 = 0.18 (L2 -> 0.23), 0.005*20 = 0.1 (L3).
    def lv(zw, pb):
        return pick(dutch_roll(2.0, zw / 2.0, aircraft_class="I", category="B", phi_beta=pb),
                    "zeta_omega_n").level
    assert (lv(0.429, 10.0), lv(0.431, 10.0)) == (2, 1)
    assert (lv(0.229, 10.0), lv(0.231, 10.0)) == (3, 2)
    assert (lv(0.099, 10.0), lv(0.101, 10.0)) == (4, 3)
    assert lv(0.16, 5.0) == 1  # 4 * 5 = 20, not greater: no increment


# ---------------------------------------------------------------------------
# 3.3.1.2 Roll mode, Table VII: maximum tau_R [s] for Levels 1, 2, 3
# ---------------------------------------------------------------------------
ROLL_MAX = {
    ("A", "I"): (1.0, 1.4, 10.0), ("A", "IV"): (1.0, 1.4, 10.0),
    ("A", "II"): (1.4, 3.0, 10.0), ("A", "II-L"): (1.4, 3.0, 10.0),
    ("A", "II-C"): (1.4, 3.0, 10.0), ("A", "III"): (1.4, 3.0, 10.0),
    **{("B", c): (1.4, 3.0, 10.0) for c in ALL_CLASSES},
    ("C", "I"): (1.0, 1.4, 10.0), ("C", "II-C"): (1.0, 1.4, 10.0),
    ("C", "IV"): (1.0, 1.4, 10.0),
    ("C", "II"): (1.4, 3.0, 10.0), ("C", "II-L"): (1.4, 3.0, 10.0),
    ("C", "III"): (1.4, 3.0, 10.0),
}


@pytest.mark.parametrize("cat, cls, tau, level",
                         [(cat, cls, t, lv) for (cat, cls), (m1, m2, m3) in ROLL_MAX.items()
                          for t, lv in sides([(m1, 1, 2), (m2, 2, 3), (m3, 3, 4)])])
def test_roll_mode_table_vii(cat, cls, tau, level):
    (c,) = roll_mode(tau, aircraft_class=cls, category=cat)
    assert c.level == level
    assert c.paragraph == "3.3.1.2" and c.verified


@pytest.mark.parametrize("tau", [-2.0, 0.0, math.inf, math.nan])
def test_roll_mode_not_converging(tau):
    (c,) = roll_mode(tau, aircraft_class="I", category="B")
    assert c.level == 4 and c.margin is None


# ---------------------------------------------------------------------------
# 3.3.1.3 Spiral, Table VIII: minimum time to double [s] for Levels 1, 2, 3
# ---------------------------------------------------------------------------
SPIRAL_MIN = {"A": (12.0, 8.0, 4.0), "B": (20.0, 8.0, 4.0), "C": (12.0, 8.0, 4.0)}


@pytest.mark.parametrize("cls", ALL_CLASSES)
@pytest.mark.parametrize("cat, t2, level",
                         [(cat, t, lv) for cat, (m1, m2, m3) in SPIRAL_MIN.items()
                          for t, lv in sides([(m1, 2, 1), (m2, 3, 2), (m3, 4, 3)])])
def test_spiral_table_viii(cls, cat, t2, level):
    (c,) = spiral(t2, category=cat, aircraft_class=cls)
    assert c.level == level
    assert c.paragraph == "3.3.1.3" and c.verified


@pytest.mark.parametrize("stable", [None, math.inf])
def test_spiral_stable_is_level1(stable):
    (c,) = spiral(stable, category="B")
    assert c.level == 1 and c.margin is None
    assert c.to_dict()["value"] is None


# ---------------------------------------------------------------------------
# Boundaries, margins, classes
# ---------------------------------------------------------------------------
def test_value_on_boundary_takes_better_level():
    assert pick(short_period(3.0, 0.35, aircraft_class="I", category="A"), "zeta").level == 1
    assert roll_mode(1.4, aircraft_class="III", category="B")[0].level == 1
    assert spiral(20.0, category="B")[0].level == 1
    assert phugoid(0.04)[0].level == 1


def test_margin_sign_convention():
    inside = pick(short_period(3.0, 0.5, aircraft_class="I", category="B"), "zeta")
    assert inside.margin == pytest.approx(0.2)        # nearer to 0.30 than to 2.00
    high = pick(short_period(3.0, 2.5, aircraft_class="I", category="B"), "zeta")
    assert (high.level, high.margin) == (3, pytest.approx(-0.5))
    (tau,) = roll_mode(2.0, aircraft_class="III", category="B")
    assert (tau.level, tau.margin) == (2, pytest.approx(-0.6))
    (t2,) = spiral(25.0, category="B")
    assert t2.margin == pytest.approx(5.0)


def test_class_ii_means_ii_l_in_category_c():
    assert normalize_class("II") == "II-L" and normalize_class("2") == "II-L"
    assert normalize_class("ii-c") == "II-C" and normalize_class("4") == "IV"
    assert (limits("roll_mode", aircraft_class="II", category="C")
            == limits("roll_mode", aircraft_class="II-L", category="C"))
    assert (limits("roll_mode", aircraft_class="II", category="C")
            != limits("roll_mode", aircraft_class="II-C", category="C"))


@pytest.mark.parametrize("bad", [dict(aircraft_class="V", category="A"),
                                 dict(aircraft_class="I", category="D")])
def test_bad_class_or_category(bad):
    with pytest.raises(DataError):
        short_period(3.0, 0.5, **bad)


@pytest.mark.parametrize("kw", [dict(omega_n=-1.0, zeta=0.5), dict(omega_n=1.0, zeta=math.nan),
                                dict(omega_n=1.0, zeta=0.5, n_alpha=0.0)])
def test_bad_numbers(kw):
    with pytest.raises(PhugoidError):
        short_period(aircraft_class="I", category="A", **kw)


# ---------------------------------------------------------------------------
# Report and JSON shape (issue 7)
# ---------------------------------------------------------------------------
def test_issue_example_boeing747_cruise_high():
    """Validation: a correct stability-axis model of the 747 cruise-high case gives the short period
    omega_n = 1.322 rad/s, zeta = 0.355 (Gehlot et al. (2019) Table 4.1 prints 1.3201, 0.3555;
    docs/validation.md). Issue 7's example JSON grades it, Class III Category B, as
    {"criterion": "zeta", "value": 0.355, "level": 1, "margin": 0.055,
    "paragraph": "3.2.2.1.2"}: Table IV Category B Level 1 is 0.30-2.00.
    Tolerance 1e-12 on the margin."""
    r = evaluate(aircraft_class="III", category="B", sp_omega_n=1.322, sp_zeta=0.355)
    d = r.to_dict()
    assert (d["class"], d["category"]) == ("III", "B")
    first = d["modes"][0]
    assert first == {"mode": "short_period", "criterion": "zeta", "value": 0.355, "level": 1,
                     "margin": pytest.approx(0.055, abs=1e-12), "paragraph": "3.2.2.1.2"}


def test_report_json_shape_and_overall():
    r = evaluate(aircraft_class="IV", category="A", sp_omega_n=3.0, sp_zeta=0.2, n_alpha=20.0,
                 ph_zeta=0.05, ph_omega_n=0.06, dr_omega_n=2.5, dr_zeta=0.25, roll_tau_s=0.8,
                 spiral_t_double_s=30.0)
    d = json.loads(json.dumps(r.to_dict()))   # strict JSON round trip
    assert set(d) == {"class", "category", "modes"}
    keys = {"mode", "criterion", "value", "level", "margin", "paragraph"}
    assert all(set(e) == keys for e in d["modes"])
    overall = [e for e in d["modes"] if e["criterion"] == "overall"]
    assert [e["mode"] for e in overall] == list(MODES)
    for e in overall:
        worst = max(x["level"] for x in d["modes"]
                    if x["mode"] == e["mode"] and x["criterion"] != "overall")
        assert e["level"] == worst
    # each mode's entries are contiguous and end with its overall entry
    modes_seq = [e["mode"] for e in d["modes"]]
    for m in MODES:
        idx = [i for i, x in enumerate(modes_seq) if x == m]
        assert idx == list(range(idx[0], idx[-1] + 1))
        assert d["modes"][idx[-1]]["criterion"] == "overall"
    sp = r.overall("short_period")
    assert sp.level == 3 and sp.paragraph == "3.2.2.1.2"   # zeta 0.2 < 0.25
    assert r.worst_level == 3
    assert "short_period" in r.table() and "overall" in r.table()


def test_report_is_frozen_and_skips_missing_modes():
    r = evaluate(aircraft_class="I", category="C", roll_tau_s=0.9)
    assert isinstance(r, QualityReport)
    assert r.mode_names() == ("roll_mode",)
    with pytest.raises(Exception):
        r.category = "A"  # type: ignore[misc]
    assert r.level("short_period") is None


def test_evaluate_modes_duck_typed():
    M = types.SimpleNamespace

    class Table(dict):
        pass

    lon = Table(short_period=M(wn=1.322, zeta=0.355, tau_s=None, t_double_s=None),
                phugoid=M(wn=0.0332, zeta=0.961, tau_s=None, t_double_s=None))
    lat = Table(dutch_roll=M(wn=1.0, zeta=0.1, tau_s=None, t_double_s=None),
                roll=M(wn=None, zeta=None, tau_s=1.2, t_double_s=None),
                spiral=M(wn=None, zeta=None, tau_s=-50.0, t_double_s=35.0))
    r = evaluate_modes(lon, lat, aircraft_class="III", category="B", n_alpha=10.0)
    assert r.mode_names() == MODES
    assert r.level("spiral") == 1 and r.level("roll_mode") == 1
    assert pick(r.criteria("dutch_roll"), "zeta_omega_n").level == 2


# ---------------------------------------------------------------------------
# Data file: every section states its paragraph and how it was verified
# ---------------------------------------------------------------------------
def test_data_file_records_verification():
    d = spec.data()
    sections = [d["phugoid"], d["speed_stability"], d["short_period"]["damping"], d["dutch_roll"], d["roll_mode"],
                d["spiral"], d["short_period"]["cap_1797"],
                *d["short_period"]["frequency"]["cap"].values(),
                *d["short_period"]["frequency"]["omega_n_floor"]]
    for s in sections:
        assert isinstance(s["verified"], bool)
        assert s["status"] in ("transcription", "implementations", "conflict", "unsourced")
        assert s["verified"] == (s["status"] == "transcription")
        assert s["how"]


# ---------------------------------------------------------------------------
# Command line (against a stand-in of the top-level API)
# ---------------------------------------------------------------------------
@pytest.fixture
def fake_api(monkeypatch):
    import phugoid
    from phugoid.errors import ModelError

    M = types.SimpleNamespace

    class Table(dict):
        pass

    cond = M(name="cruise_high")
    aircraft = M(name="fake747", conditions=(cond,), aircraft_class="III", category=None)

    def lateral(ac, c):
        raise ModelError("no lateral derivatives for condition 'cruise_high'")

    monkeypatch.setattr(phugoid, "load_aircraft", lambda name: aircraft, raising=False)
    monkeypatch.setattr(phugoid, "longitudinal_model", lambda ac, c: "LON", raising=False)
    monkeypatch.setattr(phugoid, "lateral_model", lateral, raising=False)
    monkeypatch.setattr(phugoid, "find_modes", lambda m: Table(
        short_period=M(name="short_period", wn=1.322, zeta=0.355, tau_s=None,
                       t_double_s=None, t_half_s=None),
        phugoid=M(name="phugoid", wn=0.0332, zeta=0.961, tau_s=None, t_double_s=None,
                  t_half_s=None)), raising=False)
    monkeypatch.setattr(phugoid, "n_alpha", lambda ac, c: 10.0, raising=False)
    return aircraft


def test_cli_json(fake_api, capsys):
    from phugoid.cli.main import main
    assert main(["qualities", "fake747", "--condition", "cruise_high", "--category", "B",
                 "--format", "json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert (d["class"], d["category"]) == ("III", "B")
    assert d["modes"][0] == {"mode": "short_period", "criterion": "zeta", "value": 0.355,
                             "level": 1, "margin": 0.055, "paragraph": "3.2.2.1.2"}


def test_cli_table_and_missing_category(fake_api, capsys):
    from phugoid.cli.main import main
    assert main(["qualities", "fake747", "--condition", "cruise_high", "--class", "II",
                 "--category", "C"]) == 0
    out = capsys.readouterr().out
    assert "class II" in out and "lateral" in out
    assert main(["qualities", "fake747", "--condition", "cruise_high"]) == 2
    err = capsys.readouterr().err
    assert "--category" in err and len(err.strip().splitlines()) == 1


def test_cli_unknown_condition(fake_api, capsys):
    from phugoid.cli.main import main
    assert main(["qualities", "fake747", "--condition", "nope", "--category", "B"]) == 2
    assert "cruise_high" in capsys.readouterr().err


# ---------------------------------------------------------------------------
# Verdicts that rest on assumed data are estimates (issue 10)
# ---------------------------------------------------------------------------
def _phugoid_cli(*args):
    import pathlib
    import subprocess
    exe = pathlib.Path(sys.executable).with_name("phugoid")
    return subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=60)


def _entries(stdout, mode):
    return [e for e in json.loads(stdout)["modes"] if e["mode"] == mode]


def test_xv5a_phugoid_verdict_is_marked_estimate_in_cli_json():
    """Regression (issue 10): the XV-5A phugoid rests on an assumed trim C_D1 and a
    speed-independent thrust (GE (1964) gives neither in its text), so its verdict
    (m08_sl: Level 3 on T2 = 32.6 s, where GE (1964), in its text on Figure 3.35,
    gives 37.5 s for the divergent aperiodic mode) is an estimate: the built-in
    file's `assumed` table says so and the JSON entries carry it."""
    r = _phugoid_cli("qualities", "xv5a", "-c", "m08_sl", "--format", "json")
    assert r.returncode == 0, r.stderr
    ph = _entries(r.stdout, "phugoid")
    assert ph and all(e.get("estimate") is True and "C_D1" in e["basis"] for e in ph)
    for mode in ("short_period", "dutch_roll", "roll_mode", "spiral"):
        assert all("estimate" not in e for e in _entries(r.stdout, mode)), mode
    assert "phugoid: an estimate" in r.stderr


def _with_assumed(tmp_path, text):
    import pathlib

    import phugoid
    src = pathlib.Path(phugoid.load_aircraft("boeing747").path).read_text(encoding="utf-8")
    p = tmp_path / "b747_assumed.toml"
    p.write_text(src + "\n" + text, encoding="utf-8")
    return p


def test_assumed_tables_reach_the_condition_and_the_cli(tmp_path):
    """The top-level `assumed` table applies to every condition; a condition's own
    table adds modes and overrides the basis of a mode."""
    import phugoid
    p = _with_assumed(tmp_path, '[assumed]\nphugoid = "drag assumed"\n\n'
                                '[conditions.cruise_high.assumed]\nphugoid = "thrust law assumed"\n'
                                'dutch_roll = "Cn_r   assumed"\n')
    ac = phugoid.load_aircraft(p)
    assert dict(ac.condition("cruise_high").assumed) == {"phugoid": "thrust law assumed",
                                                         "dutch_roll": "Cn_r assumed"}
    assert dict(ac.condition("approach").assumed) == {"phugoid": "drag assumed"}
    r = _phugoid_cli("qualities", str(p), "-c", "cruise_high", "--format", "json")
    assert r.returncode == 0, r.stderr
    assert {e["basis"] for e in _entries(r.stdout, "phugoid")} == {"thrust law assumed"}
    assert {e["basis"] for e in _entries(r.stdout, "dutch_roll")} == {"Cn_r assumed"}
    assert all("estimate" not in e for e in _entries(r.stdout, "short_period"))
    table = _phugoid_cli("qualities", str(p), "-c", "cruise_high").stdout
    rows = [ln for ln in table.splitlines() if ln.startswith(("phugoid", "short_period"))]
    assert rows and all(("(estimate)" in ln) == ln.startswith("phugoid") for ln in rows)
    assert "note: phugoid: an estimate, resting on assumed data: thrust law assumed" in table


@pytest.mark.parametrize("text, key", [
    ('[assumed]\nphugiod = "x"\n', "assumed.phugiod"),
    ('[assumed]\nphugoid = 3\n', "assumed.phugoid"),
    ('[assumed]\nphugoid = "  "\n', "assumed.phugoid"),
    ('[conditions.approach.assumed]\nspiral = ["x"]\n', "assumed.spiral"),
])
def test_bad_assumed_table_is_a_one_line_error(tmp_path, text, key):
    """Unknown mode (with a hint), a basis that is not text, or empty: refused in one line."""
    import phugoid
    p = _with_assumed(tmp_path, text)
    with pytest.raises(DataError) as exc:
        phugoid.load_aircraft(p)
    msg = str(exc.value)
    assert len(msg.splitlines()) == 1 and str(p) in msg
    assert exc.value.key == key
    if "phugiod" in text:
        assert "did you mean 'phugoid'" in msg


def test_evaluate_marks_assumed_modes_as_estimates():
    """Python API: `assumed` marks every criterion of the mode and its overall entry."""
    r = evaluate(aircraft_class="III", category="B", sp_omega_n=1.322, sp_zeta=0.355,
                 ph_zeta=0.05, ph_omega_n=0.06, assumed={"phugoid": "C_D1 assumed"})
    ph = r.criteria("phugoid") + (r.overall("phugoid"),)
    assert all(c.estimate and c.basis == "C_D1 assumed" for c in ph)
    assert not any(c.estimate for c in r.criteria("short_period"))
    assert r.to_dict()["modes"][-1] == {"mode": "phugoid", "criterion": "overall", "value": None,
                                        "level": 1, "margin": None, "paragraph": "3.2.1.2",
                                        "estimate": True, "basis": "C_D1 assumed"}
    assert r.level_text("phugoid") == "1 (estimate)" and r.level_text("short_period") == "1"
    assert r.level_text("spiral") == "-"
    assert r.notes[-1] == "phugoid: an estimate, resting on assumed data: C_D1 assumed"
    # a mode not checked is not marked and gets no note
    r2 = evaluate(aircraft_class="III", category="B", roll_tau_s=1.0, assumed={"phugoid": "x"})
    assert r2.notes == () and not any(c.estimate for c in r2.modes)
    with pytest.raises(DataError):
        evaluate(aircraft_class="III", category="B", roll_tau_s=1.0, assumed={"phugiod": "x"})


def test_format_level_estimate():
    from phugoid.qualities import format_level
    assert format_level(3, estimate=True) == "3 (estimate)"
    assert format_level(4, estimate=True) == ">3 (estimate)"
    assert (format_level(4), format_level(None, estimate=True)) == (">3", "-")
