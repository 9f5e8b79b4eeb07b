"""Tests of phugoid.linear.sensitivity and phugoid.core.sensitivity.

Validation: every eigenvector-based derivative d lambda/d p is checked against
central finite differences of the eigenvalue itself (independent computation),
relative tolerance 1e-4 of |d lambda/d p|; the eigenvalue-sensitivity identities
sum_i dlambda/dA_ii = 1 and sum_ij A_ij dlambda/dA_ij = lambda (Wilkinson 1965,
ch. 2) to 1e-10; the chain rule between nondimensional and dimensional derivatives.
No value here is copied from our own output.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import phugoid
from phugoid.core import sensitivity as CS
from phugoid.errors import ModelError
from phugoid.linear.sensitivity import finite_difference, mode_sensitivities

REL = 1e-4


def _check(table, floor_frac=1e-9):
    big = max(abs(s.dlambda) * max(abs(s.value), 1.0) for s in table.sensitivities)
    n = 0
    for s in table.sensitivities:
        floor = floor_frac * big / max(abs(s.value), 1.0)
        err = abs(s.dlambda - s.fd_dlambda)
        assert err <= REL * max(abs(s.dlambda), floor), (s.parameter, s.kind, s.dlambda, s.fd_dlambda)
        n += 1
    return n


@pytest.mark.parametrize("acname,cname,mode", [
    ("boeing747", "cruise_high", "phugoid"), ("boeing747", "cruise_high", "short_period"),
    ("boeing747", "approach", "phugoid"), ("bizjet", "cruise", "phugoid"), ("bizjet", "cruise", "short_period"),
    ("xv5a", "m06_sl", "dutch_roll"), ("xv5a", "m06_sl", "roll"), ("xv5a", "m08_20k", "spiral"),
])
def test_against_finite_differences(acname, cname, mode):
    """Eigenvector formula against central differences of the eigenvalue, rel. 1e-4."""
    t = mode_sensitivities(phugoid.load_aircraft(acname), cname, mode, check=True)
    assert _check(t) > 10


def test_derived_wn_zeta_against_fd():
    """d omega_n/dp and d zeta/dp against central differences of omega_n and zeta, rel. 1e-4."""
    ac = phugoid.load_aircraft("boeing747")
    t = mode_sensitivities(ac, "cruise_high", "phugoid", kinds=("nondimensional",))
    cond = ac.condition("cruise_high")
    import dataclasses
    for name in ("Cm_alpha", "CL_u", "CTx_u", "Cm_q"):
        s = t.get(name)
        h = 1e-5 * abs(s.value)
        def mode(x):
            c = dataclasses.replace(cond, derivatives={**cond.derivatives, name: x})
            return phugoid.find_modes(phugoid.longitudinal_model(ac, c))["phugoid"]
        mp, mm = mode(s.value + h), mode(s.value - h)
        assert s.dwn == pytest.approx((mp.wn - mm.wn) / (2 * h), rel=REL)
        assert s.dzeta == pytest.approx((mp.zeta - mm.zeta) / (2 * h), rel=REL)


def test_real_root_dtau():
    t = mode_sensitivities(phugoid.load_aircraft("xv5a"), "m06_sl", "roll", kinds=("nondimensional",))
    s = t.get("Cl_p")
    lam = t.mode.eigenvalue.real
    assert s.dtau == pytest.approx(s.dlambda.real / lam ** 2, rel=1e-12)
    assert s.dzeta is None and s.dwn is None


def test_entry_sensitivity_identities():
    """sum_i S_ii = 1 and sum_ij A_ij S_ij = lambda for every eigenvalue (Wilkinson, ch. 2)."""
    rng = np.random.default_rng(4)
    A = rng.normal(size=(5, 5))
    for lam in np.linalg.eigvals(A):
        S = CS.entry_sensitivity(A, lam)
        assert np.trace(S) == pytest.approx(1.0, abs=1e-10)
        assert np.sum(A * S) == pytest.approx(lam, abs=1e-10)
        dA = rng.normal(size=(5, 5))
        assert CS.eigenvalue_derivative(A, dA, lam) == pytest.approx(np.sum(dA * S), abs=1e-10)


def test_chain_rule_nondimensional_dimensional():
    """d lambda/d Cm_alpha = d lambda/d M_w * dM_w/dCm_alpha with M_w = qbar S c Cm_alpha / V (Roskam)."""
    ac = phugoid.load_aircraft("boeing747")
    cond = ac.condition("cruise_high")
    t = mode_sensitivities(ac, cond, "short_period", kinds=("nondimensional", "dimensional"))
    g = ac.geometry
    k = cond.qbar * g.S * g.c / cond.V
    assert t.get("Cm_alpha").dlambda == pytest.approx(t.get("Mw").dlambda * k, rel=1e-6)
    k2 = cond.qbar * g.S * g.c ** 2 / (2 * cond.V)
    assert t.get("Cm_q").dlambda == pytest.approx(t.get("Mq").dlambda * k2, rel=1e-6)


def test_finite_difference_function():
    ac = phugoid.load_aircraft("boeing747")
    t = mode_sensitivities(ac, "cruise_high", "phugoid", kinds=("physical",))
    fd = finite_difference(ac, "cruise_high", "phugoid", "mass", kind="physical")
    assert fd == pytest.approx(t.get("mass").dlambda, rel=REL)
    with pytest.raises(ModelError, match="unknown parameter"):
        finite_difference(ac, "cruise_high", "phugoid", "nope")


def test_ranking():
    ac = phugoid.load_aircraft("boeing747")
    t = mode_sensitivities(ac, "cruise_high", "phugoid")
    r = t.ranked("zeta")
    assert all(s.kind != "matrix" for s in r)
    keys = [abs(s.normalised("zeta")) for s in r if s.value != 0]
    assert keys == sorted(keys, reverse=True)
    zero_at = [i for i, s in enumerate(r) if s.value == 0]
    assert zero_at and min(zero_at) > max(i for i, s in enumerate(r) if s.value != 0)
    assert len(t.ranked("wn", kinds=("nondimensional",), top=3)) == 3
    assert t.ranked(kinds=("matrix",))[0].kind == "matrix"
    d = t.to_dict(top=5)
    assert d["rank_by"] == "zeta" and len(d["sensitivities"]) == 5
    assert {"parameter", "kind", "value", "unit", "dlambda", "dzeta", "dzeta_dlnp"} <= set(d["sensitivities"][0])
    with pytest.raises(ModelError, match="unknown ranking"):
        t.ranked("bogus")
    with pytest.raises(ModelError, match="real root"):
        mode_sensitivities(phugoid.load_aircraft("xv5a"), "m06_sl", "spiral").ranked("zeta")
    with pytest.raises(ModelError, match="unknown kind"):
        t.ranked(kinds=("bogus",))


def test_matrix_only_condition_ranks_matrix_entries():
    t = mode_sensitivities(phugoid.load_aircraft("bizjet"), "cruise", "phugoid")
    assert {s.kind for s in t.sensitivities} == {"matrix"}
    top = t.ranked()[0]
    assert top.parameter == "A[u,u]"  # -D_V drives the bizjet phugoid damping (zeta ~ D_V/(2 wn))


def test_errors(b747_lon):
    ac = phugoid.load_aircraft("boeing747")
    with pytest.raises(ModelError, match="unknown mode"):
        mode_sensitivities(ac, "cruise_high", "wobble")
    with pytest.raises(ModelError, match="no lateral data"):
        mode_sensitivities(b747_lon, "cruise_high", "dutch_roll")
    with pytest.raises(ModelError, match="unknown kind"):
        mode_sensitivities(ac, "cruise_high", "phugoid", kinds=("bogus",))
    c = ac.condition("cruise_high")
    import dataclasses
    split = dataclasses.replace(c, V=300.0, qbar=c.qbar * (300.0 / c.V) ** 2)
    with pytest.raises(ModelError, match="no 'phugoid' mode"):
        mode_sensitivities(ac.with_condition(split), split, "phugoid")
    assert math.isfinite(mode_sensitivities(ac, "cruise_high", "short_period").mode.wn)
