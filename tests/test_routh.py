"""Tests for phugoid.core.routh."""
from __future__ import annotations

import dataclasses
import json
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phugoid.core.routh import QuarticConditions, RouthResult, routh_array, routh_hurwitz
from phugoid.errors import DataError

MAX_EXAMPLES = int(os.environ.get("PHUGOID_HYPOTHESIS_EXAMPLES", "200"))


# ---------------------------------------------------------------------------
# Textbook arrays
# ---------------------------------------------------------------------------

def test_regular_array():
    """Classic textbook example (Ogata, Modern Control Engineering, Routh's
    stability criterion): s^4 + 2s^3 + 3s^2 + 4s + 5 has first column
    1, 2, 1, -6, 5 and two sign changes (two roots in the right half-plane).
    Hand-computed array, exact."""
    arr, col = routh_array([1, 2, 3, 4, 5])
    np.testing.assert_allclose(arr, [[1, 3, 5], [2, 4, 0], [1, 5, 0], [-6, 0, 0], [5, 0, 0]])
    np.testing.assert_allclose(col, [1, 2, 1, -6, 5])
    r = routh_hurwitz([1, 2, 3, 4, 5])
    assert r.sign_changes == 2 and not r.stable


def test_zero_first_element_epsilon():
    """s^4 + s^3 + 2s^2 + 2s + 3 gives a zero first element in the s^2 row
    (not a zero row): epsilon method, first column 1, 1, eps, -3/eps, 3
    (hand-computed), two sign changes, two roots in the right half-plane."""
    r = routh_hurwitz([1, 1, 2, 2, 3])
    assert r.epsilon_rows == (2,) and r.zero_rows == ()
    assert r.first_column[2] > 0 and r.first_column[3] < 0 and r.first_column[4] == 3
    assert r.sign_changes == 2 and not r.stable
    assert np.count_nonzero(np.roots([1, 1, 2, 2, 3]).real > 0) == 2


def test_zero_row_auxiliary_polynomial():
    """s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 (Ogata's zero-row example):
    the s^3 row vanishes; the auxiliary polynomial 2s^4 + 48s^2 - 50 gives the
    replacement row 8, 96; first column 1, 2, 8, 24, 112.7 (= 2704/24), -50:
    one sign change (root s = 1; the others are -1, -2, +-5j). Exact."""
    r = routh_hurwitz([1, 2, 24, 48, -25, -50])
    assert r.zero_rows == (2,)
    np.testing.assert_allclose(r.array[2, :2], [8, 96])
    np.testing.assert_allclose(r.first_column, [1, 2, 8, 24, 2704 / 24, -50], rtol=1e-12)
    assert r.sign_changes == 1 and not r.stable
    assert "imaginary axis" in r.diagnosis


def test_marginal_cases():
    # s^2 + 1: roots +-j, zero row at s^1.
    r = routh_hurwitz([1, 0, 1])
    assert r.sign_changes == 0 and not r.stable and r.zero_rows == (1,)
    assert r.diagnosis.startswith("marginal")
    # s (s + 1)^2: root at the origin, zero s^0 row.
    r = routh_hurwitz([1, 2, 1, 0])
    assert r.sign_changes == 0 and not r.stable
    assert "s = 0" in r.diagnosis


def test_first_order_and_sign_convention():
    assert routh_hurwitz([2.0, 1.0]).stable
    r = routh_hurwitz([1.0, -1.0])
    assert r.sign_changes == 1 and not r.stable
    # Multiplying by -1 does not move the roots.
    assert routh_hurwitz([-1.0, -3.0, -3.0, -1.0]).stable


# ---------------------------------------------------------------------------
# Quartic conditions and diagnosis (Gehlot et al. (2019) section 2.2)
# ---------------------------------------------------------------------------

def _quartic(pair1, pair2):
    """Quartic with two quadratic factors s^2 + b s + c."""
    return np.polymul([1.0, *pair1], [1.0, *pair2])


def test_quartic_conditions_values():
    q = QuarticConditions.from_coefficients([1, 2, 3, 4, 5])
    assert (q.A, q.B, q.C, q.D, q.E) == (1, 2, 3, 4, 5)
    assert q.BC_minus_AD == 2 and q.R == 4 * 2 - 4 * 5
    assert not q.satisfied


def test_quartic_first_column_is_named_conditions():
    """First column A, B, (BC - AD)/B, R/(BC - AD), E (Gehlot et al. (2019) section 2.2)."""
    c = _quartic((1.2, 2.0), (0.05, 0.01))
    r = routh_hurwitz(c)
    q = r.quartic
    np.testing.assert_allclose(r.first_column,
                               [q.A, q.B, q.BC_minus_AD / q.B, q.R / q.BC_minus_AD, q.E],
                               rtol=1e-12)
    assert q.satisfied and r.stable


