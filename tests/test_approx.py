"""Tests of phugoid.linear.approx and phugoid.core.approx (mode approximations).

Validation sources:
* Stengel (2012) (Stengel, MAE 331 2012), slide "Comparison of Bizjet Fourth- and
  Second-Order Models and Eigenvalues": phugoid 2x2 block -9.25e-03 +/- 1.36e-01j
  (zeta 6.78E-02, omega_n 1.37E-01), short-period 2x2 block -1.28e+00 +/- 2.83e+00j
  (zeta 4.11E-01, omega_n 3.10E+00); tolerance: half a unit of the last printed digit.
* Stengel (2012), "Effect of Airspeed and L/D on Approximate Phugoid ..." (Lanchester table).
* Gehlot et al. (2019) (Boeing 747 report), Table 4.2 (approximate: short period 1.3328 rad/s,
  0.3530; phugoid 0.0452 rad/s, 0.7307) and Table 4.3 (% errors 0.96, 0.70, 35.73,
  24.08), cruise-high condition, with the report's convention theta1 = alpha1.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import phugoid
from phugoid.linear.approx import METHODS, Approximation, approximations, approximations_from_model, napolitano_derivatives
from phugoid.core import approx as CA
from phugoid.errors import ModelError
from phugoid.linear.modes import Mode


def half_unit(printed: str) -> float:
    """Half a unit in the last digit of a printed number (e.g. '1.3328' -> 5e-5, '9.25e-03' -> 5e-6)."""
    mant, _, exp = printed.lower().partition("e")
    dec = len(mant.split(".")[1]) if "." in mant else 0
    return 0.5 * 10.0 ** (-dec) * (10.0 ** int(exp) if exp else 1.0)


def close_printed(value, printed):
    return abs(value - float(printed)) <= half_unit(printed) * (1 + 1e-9)


@pytest.fixture(scope="module")
def b747():
    return phugoid.load_aircraft("boeing747")


@pytest.fixture(scope="module")
def script_cond(b747):
    """Cruise-high with the Boeing 747 study's script's theta1 = alpha1 (docs/validation.md, "Why the 747 phugoid differs from Table 4.1")."""
    c = b747.condition("cruise_high")
    return dataclasses.replace(c, gamma0=c.alpha0)


# --------------------------------------------------------------------------- Stengel (2012) bizjet
def test_bizjet_blocks_stengel():
    """Stengel (2012) bizjet: 2x2 phugoid and short-period blocks, printed digits."""
    t = approximations(phugoid.load_aircraft("bizjet"), "cruise")
    ph = t["phugoid", "stengel"]
    lam = ph.result.eigenvalue
    assert close_printed(lam.real, "-9.25e-03") and close_printed(lam.imag, "1.36e-01")
    assert close_printed(ph.zeta, "6.78e-02") and close_printed(ph.wn, "1.37e-01")
    sp = t["short_period", "stengel"]
    lam = sp.result.eigenvalue
    assert close_printed(lam.real, "-1.28") and close_printed(lam.imag, "2.83")
    assert close_printed(sp.zeta, "4.11e-01") and close_printed(sp.wn, "3.10")
    # and the exact 4th-order roots of the same slide: -8.43e-03 +/- 1.24e-01j, -1.28 +/- 2.83j
    ex = t.exact["phugoid"].eigenvalue
    assert close_printed(ex.real, "-8.43e-03") and close_printed(ex.imag, "1.24e-01")


def test_bizjet_literal_equals_block():
    """Stengel (2012)'s literal formulas are the characteristic polynomials of its blocks when L_q = 0 and
    gamma_N = 0, as for the bizjet matrix (F[alpha, q] = 1, F[gamma, gamma] = 0): identity to round-off."""
    t = approximations(phugoid.load_aircraft("bizjet"), "cruise")
    for mode in ("short_period", "phugoid"):
        a, b = t[mode, "stengel"], t[mode, "literal"]
        assert a.wn == pytest.approx(b.wn, rel=1e-12) and a.zeta == pytest.approx(b.zeta, rel=1e-12)
    assert t.get("phugoid", "lanchester") is None  # no airspeed or L/D in the seed's matrix
    assert t.get("short_period", "nelson") is None


def test_lanchester_table_stengel():
    """Stengel (2012) Lanchester table: V 50/100/200/400 m/s -> omega_n 0.28/0.14/0.07/0.035 rad/s,
    period 23/45/90/180 s (printed as ~0.45 V, 2 % tolerance); L/D 5/10/20/40 -> zeta 0.14/0.07/0.035/0.018."""
    g = 9.80665
    for V, wn_p, T_p, LD, z_p in ((50, "0.28", 23, 5, "0.14"), (100, "0.14", 45, 10, "0.07"),
                                  (200, "0.07", 90, 20, "0.035"), (400, "0.035", 180, 40, "0.018")):
        wn, zeta = CA.wn_zeta(*CA.phugoid_lanchester(V, g, LD))
        assert close_printed(float(wn), wn_p)
        assert 2 * math.pi / float(wn) == pytest.approx(T_p, rel=0.02)
        assert close_printed(float(zeta), z_p)


# --------------------------------------------------------------------------- Gehlot et al. (2019) Table 4.2 / 4.3
def test_table_4_2_reproduced(b747, script_cond):
    """Gehlot et al. (2019) Table 4.2 to printed digits with theta1 = alpha1: the phugoid comes from Napolitano's
    (u, theta) alpha = 0 form, the short period from Nelson's form (Z_alphadot = Z_q = 0, M_alphadot kept)."""
    t = approximations(b747, script_cond)
    ph, sp = t["phugoid", "napolitano"], t["short_period", "nelson"]
    assert close_printed(ph.wn, "0.0452") and close_printed(ph.zeta, "0.7307")
    assert close_printed(sp.wn, "1.3328") and close_printed(sp.zeta, "0.3530")


