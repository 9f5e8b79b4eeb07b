"""MIL-F-8785C Levels on arrays (phugoid.qualities.batch) against the scalar evaluation, point by point.

The reference is phugoid.qualities.evaluate (the scalar checks of qualities/longitudinal.py and
lateral.py on the limits of data/mil_f_8785c.toml); the batch must give the same set of criteria,
the same Level and the same margin (to 1e-12 relative: the same float operations) at every point,
on random points and on the Level boundaries themselves, for every class, category and CAP form.
"""
from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

from phugoid.qualities import evaluate, limits
from phugoid.qualities.batch import grade_bands, levels_batch

CLASSES = ("I", "II", "II-L", "II-C", "III", "IV")
CATEGORIES = ("A", "B", "C")
N = 300


def _edges(bands):
    out = []
    for _, lo, hi in bands:
        out += [x for x in (lo, hi) if math.isfinite(x)]
    return out


def _with_edges(rng, x, edges):
    """x with a quarter of its entries replaced by boundary values (exactly on a Level boundary)."""
    x = x.copy()
    if edges:
        k = rng.choice(x.size, size=x.size // 4, replace=False)
        x[k] = rng.choice(np.array(edges, dtype=float), size=k.size)
    return x


def _points(rng, cls, cat, phase, cap_form):
    sp = limits("short_period", aircraft_class=cls, category=cat, cap_form=cap_form)
    dr = limits("dutch_roll", aircraft_class=cls, category=cat, flight_phase=phase)
    rl = limits("roll_mode", aircraft_class=cls, category=cat)
    spl = limits("spiral", aircraft_class=cls, category=cat)
    ph = limits("phugoid", aircraft_class=cls, category=cat)
    p = {}
    p["sp_omega_n"] = _with_edges(rng, rng.uniform(0.2, 6.0, N), _edges(sp.get("omega_n", ())))
    p["sp_zeta"] = _with_edges(rng, rng.uniform(-0.1, 2.5, N), _edges(sp["zeta"]))
    na = np.exp(rng.uniform(np.log(0.5), np.log(200.0), N))
    na[rng.choice(N, 10, replace=False)] = -1.0            # n/alpha <= 0: CAP not checked
    na[rng.choice(N, 10, replace=False)] = np.nan          # no n/alpha at this point
    p["n_alpha"] = na
    z = _with_edges(rng, rng.uniform(-0.2, 0.3, N), _edges(ph["zeta"]))
    z[rng.choice(N, 60, replace=False)] = np.nan          # non-oscillatory phugoid
    p["ph_zeta"] = z
    p["ph_omega_n"] = np.where(np.isnan(z), np.nan, rng.uniform(0.02, 0.3, N))
    t2 = _with_edges(rng, rng.uniform(1.0, 100.0, N), _edges(ph["t_double"]) + [6.0])
    t2[rng.choice(N, 50, replace=False)] = np.inf
    p["ph_t_double_s"] = np.where(np.isnan(z), t2, np.nan)
    w = _with_edges(rng, rng.uniform(0.1, 3.0, N), _edges(dr["omega_n"]) + [1.0] * 4)
    p["dr_omega_n"] = w
    p["dr_zeta"] = _with_edges(rng, rng.uniform(-0.1, 0.8, N), _edges(dr["zeta"]) + _edges(dr["zeta_omega_n"]))
    pb = rng.uniform(0.0, 40.0, N)
    pb[rng.choice(N, N // 3, replace=False)] = np.nan
    p["dr_phi_beta"] = pb
    tau = _with_edges(rng, rng.uniform(-2.0, 15.0, N), _edges(rl["tau"]))
    tau[rng.choice(N, 5, replace=False)] = -np.inf
    p["roll_tau_s"] = tau
    ts = _with_edges(rng, rng.uniform(0.5, 40.0, N), _edges(spl["t_double"]))
    ts[rng.choice(N, 40, replace=False)] = np.inf
    p["spiral_t_double_s"] = ts
    # some points with no mode at all (nan): not graded
    for k in ("sp_omega_n", "dr_omega_n", "roll_tau_s", "spiral_t_double_s"):
        p[k][rng.choice(N, 8, replace=False)] = np.nan
    return p


def _scalar(p, i, cls, cat, phase, cap_form):
    def f(k):
        x = float(p[k][i])
        return None if math.isnan(x) else x
    na = f("n_alpha")
    kw = dict(sp_omega_n=f("sp_omega_n"), sp_zeta=f("sp_zeta"), n_alpha=na,
              dr_omega_n=f("dr_omega_n"), dr_zeta=f("dr_zeta"), dr_phi_beta=f("dr_phi_beta"),
              roll_tau_s=f("roll_tau_s"), spiral_t_double_s=f("spiral_t_double_s"))
    if f("ph_zeta") is not None:
        kw.update(ph_zeta=f("ph_zeta"), ph_omega_n=f("ph_omega_n"), ph_t_double_s=None)
    else:
        kw.update(ph_zeta=None, ph_t_double_s=f("ph_t_double_s"))
    if kw["sp_omega_n"] is None:
        kw["sp_zeta"] = None
    if kw["dr_omega_n"] is None:
        kw["dr_zeta"] = None
    return evaluate(aircraft_class=cls, category=cat, flight_phase=phase, cap_form=cap_form, **kw)


def _same(a, b):
    if b is None:
        return math.isnan(a)
    if math.isinf(b):
        return a == b
    return a == pytest.approx(b, rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("cap_form", ["8785C", "1797"])
@pytest.mark.parametrize("cat", CATEGORIES)
@pytest.mark.parametrize("cls", CLASSES)
def test_batch_equals_scalar_evaluation(cls, cat, cap_form):
    """Every criterion, Level and margin of levels_batch equals phugoid.qualities.evaluate at 300 points."""
    rng = np.random.default_rng(zlib.crc32(f"{cls}/{cat}/{cap_form}".encode()))
    phase = "CO" if (cls == "IV" and cat == "A") else None
    p = _points(rng, cls, cat, phase, cap_form)
    batch = levels_batch(aircraft_class=cls, category=cat, flight_phase=phase, cap_form=cap_form, **p)
    for i in range(N):
        rep = _scalar(p, i, cls, cat, phase, cap_form)
        scalar = {(c.mode, c.criterion): c for c in rep.modes}
        graded = {(c.mode, c.criterion) for c in batch.criteria if c.level[i] > 0}
        assert graded == set(scalar), (i, graded ^ set(scalar))
        for key, c in scalar.items():
            b = batch.get(*key)
            assert b.level[i] == c.level, (i, key, b.value[i], b.level[i], c.value, c.level)
            assert _same(b.margin[i], c.margin), (i, key, b.margin[i], c.margin)
            if c.value is not None:
                assert _same(b.value[i], c.value), (i, key, b.value[i], c.value)
        for mode in rep.mode_names():
            assert batch.overall(mode)[i] == rep.level(mode)


def test_grade_bands_on_the_boundary_belongs_to_the_better_level():
    """MIL-F-8785C limits read 'at least' / closed ranges (qualities/criteria.py): Table IV Category B
    Level 1 0.30-2.00, so zeta = 0.30 and 2.00 are Level 1 with margin 0."""
    bands = limits("short_period", aircraft_class="I", category="B")["zeta"]
    lv, mg = grade_bands(np.array([0.30, 2.00, 0.2999, 0.15, 0.1]), bands)
    assert lv.tolist() == [1, 1, 2, 3, 4]
    assert mg[0] == 0.0 and mg[1] == 0.0
    assert mg[4] == pytest.approx(0.1 - 0.30)


def test_probabilities_sum_to_one_and_count_not_graded():
    batch = levels_batch(aircraft_class="I", category="B", roll_tau_s=np.array([0.5, 2.0, 5.0, 20.0, np.nan]))
    pr = batch.get("roll_mode", "tau").probabilities()
    assert pr == {"L1": 0.2, "L2": 0.2, "L3": 0.2, "worse": 0.2, "not_graded": 0.2}
