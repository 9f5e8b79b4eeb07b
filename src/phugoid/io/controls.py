"""Read the ``[controls]`` table of an aircraft file: hinge-moment data and aeroelastic ratios.

The aircraft loader calls :func:`parse_controls` on the ``[controls]`` table at load time;
:func:`parse_controls` validates it as strictly as the rest of the file
(unknown keys are errors with a suggestion; every error is a one-line
:class:`~phugoid.errors.DataError` naming the file and the key) and
converts it to SI.  The format is documented at the end of
``docs/aircraft-format.md``.
"""
from __future__ import annotations

import math

from phugoid import units as U
from phugoid.errors import DataError, one_line as _show
from phugoid.io.schema import MAX_NONDIM, close_match, short as _short
from phugoid.surfaces import PART_KEYS, RATIO_NAMES, AeroelasticData, Controls, ElasticRatios, HingeSurface

SURFACE_KEYS = {
    "title": "description",
    "source": "where the data come from",
    "notes": "assumptions, inferred values",
    "area": "area aft of the hinge line of the free surface [m^2 / ft^2]",
    "chord": "mean chord of that area [m / ft]; normalises the rate derivatives",
    "inertia": "mass moment of inertia about the hinge line [kg m^2 / slug ft^2]",
    "mach": "Mach numbers of the tabulated derivatives (increasing); omit for Mach-independent values",
    "free": "aileron only: `surface` (default, the aileron floats) or `tab` (the aileron follows its free tab)",
    "gearing": "aileron with free = `tab`: d(delta_a)/d(delta_t) [deg/deg]",
}
HINGE = {
    "elevator": ("Ch_delta", "Ch_deltadot", "Ch_alpha", "Ch_alphadot", "Ch_q", "Ch_qdot", "Ch_mach"),
    "rudder": ("Ch_delta", "Ch_deltadot", "Ch_beta", "Ch_betadot", "Ch_r", "Ch_rdot", "Ch_p", "Ch_pdot"),
    "aileron": ("Ch_delta", "Ch_deltadot", "Ch_beta", "Ch_betadot", "Ch_r", "Ch_rdot", "Ch_p", "Ch_pdot",
                "Ch_delta_a", "Ch_deltadot_a"),
}
REQUIRED = ("area", "chord", "inertia", "Ch_delta", "Ch_deltadot")
TOP_KEYS = ("title", "source", "notes", "elevator", "rudder", "aileron", "aeroelastic")
AERO_KEYS = ("source", "notes", "derivatives", "mach", "altitude", "ratios", "parts")


#: the largest ratio or gearing accepted (hinge-moment derivatives and parts: schema.MAX_NONDIM per rad)
MAX_RATIO = 100.0
#: physical ranges of the surface data [SI]
RANGES = {"area": (1e-6, 1e4, "area"), "chord": (1e-4, 1e2, "length"), "inertia": (1e-12, 1e7, "inertia")}


def _err(msg, source, key):
    return DataError(msg, source=source, key=_show(key))


def _check(table, allowed, *, source, where):
    for key in table:
        if key in allowed:
            continue
        base = key[:-8] if key.endswith("_per_deg") else None
        if base in allowed and base.startswith("Ch_") and base != "Ch_mach":
            continue
        if base in allowed:
            raise _err(f"'_per_deg' is not accepted on '{base}', which is not a derivative with respect to an "
                       "angle; give it as is", source, f"{where}.{key}")
        m = close_match(key, allowed)
        hint = f"; did you mean '{m}'?" if m else ""
        raise _err(f"unknown key in [{where}]{hint} (allowed: {', '.join(allowed)})", source, f"{where}.{key}")


def _table(v, source, key):
    if not isinstance(v, dict):
        raise _err("expected a table", source, key)
    return v


def _num(v, source, key, *, positive=False, limit=None):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise _err(f"expected a number, got {_short(v)}", source, key)
    try:
        x = float(v)
    except OverflowError:
        raise _err(f"expected a number within float range (|x| < 1.8e308), got {_short(v)}", source, key) from None
    if not math.isfinite(x):
        raise _err(f"expected a finite number, got {v!r}", source, key)
    if positive and x <= 0:
        raise _err(f"expected a positive number, got {v!r}", source, key)
    if limit is not None and abs(x) > limit:
        raise _err(f"expected a value between -{limit:g} and {limit:g}, got {x:.4g}", source, key)
    return x


