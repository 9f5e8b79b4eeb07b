"""Standard atmospheres: temperature, pressure, density and speed of sound.

Two models, both functions of *geometric* altitude ``h`` [m] and vectorised
over it:

``"us1976"``
    U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562, also NASA TM-X-74335),
    lower atmosphere, -5 km to 86 km geometric, from our implementation of
    its layer formulas (checked against the standard's tables,
    ``tests/test_atmosphere.py``). The optional ``ambiance`` package (an
    implementation of the ICAO Standard Atmosphere, Doc 7488/3, 1993, which
    agrees with US76 to 2e-5, see below) is used only when asked for with
    ``backend="ambiance"``, as an independent cross-check; importing it costs
    about half a second (it imports scipy.optimize).
``"ardc1959"``
    The ARDC Model Atmosphere, 1959 (Minzner, Champion and Pond,
    AFCRC-TR-59-267), the atmosphere of the XV-5A report (GE (1964)), 0 km to
    90 km geometric (and its troposphere extended to -5 km).

Comparison of the models
------------------------
ICAO 1993 (``ambiance``) and US76 share every defining constant and the
molecular-scale temperature profile up to 80 km geopotential (81.02 km
geometric): sea level 288.15 K, 101325 Pa; ``R* = 8314.32 J/(kmol K)``,
``g0 = 9.80665 m/s^2``, ``gamma = 1.4`` and the geopotential conversion with
``r0 = 6 356 766 m``. They differ only in that ICAO carries one more digit of
``M0`` (28.964420 against 28.9644 kg/kmol, so R = 287.05287 against
287.0531 J/(kg K); 3.5e-7 in speed of sound), tabulates rounded layer-base
pressures (22632.0 Pa against US76's 22632.06, ...; relative differences
below 1e-5) and stops at 80 km geopotential, while US76 continues to 86 km
geometric (84.852 km geopotential) and, above 80 km geometric, lets the mean
molecular weight fall (Table 8, M/M0 = 0.999579 at 86 km), so that the
kinetic temperature is ``T = T_M M/M0`` while pressure, density and speed of
sound follow the molecular-scale temperature ``T_M``.

ARDC 1959 against US76:

=========================  ======================  ======================
quantity                   ARDC 1959               US76
=========================  ======================  ======================
sea-level temperature      288.16 K (ice point     288.15 K (ice point
                           273.16 K)               273.15 K)
sea-level pressure         101325 Pa               101325 Pa
molecular weight M0        28.966 kg/kmol          28.9644 kg/kmol
gas constant R*            8314.39 J/(kmol K)      8314.32 J/(kmol K)
R = R*/M0                  287.0396 J/(kg K)       287.0531 J/(kg K)
geopotential conversion    r0 = 6 356 766 m,       the same
                           g0 = 9.80665 m/s^2
0-11 km'                   -6.5 K/km               -6.5 K/km
11-20 km'                  isothermal, 216.66 K    isothermal, 216.65 K
20-25 km'                  isothermal              +1.0 K/km
25-47 km'                  +3.0 K/km (to 282.66)   (+1.0 to 32, +2.8 to 47,
                                                   to 270.65 K)
47-53 km'                  isothermal              (isothermal 47-51,
                                                   -2.8 K/km 51-71)
53-79 km'                  -4.5 K/km (to 165.66)   (-2.0 K/km 71-84.852)
79-90 km'                  isothermal              (ends at 84.852 km')
=========================  ======================  ======================

Below 20 km the two differ only by the 0.01 K in sea-level temperature and
the 5e-5 in R: temperature agrees within 0.011 K, density within 1.3e-5 and
speed of sound within 1e-5, far below anything that matters for flight
dynamics. Above 20 km they part (at 40 km
ARDC is 10 K warmer).

Sources for ARDC 1959: the sea-level values and layer gradients above are
those of the ARDC tables as reproduced in Anderson, *Introduction to Flight*,
appendices (SI and English units), whose 1999 transcription into JSBSim's
``FGAtmosphere.cpp`` (1959 model: layer bases 0, 36089, 82020, 154198,
173882, 259183, 295272 ft geopotential; gradients -0.0035662, 0, +0.00164594,
0, -0.00246891, 0, +0.00219459 R/ft) agrees. The gas constant
``R* = 8314.39`` with ``M0 = 28.966`` is our reading: with it the model
reproduces the ARDC table values at 5, 16, 25 and 40 km to their printed
digits, which the US76 ``R* = 8314.32`` does not (25 km density off by one
in the last digit). Above 90 km the ARDC molecular weight varies and is not
implemented here. Below sea level the troposphere gradient is extended to
-5 km as the ICAO and US76 tables do; no ARDC table was checked there.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from phugoid.errors import DataError, ModelError

__all__ = [
    "AtmosphereState",
    "atmosphere",
    "density",
    "speed_of_sound",
    "density_and_speed_of_sound",
    "density_and_speed_of_sound_one",
    "geopotential_altitude",
    "MODELS",
]


@dataclass(frozen=True)
class _Model:
    name: str
    title: str
    T0: float                 # sea-level temperature [K]
    p0: float                 # sea-level pressure [Pa]
    R_star: float             # universal gas constant [J/(kmol K)]
    M0: float                 # sea-level molecular weight [kg/kmol]
    g0: float                 # standard gravity (defines the geopotential metre) [m/s^2]
    r0: float                 # earth radius of the geopotential conversion [m]
    gamma: float              # ratio of specific heats [-]
    H_base: tuple[float, ...]  # layer bases, geopotential [m']
    lapse: tuple[float, ...]   # molecular-scale temperature gradient [K/m']
    h_min: float              # valid geometric range [m]
    h_max: float

    @property
    def R(self) -> float:
        """Specific gas constant R*/M0 [J/(kg K)]."""
        return self.R_star / self.M0


US1976 = _Model(
    name="us1976",
    title="U.S. Standard Atmosphere 1976",
    T0=288.15, p0=101325.0, R_star=8314.32, M0=28.9644, g0=9.80665,
    r0=6356766.0, gamma=1.4,
    # US76 Table 4: H_b [km'] and L_M,b [K/km'].
    H_base=(0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0),
    lapse=(-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3),
    h_min=-5000.0, h_max=86000.0,
)

ARDC1959 = _Model(
    name="ardc1959",
    title="ARDC Model Atmosphere 1959",
    T0=288.16, p0=101325.0, R_star=8314.39, M0=28.966, g0=9.80665,
    r0=6356766.0, gamma=1.4,
    H_base=(0.0, 11000.0, 25000.0, 47000.0, 53000.0, 79000.0),
    lapse=(-6.5e-3, 0.0, 3.0e-3, 0.0, -4.5e-3, 0.0),
    h_min=-5000.0, h_max=90000.0,
)

#: The models by name.
MODELS: dict[str, _Model] = {m.name: m for m in (US1976, ARDC1959)}

#: US76 Table 8: M/M0 at geometric altitude 80.0, 80.5, ..., 86.0 km; 1 below 80 km.
_US76_Z_M = np.arange(80000.0, 86000.0 + 1.0, 500.0)
_US76_M_RATIO = np.array([1.0, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909,
                          0.999870, 0.999829, 0.999786, 0.999741, 0.999694,
                          0.999641, 0.999579])

#: Highest geometric altitude handed to ``ambiance`` (the M/M0 variation of
#: US76 starts here; ambiance itself stops at 81.02 km).
_AMBIANCE_H_MAX = 80000.0

_BACKENDS = ("auto", "ambiance", "builtin")


def _layer_bases(m: _Model) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Base temperature and pressure of every layer from the defining constants."""
    Hb = np.asarray(m.H_base, dtype=float)
    L = np.asarray(m.lapse, dtype=float)
    Tb = np.empty_like(Hb)
    pb = np.empty_like(Hb)
    Tb[0], pb[0] = m.T0, m.p0
    gmr = m.g0 * m.M0 / m.R_star          # [K/m']
    for i in range(1, Hb.size):
        dH = Hb[i] - Hb[i - 1]
        Tb[i] = Tb[i - 1] + L[i - 1] * dH
        if L[i - 1] == 0.0:
            pb[i] = pb[i - 1] * np.exp(-gmr * dH / Tb[i - 1])
        else:
            pb[i] = pb[i - 1] * (Tb[i - 1] / Tb[i]) ** (gmr / L[i - 1])
    return Hb, L, Tb, pb


