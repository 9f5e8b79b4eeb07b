"""Tests for phugoid.core.atmosphere.

Validation tests compare with published table values "to their printed
digits": the computed value must round to the printed one, i.e. lie within
half a unit of its last printed digit (``assert_printed``). Where a published
value cannot be met that way the tolerance is stated and the reason given.
"""
from __future__ import annotations

import dataclasses
import sys

import numpy as np
import pytest

from phugoid.core import atmosphere as atm_mod
from phugoid.core.atmosphere import (AtmosphereState, atmosphere, density,
                                     geopotential_altitude, speed_of_sound)
from phugoid.errors import DataError, ModelError, PhugoidError

FT = 0.3048                                   # m, exact
SLUG_PER_FT3 = 14.59390293720636 / FT ** 3    # kg/m^3 in one slug/ft^3
FTPS = FT                                     # m/s in one ft/s

HAS_AMBIANCE = atm_mod._ambiance_module() is not None


def assert_printed(value: float, printed: str, *, scale: float = 1.0,
                   rel: float = 0.0) -> None:
    """Assert that ``value / scale`` rounds to the printed table entry
    (within half a unit of its last digit, plus ``rel`` relative slack)."""
    mant, _, exp = printed.lower().partition("e")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    half = 0.5 * 10.0 ** (-decimals + (int(exp) if exp else 0))
    got = float(value) / scale
    ref = float(printed)
    assert abs(got - ref) <= half * (1 + 1e-9) + (1e-12 + rel) * abs(ref), \
        f"{got!r} does not round to printed {printed} (half unit {half:g})"


# ---------------------------------------------------------------------------
# US Standard Atmosphere 1976
# ---------------------------------------------------------------------------

#: U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), Table I (geometric
#: altitude, metric units): Z [m] -> (T [K], p [Pa], rho [kg/m^3], a [m/s]);
#: None where the entry is not used. Sea level p and rho are the defining
#: values (101325 Pa, 1.2250 kg/m^3).
US76_TABLE_I = {
    0.0: ("288.150", "101325", "1.2250", "340.29"),
    10000.0: ("223.252", "2.6500e4", "4.1351e-1", "299.53"),
    11000.0: ("216.774", "2.2700e4", "3.6480e-1", "295.15"),
    15000.0: ("216.650", "1.2112e4", "1.9476e-1", "295.07"),
    20000.0: ("216.650", "5.5293e3", "8.8910e-2", "295.07"),
    30000.0: ("226.51", None, "1.8410e-2", None),
    40000.0: ("250.35", None, "3.9957e-3", None),
    50000.0: ("270.65", None, "1.0269e-3", None),
    60000.0: ("247.02", None, "3.0968e-4", None),
    70000.0: ("219.58", None, "8.2829e-5", None),
    80000.0: ("198.64", None, "1.8458e-5", None),
    # 86 km (Table I p. 68): kinetic T includes M/M0 = 0.999579 (Table 8).
    86000.0: ("186.87", "3.7338e-1", "6.958e-6", None),
}

BACKENDS = ["builtin"] + (["ambiance"] if HAS_AMBIANCE else [])


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("z", sorted(US76_TABLE_I))
def test_us76_table_I(z, backend):
    """Validation: US76 Table I at geometric altitude, to the printed digits.
    The ambiance path (ICAO 1993) gets 1e-5 relative slack on top: ICAO's
    rounded layer-base pressures (22632.0 against 22632.06 Pa, ...) put its
    15 km and 70 km densities one unit off in US76's fifth digit."""
    T, p, rho, a = US76_TABLE_I[z]
    rel = 1e-5 if backend == "ambiance" else 0.0
    st = atmosphere(z, model="us1976", backend=backend)
    assert_printed(st.T, T)
    if p is not None:
        assert_printed(st.p, p, rel=rel)
    assert_printed(st.rho, rho, rel=rel)
    if a is not None:
        assert_printed(st.a, a)