def test_table_4_2_needs_theta1_alpha1(b747):
    """Which convention: with the stability-axis theta1 = gamma1 = 0 the (u, theta) form gives
    0.0464 rad/s, not Table 4.2's 0.0452 (the short-period forms do not depend on theta1)."""
    t = approximations(b747, "cruise_high")
    ph = t["phugoid", "napolitano"]
    assert not close_printed(ph.wn, "0.0452")
    assert abs(ph.wn - 0.0452) / 0.0452 > 0.02
    assert close_printed(t["short_period", "nelson"].wn, "1.3328")


def test_table_4_3_reproduced(b747, script_cond):
    """Gehlot et al. (2019) Table 4.3 (|% error| of Table 4.2 against Table 4.1: 0.96, 0.70, 35.73, 24.08), within
    0.05 percentage points; Table 4.1 is the script's characteristic equation (Cl typo, theta1 = alpha1)."""
    from phugoid.linear.transfer import cramer_transfer_functions
    den = cramer_transfer_functions(b747, script_cond, script_typos=True)["den"]
    roots = [r for r in np.roots(den) if r.imag > 0]
    sp_ex, ph_ex = max(roots, key=abs), min(roots, key=abs)
    t = approximations(b747, script_cond)
    ph, sp = t["phugoid", "napolitano"], t["short_period", "nelson"]

    def err(a, e):
        return 100 * abs(a - e) / e
    assert err(sp.wn, abs(sp_ex)) == pytest.approx(0.96, abs=0.05)
    assert err(sp.zeta, -sp_ex.real / abs(sp_ex)) == pytest.approx(0.70, abs=0.05)
    assert err(ph.wn, abs(ph_ex)) == pytest.approx(35.73, abs=0.05)
    assert err(ph.zeta, -ph_ex.real / abs(ph_ex)) == pytest.approx(24.08, abs=0.05)