def test_oscillatory_divergence_diagnosis():
    """R < 0 with E > 0: unstable complex pair, usually the phugoid."""
    c = _quartic((1.2, 2.0), (-0.01, 0.004))    # phugoid pair with zeta < 0
    r = routh_hurwitz(c)
    assert r.quartic.E > 0 and r.quartic.R < 0
    assert r.sign_changes == 2 and not r.stable
    assert "oscillatory divergence" in r.diagnosis and "phugoid" in r.diagnosis
    assert "also D <= 0" in r.diagnosis          # this phugoid makes D negative too


def test_static_divergence_diagnosis():
    """E < 0: one real root in the right half-plane."""
    c = np.polymul(_quartic((1.2, 2.0), (0.0, 0.0))[:3], [1.0, 0.05, -0.002])
    r = routh_hurwitz(c)
    assert r.quartic.E < 0
    assert r.sign_changes == 1
    assert "static divergence" in r.diagnosis


def test_marginal_quartic_diagnoses():
    # R = 0: (s^2 + 1)(s^2 + 2s + 2) = s^4 + 2s^3 + 3s^2 + 2s + 2.
    r = routh_hurwitz([1, 2, 3, 2, 2])
    assert r.quartic.R == 0 and not r.stable and r.sign_changes == 0
    assert r.diagnosis.startswith("marginal: R")
    # E = 0: s (s + 1)^3.
    r = routh_hurwitz([1, 3, 3, 1, 0])
    assert not r.stable and r.diagnosis.startswith("marginal: E = 0")


def test_b747_cruise_high_quartic_is_stable():
    """Gehlot et al. (2019) (Boeing 747, cruise high: 40,000 ft, M 0.9): characteristic
    equation coefficients A1..E1 from the report's MATLAB script (its
    Napolitano closed forms), with the Cl typo corrected
    ((Xu + XTu)(...) for Xu + XTu(...), docs/validation.md "Corrections to the source data"). The report
    says the cruise case satisfies the Routh-Hurwitz criterion; its Table 4.1
    gives short period 1.3201 rad/s, 0.3555 and phugoid 0.0333 rad/s,
    0.9625, which the roots reproduce to 0.5 % (docs/validation.md: a correct
    state-space model gives 1.322/0.355 and 0.0332/0.961; the report's
    phugoid is 0.2 % off that)."""
    S, cbar, U1, theta1, q1, g = 5500.0, 27.3, 871.0, 2.4 / 57.3, 222.8, 32.2
    m, Iyy = 636636.0 / g, 33.1e6
    CL1, CD1, CTx1, Cm1, CmT1 = 0.52, 0.045, 0.045, 0.0, 0.0
    CDu, CDa, CTxu, CLu, CLa, CLad, CLq = 0.0, 0.5, -0.950, -0.23, 5.5, 8.0, 7.8
    Cmu, Cma, Cmad, Cmq, CmTu, CmTa = -0.09, -1.60, -9.0, -25.5, 0.0, 0.0
    Xu = -q1 * S * (CDu + 2 * CD1) / (m * U1)
    XTu = q1 * S * (CTxu + 2 * CTx1) / (m * U1)
    Xa = -q1 * S * (CDa - CL1) / m
    Zu = -q1 * S * (CLu + 2 * CL1) / (m * U1)
    Za = -q1 * S * (CLa + CD1) / m
    Zad = -q1 * S * cbar * CLad / (2 * m * U1)
    Zq = -q1 * S * cbar * CLq / (2 * m * U1)
    Mu = q1 * S * cbar * (Cmu + 2 * Cm1) / (Iyy * U1)
    MTu = q1 * S * cbar * (CmTu + 2 * CmT1) / (Iyy * U1)
    Ma = q1 * S * cbar * Cma / Iyy
    MTa = q1 * S * cbar * CmTa / Iyy
    Mad = q1 * S * cbar ** 2 * Cmad / (2 * Iyy * U1)
    Mq = q1 * S * cbar ** 2 * Cmq / (2 * Iyy * U1)
    sn, cs = np.sin(theta1), np.cos(theta1)
    A = U1 - Zad
    B = -(U1 - Zad) * (Xu + XTu + Mq) - Za - Mad * (U1 + Zq)
    C = ((Xu + XTu) * (Mq * (U1 - Zad) + Za + Mad * (U1 + Zq)) + Mq * Za - Zu * Xa
         + Mad * g * sn - (Ma + MTa) * (U1 + Zq))
    D = (g * sn * (Ma + MTa - Mad * (Xu + XTu)) + g * cs * (Zu * Mad + (Mu + MTu) * (U1 - Zad))
         + (Mu + MTu) * (-Xa * (U1 + Zq)) + Zu * Xa * Mq
         + (Xu + XTu) * ((Ma + MTa) * (U1 + Zq) - Mq * Za))
    E = (g * cs * ((Ma + MTa) * Zu - Za * (Mu + MTu))
         + g * sn * ((Mu + MTu) * Xa - (Xu + XTu) * (Ma + MTa)))
    r = routh_hurwitz([A, B, C, D, E])
    assert r.stable and r.sign_changes == 0
    assert r.quartic.satisfied and r.quartic.R > 0
    assert r.diagnosis.startswith("stable")
    roots = np.roots([A, B, C, D, E])
    wn = np.abs(roots)
    zeta = -roots.real / wn
    sp, ph = np.argmax(wn), np.argmin(wn)
    assert wn[sp] == pytest.approx(1.3201, rel=5e-3)
    assert zeta[sp] == pytest.approx(0.3555, rel=5e-3)
    assert wn[ph] == pytest.approx(0.0333, rel=5e-3)
    assert zeta[ph] == pytest.approx(0.9625, rel=5e-3)
    d = r.to_dict()
    assert d["stable"] is True and d["sign_changes"] == 0