_BASES = {name: _layer_bases(m) for name, m in MODELS.items()}
#: per model: the exponent g0 M0/(R* L) of each gradient layer (1 where isothermal) and g0 M0/R*
_EXPONENTS = {name: (m.g0 * m.M0 / m.R_star / np.where(_BASES[name][1] == 0.0, 1.0, _BASES[name][1]),
                     m.g0 * m.M0 / m.R_star) for name, m in MODELS.items()}
_ISO = {name: _BASES[name][1] == 0.0 for name in MODELS}
#: the same layer data as Python floats, for the scalar path of :func:`density_and_speed_of_sound`
_LISTS = {name: tuple(x.tolist() for x in _BASES[name]) + (_EXPONENTS[name][0].tolist(),) for name in MODELS}


@dataclass(frozen=True)
class AtmosphereState:
    """Atmospheric state at one or more geometric altitudes.

    Every field has the shape of the altitude passed in (a numpy scalar for
    a scalar altitude); arrays are read-only.

    Attributes
    ----------
    h : numpy.ndarray or numpy.float64
        Geometric altitude [m], as given.
    T : numpy.ndarray or numpy.float64
        Kinetic temperature [K].
    p : numpy.ndarray or numpy.float64
        Pressure [Pa].
    rho : numpy.ndarray or numpy.float64
        Density [kg/m^3].
    a : numpy.ndarray or numpy.float64
        Speed of sound [m/s].
    model : str
        ``"us1976"`` or ``"ardc1959"``.
    """

    h: np.ndarray
    T: np.ndarray
    p: np.ndarray
    rho: np.ndarray
    a: np.ndarray
    model: str

    def to_dict(self) -> dict:
        """Plain JSON-ready dict (floats or lists of floats), SI units."""
        def conv(x):
            return np.asarray(x, dtype=float).tolist()
        return {"model": self.model, "h": conv(self.h), "T": conv(self.T),
                "p": conv(self.p), "rho": conv(self.rho), "a": conv(self.a),
                "units": {"h": "m", "T": "K", "p": "Pa", "rho": "kg/m^3", "a": "m/s"}}