def test_exact_747_matches_table_4_1_within_half_percent(b747, script_cond):
    """A correct state-space model with theta1 = alpha1 against Gehlot et al. (2019) Table 4.1 (1.3201/0.3555,
    0.0333/0.9625): within 0.5 % (docs/validation.md, "Why the 747 phugoid differs from Table 4.1")."""
    t = approximations(b747, script_cond).exact
    for name, wn, z in (("short_period", 1.3201, 0.3555), ("phugoid", 0.0333, 0.9625)):
        assert t[name].wn == pytest.approx(wn, rel=5e-3)
        assert t[name].zeta == pytest.approx(z, rel=5e-3)


# --------------------------------------------------------------------------- algebra (identities)
@pytest.mark.parametrize("cname", ["approach", "cruise_low", "cruise_high"])
@pytest.mark.parametrize("theta1", ["gamma", "alpha"])
def test_blocks_equal_closed_forms(b747, cname, theta1):
    """Identity: the (alpha, q) block is Napolitano's 2x2 short-period determinant, and the alpha = 0
    reduction of the state matrix is his (u, theta) phugoid determinant (to round-off)."""
    c = b747.condition(cname)
    if theta1 == "alpha":
        c = dataclasses.replace(c, gamma0=c.alpha0)
    nd = napolitano_derivatives(b747, c)
    t = approximations(b747, c)
    wn, z = CA.wn_zeta(*CA.short_period_napolitano(nd["Zalpha"], nd["Zalphadot"], nd["Zq"], nd["Malpha"],
                                                    nd["Malphadot"], nd["Mq"], nd["V"]))
    sp = t["short_period", "napolitano"]
    assert sp.wn == pytest.approx(float(wn), rel=1e-10) and sp.zeta == pytest.approx(float(z), rel=1e-10)
    wn, z = CA.wn_zeta(*CA.phugoid_napolitano(nd["Xu"] + nd["XTu"], nd["Zu"], nd["Zq"], nd["V"], nd["g"],
                                              nd["theta1"]))
    ph = t["phugoid", "napolitano"]
    assert ph.wn == pytest.approx(float(wn), rel=1e-10) and ph.zeta == pytest.approx(float(z), rel=1e-10)


def test_nelson_is_napolitano_without_zalphadot_zq():
    """Identity: Nelson's form = Napolitano's 2x2 with Z_alphadot = Z_q = 0."""
    rng = np.random.default_rng(1)
    Za, Ma, Mad, Mq = -rng.uniform(100, 600, 5), -rng.uniform(0.5, 5, 5), -rng.uniform(0.1, 1, 5), \
        -rng.uniform(0.2, 2, 5)
    V = rng.uniform(50, 300, 5)
    a = CA.short_period_nelson(Za, Ma, Mad, Mq, V)
    b = CA.short_period_napolitano(Za, 0.0, 0.0, Ma, Mad, Mq, V)
    np.testing.assert_allclose(a, b, rtol=1e-13)


def test_wn_zeta_and_roots2():
    c1, c0 = np.array([0.2, 3.0, 1.0]), np.array([1.0, 1.0, -1.0])
    wn, z = CA.wn_zeta(c1, c0)
    np.testing.assert_allclose(wn[:2], [1.0, 1.0])
    assert math.isnan(wn[2])
    r = CA.roots2(c1, c0)
    for k in range(3):
        np.testing.assert_allclose(np.sort_complex(r[k]), np.sort_complex(np.roots([1, c1[k], c0[k]])), atol=1e-12)
    assert r[0, 0].imag > 0


def test_reduce_residualisation():
    """reduce() with constraints = eliminated rows is the Schur complement A_kk - A_ke A_ee^-1 A_ek."""
    rng = np.random.default_rng(2)
    A = rng.normal(size=(4, 4))
    R = CA.reduce(A, keep=[0, 3], eliminate=[1, 2])
    ref = A[np.ix_([0, 3], [0, 3])] - A[np.ix_([0, 3], [1, 2])] @ np.linalg.solve(A[np.ix_([1, 2], [1, 2])],
                                                                                 A[np.ix_([1, 2], [0, 3])])
    np.testing.assert_allclose(R, ref, rtol=1e-12)
    np.testing.assert_allclose(CA.reduce(A, keep=[1], eliminate=[]), A[[1]][:, [1]])