# ---------------------------------------------------------------------------
# Result object
# ---------------------------------------------------------------------------

def test_to_dict_shape_and_json():
    r = routh_hurwitz([1.0, 3.0, 3.0, 1.0])
    d = r.to_dict()
    assert set(d) == {"coefficients", "first_column", "sign_changes", "stable", "diagnosis"}
    assert d["coefficients"] == [1.0, 3.0, 3.0, 1.0]
    assert d["sign_changes"] == 0 and d["stable"] is True
    assert isinstance(d["diagnosis"], str)
    json.dumps(d)
    assert r.quartic is None and r.degree == 3


def test_result_is_frozen_and_read_only():
    r = routh_hurwitz([1.0, 2.0, 3.0, 4.0, 5.0])
    assert isinstance(r, RouthResult)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.stable = True
    with pytest.raises(ValueError):
        r.array[0, 0] = 9.0
    with pytest.raises(ValueError):
        r.coefficients[0] = 9.0


@pytest.mark.parametrize("bad, match", [
    ([1.0], "degree >= 1"),
    ([0.0, 1.0, 2.0], "leading coefficient"),
    ([1.0, np.inf], "finite"),
    ([[1.0, 2.0]], "one-dimensional"),
    (["a", "b"], "real numbers"),
])
def test_invalid_coefficients(bad, match):
    with pytest.raises(DataError, match=match):
        routh_hurwitz(bad)


def test_quartic_conditions_need_five():
    with pytest.raises(DataError, match="5 coefficients"):
        QuarticConditions.from_coefficients([1.0, 2.0, 3.0])


# ---------------------------------------------------------------------------
# Property test: sign changes = roots with positive real part
# ---------------------------------------------------------------------------

_part = st.floats(min_value=0.1, max_value=5.0, allow_nan=False, allow_infinity=False)
_sign = st.sampled_from([-1.0, 1.0])


@st.composite
def polynomials_with_known_roots(draw):
    """Real polynomial of degree 1-8 from roots with |Re| in [0.1, 5]
    (away from the imaginary axis, so the count is well defined), complex
    roots in conjugate pairs with |Im| in [0.1, 5], random leading
    coefficient of either sign."""
    n = draw(st.integers(min_value=1, max_value=8))
    pairs = draw(st.integers(min_value=0, max_value=n // 2))
    roots = []
    for _ in range(pairs):
        re = draw(_sign) * draw(_part)
        im = draw(_part)
        roots += [complex(re, im), complex(re, -im)]
    for _ in range(n - 2 * pairs):
        roots.append(complex(draw(_sign) * draw(_part), 0.0))
    lead = draw(_sign) * draw(st.floats(min_value=0.1, max_value=10.0))
    c = lead * np.real(np.poly(roots))
    return c, sum(1 for z in roots if z.real > 0)


@settings(max_examples=MAX_EXAMPLES, deadline=None)
@given(polynomials_with_known_roots())
def test_sign_changes_equal_rhp_roots(case):
    c, n_rhp = case
    # The independent count: roots with positive real part by numpy.roots.
    n_numpy = int(np.count_nonzero(np.roots(c).real > 0))
    assert n_numpy == n_rhp
    r = routh_hurwitz(c)
    assert r.sign_changes == n_rhp
    assert r.stable == (n_rhp == 0)


@st.composite
def polynomials_with_symmetric_factor(draw):
    """Random roots as above times a factor symmetric about the origin,
    (s^2 - r^2) or the quadruplet +-sigma +-j omega, so that the Routh array
    has a zero row and the auxiliary-polynomial rule is exercised."""
    roots = [complex(draw(_sign) * draw(_part), 0.0)
             for _ in range(draw(st.integers(min_value=0, max_value=4)))]
    if draw(st.booleans()):
        r0 = draw(_part)
        roots += [complex(r0, 0.0), complex(-r0, 0.0)]
    else:
        sg, w = draw(_part), draw(_part)
        roots += [complex(sg, w), complex(sg, -w), complex(-sg, w), complex(-sg, -w)]
    c = np.real(np.poly(roots))
    return c, sum(1 for z in roots if z.real > 0)


@settings(max_examples=MAX_EXAMPLES, deadline=None)
@given(polynomials_with_symmetric_factor())
def test_sign_changes_with_zero_rows(case):
    c, n_rhp = case
    assert int(np.count_nonzero(np.roots(c).real > 0)) == n_rhp
    r = routh_hurwitz(c)
    assert r.sign_changes == n_rhp
    assert not r.stable