def test_us76_sea_level_speed_of_sound():
    """Validation: US76 sea-level speed of sound 340.294 m/s (Table I, and
    ICAO Doc 7488/3 a0 = 340.294 m/s), to the printed digits."""
    assert_printed(speed_of_sound(0.0), "340.294")


@pytest.mark.parametrize("backend", BACKENDS)
def test_us76_tropopause_base_values(backend):
    """Validation: US76 at 11 km geopotential (the layer base, Z = 11 019 m):
    T = 216.65 K, p = 22632.06 Pa (layer-base pressure P_b), rho = 0.36392
    kg/m^3 (Table I at H = 11 km), to the printed digits. ICAO 1993 prints
    P_b = 22632 Pa, so the ambiance backend is checked to 22632 only."""
    r0 = 6356766.0
    z = r0 * 11000.0 / (r0 - 11000.0)
    st = atmosphere(z, backend=backend)
    assert_printed(st.T, "216.65")
    assert_printed(st.p, "22632.06" if backend == "builtin" else "22632")
    assert_printed(st.rho, "0.36392")


def test_us76_layer_base_pressures():
    """Validation: the layer-base pressures computed from the sea-level values
    reproduce US76's P_b (Pa) at H_b = 11, 20, 32, 47, 51, 71 km' to their
    printed digits (US76 eqs. 33a/33b; P_b as tabulated with Table 4)."""
    published = ["22632.06", "5474.889", "868.0187", "110.9063", "66.93887", "3.956420"]
    pb = atm_mod._BASES["us1976"][3][1:]
    for got, ref in zip(pb, published):
        assert_printed(got, ref)


def test_us76_40000_ft():
    """Check of the 40,000 ft cruise-high figure of Gehlot et al. (2019) (12 192 m, in the 11-20 km'
    isothermal layer). Derived from the published US76 base values, not copied
    from our output: p = 22632.06 exp(-34.1632 (H - 11000) / 216.65 / 1000)
    (US76 eq. 33b with g0 M0 / R* = 34.1632 K/km'), rho = p / (287.0531 T).
    Result: 0.30267 kg/m^3 = 5.8728e-4 slug/ft^3 (the 5.8727e-4 sometimes
    quoted is the ARDC 1959 value, tested below). Tolerance 1e-6 relative."""
    h = 40000.0 * FT
    H = 6356766.0 * h / (6356766.0 + h)
    p = 22632.06 * np.exp(-34.1632 * (H - 11000.0) / 216.65 / 1000.0)
    rho = p / (8314.32 / 28.9644 * 216.65)
    assert atmosphere(h, backend="builtin").rho == pytest.approx(rho, rel=1e-6)
    st = atmosphere(h)           # either backend
    assert_printed(st.rho, "0.30267")
    assert_printed(st.rho, "5.8728e-4", scale=SLUG_PER_FT3)


def test_us76_kinetic_temperature_above_80km():
    """US76 eq. 22 with Table 8: T = T_M M/M0. At 86 km T_M = 186.946 K
    (the 84.852 km' layer top, US76 Table 4) and M/M0 = 0.999579, so
    T = 186.867 K; below 80 km T = T_M exactly. Tolerance 1e-6 relative."""
    st = atmosphere([79000.0, 86000.0], backend="builtin")
    r0 = 6356766.0
    H79 = r0 * 79000.0 / (r0 + 79000.0)
    assert st.T[0] == pytest.approx(214.65 - 2.0e-3 * (H79 - 71000.0), rel=1e-12)
    assert st.T[1] == pytest.approx(186.946 * 0.999579, rel=1e-6)
    # Speed of sound follows T_M, not T (US76 eq. 50).
    assert st.a[1] == pytest.approx(np.sqrt(1.4 * 8314.32 / 28.9644 * 186.946), rel=1e-6)