def _si(v, dim, system, source, key):
    """A positive number converted to SI, within RANGES (named by the last part of ``key``)."""
    x = U.to_si(_num(v, source, key, positive=True), dim, system)
    lo, hi, _ = RANGES[key.rsplit(".", 1)[-1]]
    if not lo <= x <= hi:
        f, unit = U.factor(dim, system), U.label(dim, system)
        raise _err(f"expected a value between {lo / f:.4g} and {hi / f:.4g} {unit}, got {x / f:.4g} {unit}",
                   source, key)
    return x


def _numlist(v, source, key, *, n=None, increasing=False, limit=None):
    if not isinstance(v, list) or not v:
        raise _err(f"expected a non-empty list of numbers, got {_short(v)}", source, key)
    out = [_num(x, source, key, limit=limit) for x in v]
    if n is not None and len(out) != n:
        raise _err(f"expected {n} values (one per tabulated Mach number), got {len(out)}", source, key)
    if increasing and any(b <= a for a, b in zip(out, out[1:])):
        raise _err("expected increasing values", source, key)
    return out


def _text(v, source, key, choices=None):
    if not isinstance(v, str):
        raise _err(f"expected a string, got {_short(v)}", source, key)
    if choices and v not in choices:
        raise _err(f"expected one of {', '.join(map(repr, choices))}, got {_short(v)}", source, key)
    return v


def parse_surface(name, raw, *, system, source):
    """One ``[controls.<surface>]`` table as a :class:`phugoid.surfaces.HingeSurface` (SI)."""

    where = f"controls.{name}"
    raw = _table(raw, source, where)
    allowed = dict(SURFACE_KEYS)
    allowed.update({k: "hinge-moment derivative" for k in HINGE[name]})
    if name != "aileron":
        allowed.pop("free")
        allowed.pop("gearing")
    _check(raw, allowed, source=source, where=where)
    free = _text(raw.get("free", "surface"), source, f"{where}.free", ("surface", "tab"))
    if free == "tab" and "gearing" not in raw:
        raise _err("missing required key for free = 'tab' (aileron/tab gearing d(delta_a)/d(delta_t))",
                   source, f"{where}.gearing")
    if free != "tab":
        for k in ("gearing", "Ch_delta_a", "Ch_deltadot_a", "Ch_delta_a_per_deg", "Ch_deltadot_a_per_deg"):
            if k in raw:
                raise _err("only with free = 'tab' (an aileron driven by its tab)", source, f"{where}.{k}")
    gearing = _num(raw["gearing"], source, f"{where}.gearing", limit=MAX_RATIO) if "gearing" in raw else 1.0
    if gearing == 0:
        raise _err("expected a non-zero gearing", source, f"{where}.gearing")
    for k in REQUIRED:
        if k not in raw and f"{k}_per_deg" not in raw:
            raise _err(f"missing required key in [{where}]", source, f"{where}.{k}")
    mach = _numlist(raw["mach"], source, f"{where}.mach", increasing=True, limit=30.0) if "mach" in raw else []
    if any(m <= 0 for m in mach):
        raise _err("expected positive Mach numbers", source, f"{where}.mach")
    derivs = {}
    for key, val in raw.items():
        if not key.startswith("Ch_"):
            continue
        base, scale = (key[:-8], 1.0 / U.DEG) if key.endswith("_per_deg") else (key, 1.0)
        limit = MAX_NONDIM / scale
        if base in derivs:
            raise _err(f"'{base}' given twice (per rad and per deg)", source, f"{where}.{key}")
        if isinstance(val, list):
            if not mach:
                raise _err("a list of values needs the 'mach' list it is tabulated against", source,
                           f"{where}.{key}")
            vals = _numlist(val, source, f"{where}.{key}", n=len(mach), limit=limit)
        else:
            vals = [_num(val, source, f"{where}.{key}", limit=limit)]
        derivs[base] = [v * scale for v in vals]
    return HingeSurface(
        name=name,
        area=_si(raw["area"], "area", system, source, f"{where}.area"),
        chord=_si(raw["chord"], "length", system, source, f"{where}.chord"),
        inertia=_si(raw["inertia"], "inertia", system, source, f"{where}.inertia"),
        mach=tuple(mach), derivatives=derivs, free=free, gearing=gearing,
        source=_text(raw.get("source", ""), source, f"{where}.source"),
        notes=_text(raw.get("notes", ""), source, f"{where}.notes"))


