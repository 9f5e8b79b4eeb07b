"""XV-5A against GE report R64FPD151 (GE (1964)), elastic airframe, controls fixed.

Inputs: Tables 3.3, 3.4, 3.6 and section 6.3 geometry (built-in ``xv5a``; inferred
inputs listed in its notes).  Published results:

* Table 3.8 (longitudinal): short-period roots, tolerance 2 % (issue 2) on the real
  and imaginary parts;
* Table 3.11 (lateral-directional): dutch roll, roll and spiral roots, 5 %, and the
  dutch roll's phi/v_e [deg per ft/s], 5 %.
* The phugoid needs the trim drag coefficient and dT/du (report Fig. 3.12), which the
  text does not give; the built-in data assume C_D1 = 0.025 and constant thrust.  We
  compare it and assert only the qualitative structure that the report shows (pair at
  M 0.6, two real roots with one unstable at M 0.8), never a tuned number.  The
  numbers are listed in docs/validation.md.
"""
import numpy as np
import pytest

import phugoid

# Table 3.8: short-period root (sigma, omega_d)
TABLE_3_8_SP = {"m06_sl": (-3.487, 2.555), "m08_sl": (-4.406, 0.931),
                "m06_20k": (-1.806, 2.362), "m08_20k": (-2.380, 2.717)}
# Table 3.8: phugoid, as printed: a pair (sigma, omega_d) or two real roots
TABLE_3_8_PH = {"m06_sl": ("pair", (-0.0150, 0.0314)), "m08_sl": ("real", (-0.222, +0.0185)),
                "m06_20k": ("pair", (-0.0065, 0.0644)), "m08_20k": ("real", (-0.138, +0.0330))}
# Table 3.11: dutch roll (sigma, omega_d), roll root, spiral root, phi/v_e [deg/(ft/s)]
TABLE_3_11 = {"m06_sl": ((-1.093, 5.597), -6.944, +0.0028, 0.067),
              "m08_sl": ((-1.375, 4.913), -9.683, +0.0124, 0.023),
              "m06_20k": ((-0.563, 3.961), -3.514, +0.0028, 0.125),
              "m08_20k": ((-0.710, 3.719), -4.925, +0.0118, 0.025)}


@pytest.fixture(scope="module")
def ac():
    return phugoid.load_aircraft("xv5a")


@pytest.mark.parametrize("cname", list(TABLE_3_8_SP))
def test_table_3_8_short_period(ac, cname):
    sp = phugoid.find_modes(phugoid.longitudinal_model(ac, cname))["short_period"]
    sigma, wd = TABLE_3_8_SP[cname]
    lam = sp.eigenvalues[0]
    assert lam.real == pytest.approx(sigma, rel=0.02)
    assert lam.imag == pytest.approx(wd, rel=0.02)


@pytest.mark.parametrize("cname", list(TABLE_3_8_PH))
def test_table_3_8_phugoid_structure(ac, cname):
    t = phugoid.find_modes(phugoid.longitudinal_model(ac, cname))
    kind, _ = TABLE_3_8_PH[cname]
    if kind == "pair":
        assert t.get("phugoid") is not None and t["phugoid"].stable
    else:
        # Report: two real roots, one of them unstable; no phugoid pair.
        assert t.get("phugoid") is None
        reals = sorted(m.eigenvalues[0].real for m in t.modes if m.name == "aperiodic")
        assert len(reals) == 2 and reals[0] < 0 < reals[1]


@pytest.mark.parametrize("cname", list(TABLE_3_11))
def test_table_3_11_lateral(ac, cname):
    t = phugoid.find_modes(phugoid.lateral_model(ac, cname))
    (sigma, wd), roll, spiral, phi_ve = TABLE_3_11[cname]
    dr = t["dutch_roll"].eigenvalues[0]
    assert dr.real == pytest.approx(sigma, rel=0.05)
    assert dr.imag == pytest.approx(wd, rel=0.05)
    assert t["roll"].eigenvalues[0].real == pytest.approx(roll, rel=0.05)
    assert t["spiral"].eigenvalues[0].real == pytest.approx(spiral, rel=0.05)
    assert t["dutch_roll"].roll_slip_ratio_deg_per_ftps == pytest.approx(phi_ve, rel=0.05)


def test_phi_over_v_e_uses_equivalent_sideslip(ac):
    """The report's phi/v_e column uses equivalent velocity v_e = v sqrt(sigma): at
    20,000 ft (sigma = 0.5332, ARDC) the true-velocity ratio is sqrt(sigma) times it."""
    dr = phugoid.find_modes(phugoid.lateral_model(ac, "m06_20k"))["dutch_roll"]
    sigma = 0.0012673 / 0.0023769  # ARDC 1959 densities, as GE (1964) uses them
    assert dr.roll_slip_ratio / dr.roll_slip_ratio_equivalent == pytest.approx(np.sqrt(sigma), rel=2e-4)