@pytest.mark.skipif(not HAS_AMBIANCE, reason="ambiance not installed")
def test_ambiance_and_builtin_agree():
    """The two US76 paths agree from -5 km to 86 km: T and a to 1e-6 (ICAO's
    R = 287.05287 against US76's R*/M0 = 287.0531), p and rho to 2e-5
    (ICAO's rounded layer-base pressures)."""
    h = np.linspace(-5000.0, 86000.0, 1821)
    a = atmosphere(h, backend="ambiance")
    b = atmosphere(h, backend="builtin")
    np.testing.assert_allclose(a.T, b.T, rtol=1e-6)
    np.testing.assert_allclose(a.a, b.a, rtol=1e-6)
    np.testing.assert_allclose(a.p, b.p, rtol=2e-5)
    np.testing.assert_allclose(a.rho, b.rho, rtol=2e-5)


def test_auto_is_the_builtin_us76_and_does_not_import_ambiance():
    """"auto" is US76 itself (the built-in formulas, exact to the standard's tables); the ICAO 1993
    package is a cross-check on request, and loading it is not paid by every command."""
    import subprocess

    h = np.array([0.0, 5000.0, 30000.0, 85000.0])
    auto = atmosphere(h)
    builtin = atmosphere(h, backend="builtin")
    for f in ("T", "p", "rho", "a"):
        np.testing.assert_array_equal(getattr(auto, f), getattr(builtin, f))
    code = ("import sys, phugoid; phugoid.longitudinal_model(phugoid.load_aircraft('boeing747'), 'cruise_high');"
            "print('ambiance' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == "False", r.stderr


def test_fallback_without_ambiance(monkeypatch):
    """With ambiance unimportable, "auto" gives the built-in result and
    "ambiance" is refused with a ModelError."""
    h = np.array([0.0, 12000.0, 60000.0])
    builtin = atmosphere(h, backend="builtin")
    monkeypatch.setitem(sys.modules, "ambiance", None)   # import now fails
    auto = atmosphere(h)
    for f in ("T", "p", "rho", "a"):
        np.testing.assert_array_equal(getattr(auto, f), getattr(builtin, f))
    with pytest.raises(ModelError, match="ambiance"):
        atmosphere(h, backend="ambiance")


# ---------------------------------------------------------------------------
# ARDC Model Atmosphere 1959
# ---------------------------------------------------------------------------

#: ARDC 1959 table values as reprinted in Anderson, *Introduction to Flight*,
#: standard-atmosphere appendix (SI), transcribed in the isadora package's
#: tests/test_ardc_reference.py: Z [m] -> (T [K], p [Pa], rho [kg/m^3]).
#: The 5 km entry is also the one Anderson's worked troposphere example
#: compares with (p = 5.4048e4 N/m^2, rho = 0.73643 kg/m^3).
ARDC_TABLE = {
    5000.0: ("255.69", "54048", "0.73643"),
    16000.0: ("216.66", "10353", "0.16647"),
    25000.0: ("216.66", "2527.3", "0.040639"),
    40000.0: ("260.91", "299.77", "0.0040028"),
}


@pytest.mark.parametrize("z", sorted(ARDC_TABLE))
def test_ardc_table(z):
    """Validation: ARDC 1959 (Anderson's appendix), to the printed digits."""
    T, p, rho = ARDC_TABLE[z]
    st = atmosphere(z, model="ardc1959")
    assert_printed(st.T, T)
    assert_printed(st.p, p)
    assert_printed(st.rho, rho)


@pytest.mark.parametrize("h_ft, rho_printed, a_printed", [
    (0.0, "0.0023769", "1116.45"),
    (20000.0, "0.0012673", "1036.94"),
])
def test_ardc_xv5a_values(h_ft, rho_printed, a_printed):
    """Validation: the ARDC 1959 model atmosphere's values (as GE (1964) uses them) for the
    XV-5A check (sea level and 20,000 ft). Density to the printed digits.
    Speed of sound to 2e-5 relative: our ARDC gives 1116.444 and 1036.926
    ft/s, which round to 1116.44 and 1036.93. No constant set tried
    (T0 288.15/288.16 K, R 287.0-287.1 J/(kg K), with and without the
    geopotential conversion) rounds to both printed values, so they are not
    from one consistent table; the 6e-6 and 1.3e-5 differences are far below
    anything that matters for the XV-5A modes."""
    st = atmosphere(h_ft * FT, model="ardc1959")
    assert_printed(st.rho, rho_printed, scale=SLUG_PER_FT3)
    assert st.a / FTPS == pytest.approx(float(a_printed), rel=2e-5)


def test_ardc_40000_ft_density():
    """ARDC 1959 at 40,000 ft: 5.8727e-4 slug/ft^3 (Anderson's English-unit
    appendix), to the printed digits; US76 gives
    5.8728e-4 here (test_us76_40000_ft)."""
    assert_printed(density(40000.0 * FT, model="ardc1959"), "5.8727e-4",
                   scale=SLUG_PER_FT3)


def test_ardc_layer_structure():
    """The ARDC gradients and base temperatures (JSBSim FGAtmosphere.cpp
    1959 model, from Anderson; in R and ft there): 288.16 K at sea level,
    216.66 K isothermal 11-25 km', +3 K/km' to 282.66 K at 47 km',
    isothermal to 53 km', -4.5 K/km' to 165.66 K at 79 km'."""
    Hb, L, Tb, _ = atm_mod._BASES["ardc1959"]
    np.testing.assert_allclose(Tb, [288.16, 216.66, 216.66, 282.66, 282.66, 165.66],
                               atol=1e-9)
    # JSBSim's English-unit base temperatures [R] (exact) and gradients
    # [R/ft] (printed to about 1e-5: 3 K/km is 0.00164592 R/ft, printed
    # 0.00164594).
    np.testing.assert_allclose(Tb * 1.8, [518.688, 389.988, 389.988, 508.788,
                                          508.788, 298.188], atol=1e-6)
    np.testing.assert_allclose(np.array(L) * 1.8 * FT,
                               [-0.0035662, 0, 0.00164594, 0, -0.00246891, 0],
                               rtol=2e-5)


def test_ardc_and_us76_agree_below_20km():
    """Below 20 km the models differ only by T0 (288.16 against 288.15 K) and
    R (287.0396 against 287.0531 J/(kg K)): T within 0.011 K, density within
    2e-5, speed of sound within 1e-5 (derived bounds, not table values)."""
    h = np.linspace(0.0, 20000.0, 401)
    u = atmosphere(h, backend="builtin")
    d = atmosphere(h, model="ardc1959")
    assert np.max(np.abs(d.T - u.T)) < 0.011
    np.testing.assert_allclose(d.rho, u.rho, rtol=2e-5)
    np.testing.assert_allclose(d.a, u.a, rtol=1e-5)
    # ... and they part above 25 km: ARDC is about 10.6 K warmer at 40 km.
    assert atmosphere(40000.0, model="ardc1959").T - atmosphere(40000.0).T > 10.0


# ---------------------------------------------------------------------------
# Interface
# ---------------------------------------------------------------------------

def test_scalar_in_scalar_out():
    st = atmosphere(1000.0)
    assert isinstance(st, AtmosphereState)
    for f in ("h", "T", "p", "rho", "a"):
        assert np.ndim(getattr(st, f)) == 0
    assert st.model == "us1976"
    assert float(st.h) == 1000.0


def test_shape_preserved_and_read_only():
    h = np.array([[0.0, 1000.0, 2000.0], [3000.0, 4000.0, 5000.0]])
    st = atmosphere(h)
    for f in ("h", "T", "p", "rho", "a"):
        x = getattr(st, f)
        assert x.shape == (2, 3)
        with pytest.raises(ValueError):
            x[0, 0] = 1.0
    np.testing.assert_array_equal(st.h, h)


def test_vectorised_equals_scalar_calls():
    h = np.array([-2000.0, 0.0, 7000.0, 15000.0, 33000.0, 52000.0, 83000.0])
    for model in ("us1976", "ardc1959"):
        vec = atmosphere(h, model=model, backend="builtin")
        for i, hi in enumerate(h):
            one = atmosphere(hi, model=model, backend="builtin")
            assert one.rho == vec.rho[i] and one.a == vec.a[i] and one.T == vec.T[i]


def test_frozen():
    st = atmosphere(0.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        st.T = 300.0


def test_convenience_functions():
    h = np.array([0.0, 6096.0, 12192.0])
    st = atmosphere(h, model="ardc1959")
    np.testing.assert_array_equal(density(h, model="ardc1959"), st.rho)
    np.testing.assert_array_equal(speed_of_sound(h, model="ardc1959"), st.a)


def test_to_dict():
    d = atmosphere([0.0, 1000.0]).to_dict()
    assert d["model"] == "us1976"
    assert d["units"]["rho"] == "kg/m^3"
    assert len(d["rho"]) == 2 and isinstance(d["rho"][0], float)
    assert isinstance(atmosphere(0.0).to_dict()["T"], float)


def test_geopotential_altitude():
    """US76 eq. 18, H = r0 Z / (r0 + Z): the 86 km top of the US76 lower
    atmosphere is H = 84.852 km' (US76 Table 4), to the printed digits."""
    assert_printed(geopotential_altitude(86000.0), "84852")
    assert geopotential_altitude(0.0) == 0.0
    r0 = 6356766.0
    assert geopotential_altitude(r0 * 11000.0 / (r0 - 11000.0)) == pytest.approx(11000.0, abs=1e-9)


def test_hydrostatic_consistency():
    """dp/dh = -rho g(h), g = g0 (r0 / (r0 + h))^2 (US76 eqs. 17, 31): a
    physics check of the layer formulas by central differences, 1e-6."""
    h = np.array([3000.0, 15000.0, 25000.0, 45000.0, 65000.0])
    for model in ("us1976", "ardc1959"):
        dh = 0.5
        pp = atmosphere(h + dh, model=model, backend="builtin").p
        pm = atmosphere(h - dh, model=model, backend="builtin").p
        st = atmosphere(h, model=model, backend="builtin")
        g = 9.80665 * (6356766.0 / (6356766.0 + h)) ** 2
        np.testing.assert_allclose((pp - pm) / (2 * dh), -st.rho * g, rtol=1e-6)


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("model, h, lo, hi", [
    ("us1976", 86000.5, "-5000", "86000"),
    ("us1976", -5001.0, "-5000", "86000"),
    ("ardc1959", 95000.0, "-5000", "90000"),
])
def test_out_of_range_raises_dataerror(model, h, lo, hi):
    with pytest.raises(DataError) as exc:
        atmosphere(h, model=model)
    msg = str(exc.value)
    assert f"{h:g} m" in msg and lo in msg and hi in msg and model in msg
    assert "\n" not in msg
    assert isinstance(exc.value, PhugoidError)


def test_out_of_range_array_names_first_and_count():
    with pytest.raises(DataError, match=r"altitude 90000 m .* \(2 values out of range\)"):
        atmosphere([0.0, 90000.0, 1.0e5])


def test_non_finite_and_bad_names():
    with pytest.raises(DataError, match="finite"):
        atmosphere([0.0, np.nan])
    with pytest.raises(DataError, match="unknown atmosphere model"):
        atmosphere(0.0, model="isa")
    with pytest.raises(DataError, match="unknown atmosphere backend"):
        atmosphere(0.0, backend="fast")
    with pytest.raises(ModelError, match="us1976"):
        atmosphere(0.0, model="ardc1959", backend="ambiance")
    with pytest.raises(DataError, match="real number"):
        atmosphere("high")