# --------------------------------------------------------------------------- lateral
def test_lateral_methods_xv5a():
    """Consistency: the lateral approximations exist, are built from the model's blocks, and the roll
    root is the primed L'_p (the (p, p) entry of the mass-matrix-solved model)."""
    ac = phugoid.load_aircraft("xv5a")
    t = approximations(ac, "m06_sl", axes="lateral")
    m = phugoid.lateral_model(ac, "m06_sl")
    i = m.states.index("p")
    assert t["roll", "literal"].eigenvalues[0].real == pytest.approx(m.A[i, i], rel=1e-14)
    c = np.poly(m.A)
    assert t["spiral", "ratio"].eigenvalues[0].real == pytest.approx(-c[4] / c[3], rel=1e-12)
    blk = np.linalg.eigvals(m.A[:3, :3])
    dr = t["dutch_roll", "beta_p_r"].result.eigenvalue
    assert np.min(np.abs(blk - dr)) < 1e-10
    for a in t.approximations:
        assert (a.mode, a.method) in METHODS
        assert a.exact is not None and a.exact.name == a.mode


def test_lateral_needs_lateral_data(b747, b747_lon):
    with pytest.raises(ModelError, match="no lateral data"):
        approximations(b747_lon, "cruise_high", axes="lateral")
    with pytest.raises(ModelError, match="unknown axes"):
        approximations(b747, "cruise_high", axes="vertical")


# --------------------------------------------------------------------------- objects and output
def test_results_are_modes_and_to_dict(b747):
    t = approximations(b747, "cruise_high")
    d = t.to_dict()
    assert set(d) == {"exact", "approximations"}
    for a, ad in zip(t.approximations, d["approximations"]):
        assert isinstance(a, Approximation)
        assert isinstance(a.result, Mode) and a.result.name == a.mode
        assert a.result.wn == pytest.approx(a.wn, rel=1e-12)
        assert {"mode", "method", "wn", "zeta", "wn_error_pct", "zeta_error_pct"} <= set(ad)
        assert ad["method"] in ("stengel", "napolitano", "literal", "nelson", "lanchester")
        assert ad["wn_error_pct"] == pytest.approx(100 * (a.wn - a.exact.wn) / a.exact.wn, rel=1e-5)
    assert "% error" in t.to_text()
    with pytest.raises(KeyError):
        t["phugoid", "bogus"]


def test_from_model_forms_agree(b747):
    """approximations_from_model gives the same block results from either longitudinal form."""
    nap = phugoid.longitudinal_model(b747, "cruise_high", form="napolitano")
    hyb = phugoid.longitudinal_model(b747, "cruise_high", form="hybrid")
    a, b = approximations_from_model(nap), approximations_from_model(hyb)
    for key in (("short_period", "stengel"), ("phugoid", "napolitano")):
        assert a[key].wn == pytest.approx(b[key].wn, rel=1e-10)
    with pytest.raises(ModelError):
        approximations_from_model(phugoid.longitudinal_model(b747, "cruise_high", form="stability"))


def test_split_pair_reported_without_mode():
    """An approximate pair with real roots has result None and a note, wn/zeta from the polynomial."""
    a = CA.wn_zeta(3.0, 1.0)
    assert float(a[1]) == pytest.approx(1.5)
    from phugoid.linear.approx import _second_order
    ap = _second_order("phugoid", "literal", None, 3.0, 1.0)
    assert ap.result is None and "real roots" in ap.note and ap.zeta == pytest.approx(1.5)
    assert ap.wn_error_pct is None