def _get_model(model: str) -> _Model:
    try:
        return MODELS[model]
    except (KeyError, TypeError):
        raise DataError(f"unknown atmosphere model {model!r}; expected one of "
                        f"{', '.join(repr(k) for k in MODELS)}") from None


def _check_altitude(h, m: _Model) -> np.ndarray:
    try:
        h = np.array(h, dtype=float)
    except (TypeError, ValueError):
        raise DataError("altitude must be a real number or an array of real numbers [m]") from None
    if h.size and h.min() >= m.h_min and h.max() <= m.h_max:      # False for nan as well
        return h
    if not np.isfinite(h).all():
        raise DataError("altitude must be finite [m]")
    bad = (h < m.h_min) | (h > m.h_max)
    if bad.any():
        first = h[bad].flat[0]
        count = int(np.count_nonzero(bad))
        more = f" ({count} values out of range)" if count > 1 else ""
        raise DataError(f"altitude {first:g} m is outside the valid range of the "
                        f"'{m.name}' atmosphere, {m.h_min:g} m to {m.h_max:g} m "
                        f"geometric{more}")
    return h


def geopotential_altitude(h, *, model: str = "us1976"):
    """Geopotential altitude for a geometric altitude.

    Parameters
    ----------
    h : float or array_like
        Geometric altitude [m].
    model : {"us1976", "ardc1959"}, optional
        Model whose earth radius defines the conversion.

    Returns
    -------
    numpy.ndarray or numpy.float64
        Geopotential altitude [m'] (standard geopotential metres).

    Notes
    -----
    ``H = r0 h / (r0 + h)`` with ``r0 = 6 356 766 m`` (US76 eq. 18; the same
    radius for ARDC 1959). No range check.
    """
    m = _get_model(model)
    h = np.asarray(h, dtype=float)
    return (m.r0 * h / (m.r0 + h))[()]


def _builtin(h: np.ndarray, m: _Model) -> tuple[np.ndarray, ...]:
    """T, p, rho, a from the layer formulas (US76 eqs. 23, 33a, 33b, 42, 50)."""
    Hb, L, Tb, pb = _BASES[m.name]
    expo, gmr = _EXPONENTS[m.name]
    H = m.r0 * h / (m.r0 + h)
    i = np.searchsorted(Hb, H, side="right") - 1                  # <= Hb.size - 1
    np.maximum(i, 0, out=i)
    Ti, pi, dH = Tb[i], pb[i], H - Hb[i]
    TM = Ti + L[i] * dH
    iso = _ISO[m.name][i]
    if iso.any():
        p = np.where(iso, pi * np.exp(-gmr * dH / Ti), pi * (Ti / TM) ** expo[i])
    else:
        p = pi * (Ti / TM) ** expo[i]
    rho = p * (m.M0 / m.R_star) / TM
    a = np.sqrt((m.gamma * m.R_star / m.M0) * TM)
    T = TM
    if m is US1976 and h.size and h.max() > _US76_Z_M[0]:
        T = TM * np.interp(h, _US76_Z_M, _US76_M_RATIO, left=1.0, right=_US76_M_RATIO[-1])
    return T, p, rho, a


