"""The ``[uncertainty]`` table: distributions of an aircraft's derivatives and parameters.

Read from the aircraft file itself (its top-level ``[uncertainty]`` table) or
from a separate TOML file holding the same table (``phugoid uncertainty
--uncertainty FILE``).  The format is described in ``docs/uncertainty.md``::

    [uncertainty]
    default_sigma_pct = 10                      # optional: every other derivative, normal, 10 %
    Cm_alpha = { sigma_pct = 10 }               # normal, sigma 10 % of |nominal|
    Cm_q = { sigma = 3.0, keep_sign = true }    # normal, absolute sigma, truncated at 0
    CL_alpha = { pct = 5 }                      # uniform, nominal +- 5 %
    Cn_beta = { low = 0.10, high = 0.20 }       # uniform, absolute bounds
    mass = { sigma_pct = 3 }
    xcg = { sigma = 0.02 }                      # fraction of the MAC

    [[uncertainty.correlated]]
    parameters = ["Cm_alpha", "CL_alpha"]
    correlation = [[1.0, 0.8], [0.8, 1.0]]

Absolute values (``sigma``, ``low``, ``high``) are in the file's unit system
(``units`` of the aircraft file; a separate file may say its own ``units``),
per radian for angle derivatives; they are converted to SI here.  Which
parameters a condition has is checked when the table is applied to it
(:mod:`phugoid.envelope.uncertainty_sampling`).  Every error is a one-line
:class:`~phugoid.errors.DataError` naming the file and the key.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phugoid import units as U
from phugoid.errors import DataError
from phugoid.io import schema as S

__all__ = ["ParameterSpec", "UncertaintySpec", "parse_uncertainty", "read_uncertainty", "aircraft_uncertainty",
           "default_spec", "PHYSICAL", "si_factor"]

#: parameters other than derivatives: their unit dimension (:mod:`phugoid.units`)
PHYSICAL = {"mass": "mass", "Ix": "inertia", "Iy": "inertia", "Iz": "inertia", "Ixz": "inertia", "xcg": "none"}
_OPTIONS = ("default_sigma_pct", "correlated", "units")
_ENTRY_KEYS = ("sigma_pct", "sigma", "pct", "low", "high", "keep_sign")


@dataclass(frozen=True)
class ParameterSpec:
    """The distribution of one parameter.

    Attributes
    ----------
    name : str
        A derivative key of the condition (``Cm_alpha``, ``Xu`` ...) or ``mass``, ``Ix``, ``Iy``,
        ``Iz``, ``Ixz``, ``xcg``.
    kind : {"normal", "uniform"}
    sigma_pct : float or None
        Normal: standard deviation in percent of |nominal| [%].
    sigma : float or None
        Normal: absolute standard deviation [SI, per rad].
    pct : float or None
        Uniform: half-width in percent of |nominal| [%].
    low, high : float or None
        Uniform: absolute bounds [SI, per rad].
    keep_sign : bool
        Truncate the distribution at zero so that the sample keeps the nominal's sign (always on
        for mass and the moments of inertia).
    """

    name: str
    kind: str
    sigma_pct: float | None = None
    sigma: float | None = None
    pct: float | None = None
    low: float | None = None
    high: float | None = None
    keep_sign: bool = False


@dataclass(frozen=True)
class UncertaintySpec:
    """An ``[uncertainty]`` table, converted to SI.

    Attributes
    ----------
    parameters : tuple of ParameterSpec
        In the order of the file.
    groups : tuple of (tuple of str, ndarray)
        Correlated groups: the parameter names and their correlation matrix (positive definite).
    default_sigma_pct : float or None
        Normal sigma [%] of every derivative of the condition not listed.
    source : str
        Where the table was read (file path, or a description).
    """

    parameters: tuple = ()
    groups: tuple = ()
    default_sigma_pct: float | None = None
    source: str = ""

    def names(self) -> tuple:
        return tuple(p.name for p in self.parameters)


def si_factor(name: str, system: str) -> float:
    """The factor from the file's unit ``system`` to SI of an absolute value of parameter ``name``.

    Nondimensional derivatives: 1 (per rad); dimensional derivatives (form b, absolute):
    force or moment per velocity, rate or acceleration as in :mod:`phugoid.io.aircraft_toml`;
    ``mass``, inertias: :func:`phugoid.units.factor`; ``xcg``: 1 (fraction of the MAC).
    """
    if name in PHYSICAL:
        return U.factor(PHYSICAL[name], system)
    dims = {**S.DIM_LON, **S.DIM_LAT}
    if name in dims:
        (kind, per_what), _, _ = dims[name]
        L, F = U.factor("length", system), U.factor("force", system)
        f = F if kind == "force" else F * L
        return f / {"velocity": L, "rate": 1.0, "accel": L, "control": 1.0}[per_what]
    return 1.0


def _number(v, *, source, key, positive=False, nonneg=False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise DataError(f"expected a number, got {v!r}", source=source, key=key)
    x = float(v)
    if not math.isfinite(x):
        raise DataError(f"expected a finite number, got {x}", source=source, key=key)
    if positive and not x > 0:
        raise DataError(f"expected a positive number, got {x:g}", source=source, key=key)
    if nonneg and x < 0:
        raise DataError(f"expected a number >= 0, got {x:g}", source=source, key=key)
    return x


def _entry(name, raw, *, source, system) -> ParameterSpec:
    key = f"uncertainty.{name}"
    if not isinstance(raw, dict):
        raise DataError("expected a table such as { sigma_pct = 10 }, { sigma = ... }, { pct = 5 } or "
                        "{ low = ..., high = ... }", source=source, key=key)
    bad = [k for k in raw if k not in _ENTRY_KEYS]
    if bad:
        raise DataError(f"unknown key '{bad[0]}' (allowed: {', '.join(_ENTRY_KEYS)})", source=source,
                        key=f"{key}.{bad[0]}")
    given = [k for k in ("sigma_pct", "sigma", "pct") if k in raw] + (["low/high"] if "low" in raw or "high" in raw else [])
    if len(given) != 1:
        raise DataError("give exactly one of sigma_pct, sigma (normal), pct, or low and high (uniform); got "
                        + (", ".join(given) or "none"), source=source, key=key)
    keep = raw.get("keep_sign", False)
    if not isinstance(keep, bool):
        raise DataError(f"expected true or false, got {keep!r}", source=source, key=f"{key}.keep_sign")
    keep = keep or name in ("mass", "Ix", "Iy", "Iz")
    f = si_factor(name, system)
    kw = {}
    if "sigma_pct" in raw:
        kind = "normal"
        kw["sigma_pct"] = _number(raw["sigma_pct"], source=source, key=f"{key}.sigma_pct", nonneg=True)
    elif "sigma" in raw:
        kind = "normal"
        kw["sigma"] = _number(raw["sigma"], source=source, key=f"{key}.sigma", nonneg=True) * f
    elif "pct" in raw:
        kind = "uniform"
        kw["pct"] = _number(raw["pct"], source=source, key=f"{key}.pct", nonneg=True)
    else:
        kind = "uniform"
        for k in ("low", "high"):
            if k not in raw:
                raise DataError(f"a uniform distribution by bounds needs both low and high; '{k}' is missing",
                                source=source, key=f"{key}.{k}")
        lo = _number(raw["low"], source=source, key=f"{key}.low") * f
        hi = _number(raw["high"], source=source, key=f"{key}.high") * f
        if not lo < hi:
            raise DataError(f"expected low < high, got {raw['low']} and {raw['high']}", source=source, key=key)
        kw.update(low=lo, high=hi)
    return ParameterSpec(name=name, kind=kind, keep_sign=keep, **kw)


def _group(k, raw, names, *, source):
    key = f"uncertainty.correlated[{k}]"
    if not isinstance(raw, dict) or set(raw) != {"parameters", "correlation"}:
        raise DataError("expected a table with 'parameters' (a list of names) and 'correlation' (a matrix)",
                        source=source, key=key)
    params = raw["parameters"]
    if not isinstance(params, list) or len(params) < 2 or not all(isinstance(p, str) for p in params):
        raise DataError("expected a list of two or more parameter names", source=source, key=f"{key}.parameters")
    if len(set(params)) != len(params):
        raise DataError("a parameter is listed twice", source=source, key=f"{key}.parameters")
    missing = [p for p in params if p not in names]
    if missing:
        raise DataError(f"'{missing[0]}' has no distribution in [uncertainty]; give it one (e.g. "
                        f"{missing[0]} = {{ sigma_pct = 10 }})", source=source, key=f"{key}.parameters")
    n = len(params)
    C = raw["correlation"]
    try:
        R = np.array(C, dtype=float)
    except (TypeError, ValueError):
        R = None
    if R is None or R.shape != (n, n) or not np.all(np.isfinite(R)):
        raise DataError(f"expected a {n} x {n} matrix of numbers for {n} parameters", source=source,
                        key=f"{key}.correlation")
    if not (np.allclose(R, R.T, rtol=0, atol=1e-12) and np.all(np.diag(R) == 1.0) and np.all(np.abs(R) <= 1.0)):
        raise DataError("expected a symmetric matrix with unit diagonal and entries between -1 and 1",
                        source=source, key=f"{key}.correlation")
    try:
        np.linalg.cholesky(R)
    except np.linalg.LinAlgError:
        raise DataError("the correlation matrix is not positive definite (Cholesky failed): lower the "
                        "correlations or drop a parameter that is a combination of the others",
                        source=source, key=f"{key}.correlation") from None
    return tuple(params), R


def parse_uncertainty(table: dict, *, source: str = "<data>", units: str = "SI") -> UncertaintySpec:
    """Validate an ``[uncertainty]`` table and convert it to an :class:`UncertaintySpec` (SI).

    Parameters
    ----------
    table : dict
        The parsed table.
    source : str
        The file, for error messages.
    units : {"SI", "imperial"}
        The unit system of absolute values (the table's own ``units`` key overrides it).
    """
    if not isinstance(table, dict):
        raise DataError("expected a table [uncertainty]", source=source, key="uncertainty")
    system = table.get("units", units)
    if system not in U.UNIT_SYSTEMS:
        raise DataError(f"unknown unit system {system!r}; expected 'SI' or 'imperial'", source=source,
                        key="uncertainty.units")
    default = None
    if "default_sigma_pct" in table:
        default = _number(table["default_sigma_pct"], source=source, key="uncertainty.default_sigma_pct",
                          nonneg=True)
    params = []
    for name, raw in table.items():
        if name in _OPTIONS:
            continue
        if not name or name.strip() != name:
            raise DataError("expected a parameter name", source=source, key=f"uncertainty.{name!r}")
        params.append(_entry(name, raw, source=source, system=system))
    groups_raw = table.get("correlated", [])
    if not isinstance(groups_raw, list):
        raise DataError("expected an array of tables [[uncertainty.correlated]]", source=source,
                        key="uncertainty.correlated")
    names = {p.name for p in params}
    groups = [_group(k, g, names, source=source) for k, g in enumerate(groups_raw)]
    seen = {}
    for k, (ps, _) in enumerate(groups):
        for p in ps:
            if p in seen:
                raise DataError(f"'{p}' is in two correlated groups ({seen[p]} and {k}); merge them",
                                source=source, key=f"uncertainty.correlated[{k}].parameters")
            seen[p] = k
    if not params and default is None:
        raise DataError("the table gives no distribution: add e.g. Cm_alpha = { sigma_pct = 10 } or "
                        "default_sigma_pct = 10", source=source, key="uncertainty")
    return UncertaintySpec(parameters=tuple(params), groups=tuple(groups), default_sigma_pct=default, source=source)


def _read(path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except OSError as exc:
        raise DataError(f"cannot read the file: {exc.strerror or exc}", source=str(path)) from None
    except tomllib.TOMLDecodeError as exc:
        raise DataError(f"not valid TOML: {exc}", source=str(path)) from None


def read_uncertainty(path, *, units: str = "SI") -> UncertaintySpec:
    """The ``[uncertainty]`` table of a TOML file (a separate file or an aircraft file).

    ``units`` is the unit system of absolute values when the file says none (neither a top-level
    ``units`` nor ``uncertainty.units``): pass the aircraft's.
    """
    raw = _read(path)
    if "uncertainty" not in raw:
        raise DataError("no [uncertainty] table in the file", source=str(path), key="uncertainty")
    return parse_uncertainty(raw["uncertainty"], source=str(path), units=raw.get("units", units))


def aircraft_uncertainty(aircraft) -> UncertaintySpec | None:
    """The ``[uncertainty]`` table of an aircraft's own file, or None when it has none.

    The aircraft loader keeps the table as written in ``Aircraft.extra["uncertainty"]``
    (:func:`phugoid.io.aircraft_toml.parse_aircraft`); it is checked here, when asked for, in
    the file's unit system.
    """
    table = (getattr(aircraft, "extra", None) or {}).get("uncertainty")
    if table is None:
        return None
    return parse_uncertainty(table, source=aircraft.path or aircraft.name, units=aircraft.units)


def default_spec(sigma_pct: float, *, source: str = "--sigma-pct") -> UncertaintySpec:
    """A table giving every derivative a normal distribution of ``sigma_pct`` [%] (``--sigma-pct``)."""
    s = _number(sigma_pct, source=source, key="sigma_pct", nonneg=True)
    return UncertaintySpec(parameters=(), groups=(), default_sigma_pct=s, source=source)
