"""Stengel's business jet against Stengel (2012) (Stengel, MAE 331 lecture "Linearized
Longitudinal Equations of Motion", 2012, slide "Comparison of Bizjet Fourth- and
Second-Order Models and Eigenvalues").

Tolerance: the printed digits.  The slide prints eigenvalues to three significant
figures (e.g. -8.43e-03 + 1.24e-01j) and damping/frequency to three (6.78E-02,
1.24E-01); we assert that our value rounds to the printed one.
"""
import math

import numpy as np
import pytest

import phugoid


def sig(x, n=3):
    """x rounded to n significant figures, as the slide prints it."""
    return float(f"{x:.{n - 1}e}")


@pytest.fixture(scope="module")
def model():
    return phugoid.longitudinal_model(phugoid.load_aircraft("bizjet"), "cruise", form="matrix")


def pair(vals, fast):
    vals = sorted([v for v in vals if v.imag > 0], key=abs)
    return vals[-1] if fast else vals[0]


def test_fourth_order_eigenvalues_printed_digits(model):
    # Stengel (2012): -8.43e-03 +/- 1.24e-01j (zeta 6.78E-02, wn 1.24E-01); -1.28e+00 +/- 2.83e+00j (4.11E-01, 3.10E+00)
    ev = model.eigenvalues()
    ph, sp = pair(ev, False), pair(ev, True)
    assert (sig(ph.real), sig(ph.imag)) == (-8.43e-3, 1.24e-1)
    assert (sig(sp.real), sig(sp.imag)) == (-1.28, 2.83)
    assert sig(abs(ph)) == 1.24e-1 and sig(-ph.real / abs(ph)) == 6.78e-2
    assert sig(abs(sp)) == 3.10 and sig(-sp.real / abs(sp)) == 4.11e-1


def test_named_modes_match_slide(model):
    t = phugoid.find_modes(model)
    assert sig(t["phugoid"].wn) == 1.24e-1 and sig(t["phugoid"].zeta) == 6.78e-2
    assert sig(t["short_period"].wn) == 3.10 and sig(t["short_period"].zeta) == 4.11e-1


def test_phugoid_block(model):
    # Stengel (2012) "Phugoid Approximation": F = [[-0.0185, -9.8067], [0.0019, 0]] -> -9.25e-03 +/- 1.36e-01j
    blk = model.submodel(["V", "gamma"])
    assert np.allclose(blk.A, [[-0.0185, -9.8067], [0.0019, 0.0]])
    lam = pair(blk.eigenvalues(), True)
    assert (sig(lam.real), sig(lam.imag)) == (-9.25e-3, 1.36e-1)
    # the slide's damping column 6.78E-02 for the block
    assert sig(-lam.real / abs(lam)) == 6.78e-2


def test_short_period_block(model):
    # Stengel (2012) "Short-Period Approximation": F = [[-1.2794, -7.9856], [1, -1.2709]] -> -1.28 +/- 2.83j
    blk = model.submodel(["q", "alpha"])
    lam = pair(blk.eigenvalues(), True)
    assert (sig(lam.real), sig(lam.imag)) == (-1.28, 2.83)
    assert sig(abs(lam)) == 3.10 and sig(-lam.real / abs(lam)) == 4.11e-1


def test_napolitano_form_of_given_matrix_has_same_roots(model):
    # (V, gamma, q, alpha) -> (u, alpha, q, theta) needs no airspeed: theta = gamma + alpha
    ac = phugoid.load_aircraft("bizjet")
    nap = phugoid.longitudinal_model(ac, "cruise", form="napolitano")
    assert nap.states == ("u", "alpha", "q", "theta")
    a, b = np.sort_complex(nap.eigenvalues()), np.sort_complex(model.eigenvalues())
    assert np.allclose(a, b, rtol=1e-12, atol=1e-14)


def test_forms_needing_airspeed_refuse_clearly():
    ac = phugoid.load_aircraft("bizjet")
    with pytest.raises(phugoid.ModelError, match="airspeed"):
        phugoid.longitudinal_model(ac, "cruise", form="stability")