def _ambiance_module():
    """The ``ambiance`` module, or None when it is not installed (lazy import)."""
    try:
        import ambiance
    except ImportError:
        return None
    return ambiance


def _with_ambiance(h: np.ndarray, amb) -> tuple[np.ndarray, ...]:
    T, p, rho, a = (np.empty_like(h) for _ in range(4))
    low = h <= _AMBIANCE_H_MAX
    if np.any(low):
        st = amb.Atmosphere(h[low])
        T[low] = st.temperature
        p[low] = st.pressure
        rho[low] = st.density
        a[low] = st.speed_of_sound
    if not np.all(low):
        hi = ~low
        T[hi], p[hi], rho[hi], a[hi] = _builtin(h[hi], US1976)
    return T, p, rho, a


def atmosphere(h, *, model: str = "us1976", backend: str = "auto") -> AtmosphereState:
    """Standard-atmosphere state at geometric altitude(s).

    Parameters
    ----------
    h : float or array_like
        Geometric altitude above mean sea level [m]; any shape.
    model : {"us1976", "ardc1959"}, optional
        ``"us1976"``: U.S. Standard Atmosphere 1976, valid -5000 m to
        86000 m. ``"ardc1959"``: ARDC Model Atmosphere 1959, valid -5000 m
        to 90000 m.
    backend : {"auto", "ambiance", "builtin"}, optional
        For ``"us1976"`` only: ``"auto"`` and ``"builtin"`` use the built-in
        US76 layer formulas; ``"ambiance"`` uses the ``ambiance`` package
        (ICAO 1993, which agrees with US76 to 2e-5 up to 80 km geometric)
        and requires it.
        ``"ardc1959"`` is always built in (``"ambiance"`` is refused).

    Returns
    -------
    AtmosphereState
        ``h`` [m], ``T`` [K], ``p`` [Pa], ``rho`` [kg/m^3], ``a`` [m/s], each
        of the shape of ``h``.

    Raises
    ------
    phugoid.errors.DataError
        If an altitude is not finite or outside the model's range (the
        message names the altitude and the range), or the model or backend
        name is unknown.
    phugoid.errors.ModelError
        If ``backend="ambiance"`` and the package is not installed, or is
        asked for the ARDC model.

    Notes
    -----
    Geopotential altitude ``H = r0 h / (r0 + h)`` (US76 eq. 18). In a layer
    with base ``H_b``, ``T_M,b``, ``P_b`` and gradient ``L``:
    ``T_M = T_M,b + L (H - H_b)`` (eq. 23);
    ``P = P_b (T_M,b / T_M)^(g0 M0 / (R* L))`` for ``L != 0`` (eq. 33a) and
    ``P = P_b exp(-g0 M0 (H - H_b) / (R* T_M,b))`` for ``L = 0`` (eq. 33b);
    ``rho = P M0 / (R* T_M)`` (eq. 42); ``a = (gamma R* T_M / M0)^0.5``
    (eq. 50); kinetic temperature ``T = T_M M / M0`` with ``M/M0`` from
    US76 Table 8 above 80 km (eq. 22), linearly interpolated. ``P_b`` is
    computed from the sea-level values, which reproduces the US76 layer-base
    pressures (22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420 Pa)
    to their printed digits. The same formulas with the ARDC constants give
    the ARDC 1959 model. See the module docstring for the differences.

    Examples
    --------
    >>> st = atmosphere([0.0, 11000.0])
    >>> [round(float(x), 3) for x in st.T]
    [288.15, 216.774]
    """
    m = _get_model(model)
    if backend not in _BACKENDS:
        raise DataError(f"unknown atmosphere backend {backend!r}; expected one of "
                        f"{', '.join(repr(b) for b in _BACKENDS)}")
    hh = _check_altitude(h, m)
    flat = hh.reshape(-1)
    amb = None
    if m is US1976 and backend == "ambiance":
        amb = _ambiance_module()
        if amb is None and backend == "ambiance":
            raise ModelError("backend 'ambiance' needs the ambiance package; install it "
                             "with pip install 'phugoid[atmosphere]' or use backend='auto'")
    elif backend == "ambiance":
        raise ModelError(f"backend 'ambiance' implements only the 'us1976' model, not "
                         f"{m.name!r}; use backend='auto' or 'builtin'")
    if amb is not None:
        T, p, rho, a = _with_ambiance(flat, amb)
    else:
        T, p, rho, a = _builtin(flat, m)

    shape = hh.shape

    def out(x):
        x = x.reshape(shape)
        if not shape:
            return x[()]
        x.flags.writeable = False
        return x

    return AtmosphereState(h=out(hh.copy()), T=out(T), p=out(p), rho=out(rho), a=out(a),
                           model=m.name)