def parse_aeroelastic(raw, *, system, source):
    """``[controls.aeroelastic]`` as a :class:`phugoid.surfaces.AeroelasticData` (altitudes in m)."""

    where = "controls.aeroelastic"
    raw = _table(raw, source, where)
    _check(raw, AERO_KEYS, source=source, where=where)
    for k in ("mach", "altitude", "ratios"):
        if k not in raw:
            raise _err(f"missing required key in [{where}]", source, f"{where}.{k}")
    state = _text(raw.get("derivatives", "rigid"), source, f"{where}.derivatives", ("rigid", "elastic"))
    mach = _numlist(raw["mach"], source, f"{where}.mach", increasing=True, limit=30.0)
    alt = [U.to_si(h, "length", system) for h in _numlist(raw["altitude"], source, f"{where}.altitude",
                                                         increasing=True, limit=1e6)]
    if any(b <= a for a, b in zip(alt, alt[1:])):  # (also after the conversion to m)
        raise _err("expected increasing values", source, f"{where}.altitude")
    rt = _table(raw["ratios"], source, f"{where}.ratios")
    _check(rt, RATIO_NAMES, source=source, where=f"{where}.ratios")
    rows = {}
    for name, val in rt.items():
        key = f"{where}.ratios.{name}"
        if not isinstance(val, list) or len(val) != len(alt) or not all(isinstance(r, list) for r in val):
            raise _err(f"expected {len(alt)} rows (one per altitude) of {len(mach)} ratios (one per Mach)",
                       source, key)
        rows[name] = [_numlist(r, source, key, n=len(mach), limit=MAX_RATIO) for r in val]
        if any(x <= 0 for r in rows[name] for x in r):
            raise _err("expected positive ratios", source, key)
    parts = {}
    for cname, ptab in _table(raw.get("parts", {}), source, f"{where}.parts").items():
        ptab = _table(ptab, source, f"{where}.parts.{cname}")
        _check(ptab, PART_KEYS, source=source, where=f"{where}.parts.{cname}")
        parts[cname] = {k: _num(v, source, f"{where}.parts.{cname}.{k}", limit=MAX_NONDIM) for k, v in ptab.items()}
    return AeroelasticData(ratios=ElasticRatios(mach=tuple(mach), altitude=tuple(alt), rows=rows),
                           parts=parts, state=state, source=_text(raw.get("source", ""), source, f"{where}.source"),
                           notes=_text(raw.get("notes", ""), source, f"{where}.notes"))


def parse_controls(raw, *, system: str, source: str = "<data>"):
    """Validate a raw ``[controls]`` table and convert it to a :class:`phugoid.surfaces.Controls`.

    Parameters
    ----------
    raw : dict
        The table as read from TOML.
    system : str
        The file's unit system, ``"SI"`` or ``"imperial"``.
    source : str
        File name for error messages.

    Raises
    ------
    DataError
        One line naming ``source`` and the key (``controls.elevator.Ch_alfa``).
    """
    raw = _table(raw, source, "controls")
    _check(raw, TOP_KEYS, source=source, where="controls")
    surfaces = {}
    for name in HINGE:
        if name in raw:
            surfaces[name] = parse_surface(name, raw[name], system=system, source=source)
    aero = parse_aeroelastic(raw["aeroelastic"], system=system, source=source) if "aeroelastic" in raw else None
    for k in ("title", "source", "notes"):
        _text(raw.get(k, ""), source, f"controls.{k}")
    return Controls(surfaces=surfaces, aeroelastic=aero, source=raw.get("source", ""), notes=raw.get("notes", ""))