def density(h, *, model: str = "us1976", backend: str = "auto"):
    """Air density [kg/m^3] at geometric altitude ``h`` [m].

    Shorthand for ``atmosphere(h, model=model, backend=backend).rho``; see
    :func:`atmosphere` for the parameters, range and sources.
    """
    return atmosphere(h, model=model, backend=backend).rho


def speed_of_sound(h, *, model: str = "us1976", backend: str = "auto"):
    """Speed of sound [m/s] at geometric altitude ``h`` [m].

    Shorthand for ``atmosphere(h, model=model, backend=backend).a``; see
    :func:`atmosphere` for the parameters, range and sources.
    """
    return atmosphere(h, model=model, backend=backend).a


#: Up to this many altitudes :func:`density_and_speed_of_sound` works in Python floats.
_SCALAR_MAX = 8


def density_and_speed_of_sound(h, *, model: str = "us1976"):
    """Density [kg/m^3] and speed of sound [m/s] at geometric altitudes, built-in models.

    The same values as ``atmosphere(h, model=model)`` (``rho`` and ``a``; the
    built-in layer formulas, US76 eqs. 33a, 33b, 42 and 50), without the
    temperature or the :class:`AtmosphereState`; up to 8 altitudes it works
    in Python floats (a few microseconds), which may differ from the array
    path in the last bit.

    Parameters
    ----------
    h : array_like, shape (n,)
        Geometric altitude [m].
    model : {"us1976", "ardc1959"}, optional

    Returns
    -------
    rho, a : ndarray, shape (n,)
        Density [kg/m^3] and speed of sound [m/s].

    Raises
    ------
    phugoid.errors.DataError
        As :func:`atmosphere` (altitude not finite or out of range, unknown model).
    """
    m = _get_model(model)
    hh = np.asarray(h, dtype=float).reshape(-1)
    zs = hh.tolist() if hh.size <= _SCALAR_MAX else None
    if zs is None or not all(m.h_min <= z <= m.h_max for z in zs):    # False for nan as well
        hh = _check_altitude(hh, m)
        if zs is None:
            return _builtin(hh, m)[2:]
    rho, a = zip(*(_rho_a(z, m) for z in zs))
    return np.array(rho), np.array(a)


def _rho_a(z, m):
    """(rho, a) at one checked geometric altitude z [m], Python floats (the formulas of :func:`_builtin`)."""
    Hb, L, Tb, pb, expo = _LISTS[m.name]
    H = m.r0 * z / (m.r0 + z)
    i = bisect.bisect_right(Hb, H) - 1
    if i < 0:
        i = 0
    Ti, dH = Tb[i], H - Hb[i]
    TM = Ti + L[i] * dH
    p = pb[i] * (math.exp(-_EXPONENTS[m.name][1] * dH / Ti) if L[i] == 0.0 else (Ti / TM) ** expo[i])
    return p * (m.M0 / m.R_star) / TM, math.sqrt((m.gamma * m.R_star / m.M0) * TM)


def density_and_speed_of_sound_one(z: float, *, model: str = "us1976"):
    """:func:`density_and_speed_of_sound` of one altitude as two floats (rho [kg/m^3], a [m/s]).

    Raises
    ------
    phugoid.errors.DataError
        As :func:`atmosphere`.
    """
    m = _get_model(model)
    if not m.h_min <= z <= m.h_max:                                 # False for nan as well
        _check_altitude([z], m)
    return _rho_a(z, m)
