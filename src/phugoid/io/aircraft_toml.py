"""Read phugoid aircraft files (TOML), validate them and convert to SI.

The format is documented in ``docs/aircraft-format.md``; the key catalogue is
:mod:`phugoid.io.schema`.  Every error is a :class:`~phugoid.errors.DataError`
naming the file, the condition and the key.
"""
from __future__ import annotations

import dataclasses
import math
import re
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np

from phugoid import units as U
from phugoid.aircraft import Aircraft, FlightCondition, Geometry
from phugoid.core.atmosphere import atmosphere
from phugoid.errors import DataError, PhugoidError, UnknownAircraftError, one_line as _show
from phugoid.io import schema as S
from phugoid.io import derivative_tables as DT
from phugoid.io import schema_forms as F
from phugoid.io.schema import MAX_NONDIM, RANGES
from phugoid.io.schema import angle as _angle, check_keys as _check_keys, close_match as _close_match
from phugoid.io.schema import in_range as _in_range, number as _number, short as _short
from phugoid.io.schema import table as _table, text as _text
from phugoid.io.controls import parse_controls
from phugoid.io.report_table import parse_report_table

BUILTIN_PACKAGE = "phugoid.data.aircraft"


def builtin_names() -> list[str]:
    """Names of the built-in aircraft."""
    files = resources.files(BUILTIN_PACKAGE)
    return sorted(p.name[:-5] for p in files.iterdir() if p.name.endswith(".toml"))


def builtin_path(name: str) -> Path:
    return Path(str(resources.files(BUILTIN_PACKAGE).joinpath(f"{name}.toml")))


def load_aircraft(name_or_path) -> Aircraft:
    """Load a built-in aircraft by name, or an aircraft file by path.

    Parameters
    ----------
    name_or_path : str or Path
        ``"boeing747"``, ``"bizjet"``, ``"xv5a"`` ... or a path to a ``.toml`` file.

    Raises
    ------
    UnknownAircraftError
        Neither a built-in name nor an existing file.
    DataError
        The file is not valid (the message names file, condition and key).
    """
    text = str(name_or_path)
    p = Path(text)
    try:
        if text in builtin_names():
            p = builtin_path(text)
        elif not p.exists():
            raise UnknownAircraftError(
                f"no built-in aircraft or file named '{_show(text)}'; built-in aircraft: "
                f"{', '.join(builtin_names())} (or give a path to a .toml file)")
        if p.is_dir():
            raise UnknownAircraftError(f"'{_show(text)}' is a directory; expected an aircraft .toml file")
        data = p.read_text(encoding="utf-8-sig")  # (a byte-order mark, as some editors write, is fine)
    except UnicodeDecodeError:
        raise DataError("not a text (UTF-8) file; expected an aircraft .toml file", source=_show(p)) from None
    except (OSError, ValueError) as exc:  # name too long, permission denied, NUL in the name ...
        why = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise UnknownAircraftError(f"cannot read '{_show(text)}': {why}") from None
    return parse_aircraft(_parse_toml(data, source=_show(p)), source=_show(p))


def _parse_toml(data: str, *, source: str) -> dict:
    """``tomllib.loads(data)``; every failure is a one-line DataError naming the file and line."""
    try:
        return tomllib.loads(data)
    except tomllib.TOMLDecodeError as exc:
        raise DataError(f"not valid TOML: {_show(exc)}", source=source) from None
    except (RecursionError, ValueError) as exc:  # nested beyond the parser's depth; an int of > 4300 digits
        deep = isinstance(exc, RecursionError)
        m = re.search(r"(?:[\[{][^\[\]{}\n]*){100}" if deep else r"\d{4300,}", data)
        header, key, line = _statement_at(data, m.start() if m else 0)
        what = ("is nested too deeply (arrays or inline tables); expected a number, text, list or table" if deep
                else "is an integer with too many digits; expected a number within float range (|x| < 1.8e308)")
        where = (f"the value of '{key}'" if key else "a value") + (f" in [{header}]" if header else "")
        raise DataError(f"not valid TOML: {where} (line {line}) {what}", source=source,
                        condition=_condition_of(header), key=key) from None


def _statement_at(data: str, pos: int):
    """``(table header, key, line)`` of the statement that position ``pos`` of a TOML text is in."""
    head = data[:pos]
    headers = list(re.finditer(r"(?m)^[ \t]*\[\[?[ \t]*([^\]\[,=#\n]+?)[ \t]*\]\]?[ \t]*(?:#.*)?$", head))
    keys = list(re.finditer(r"(?m)^[ \t]*(\"[^\"\n]*\"|'[^'\n]*'|[A-Za-z0-9_.-]+)[ \t]*=", head))
    after = headers[-1].end() if headers else -1
    header = _show(headers[-1].group(1)) if headers else None
    key = _show(keys[-1].group(1).strip("\"'")) if keys and keys[-1].start() > after else None
    return header, key, head.count("\n") + 1


def _condition_of(header):
    parts = [p.strip().strip("\"'") for p in (header or "").split(".")]
    return parts[1] if len(parts) > 1 and parts[0] == "conditions" else None


def _assumed(value, *, source, condition=None) -> dict:
    """An ``assumed`` table: mode name -> what its numbers rest on that the source does not give."""
    if value is None:
        return {}
    out = {}
    for mode, text in _table(value, source=source, condition=condition, key="assumed").items():
        key = f"assumed.{_show(mode)}"
        if mode not in S.ASSUMED_MODES:
            close = _close_match(mode, S.ASSUMED_MODES)
            hint = f"; did you mean '{close}'?" if close else ""
            raise DataError(f"unknown mode{hint} (expected one of {', '.join(S.ASSUMED_MODES)})",
                            source=source, condition=condition, key=key)
        text = " ".join(_text(text, source=source, condition=condition, key=key).split())
        if not text:
            raise DataError("expected a text saying what is assumed", source=source,
                            condition=condition, key=key)
        out[mode] = text
    return out


def parse_aircraft(raw: dict, *, source: str = "<data>") -> Aircraft:
    """Validate a parsed aircraft document and convert it to an :class:`Aircraft`."""
    _check_keys(raw, S.TOP, source=source)
    for key, (_, required, _) in S.TOP.items():
        if required and key not in raw and key != "geometry":
            raise DataError("missing required key", source=source, key=key)
    if not isinstance(raw.get("conditions"), dict):
        raise DataError("expected a table of named conditions, [conditions.NAME]", source=source, key="conditions")
    name = _text(raw["name"], source=source, condition=None, key="name")
    system = raw["units"]
    if not isinstance(system, str) or system not in U.UNIT_SYSTEMS:
        raise DataError(f"unknown unit system {_short(system)}; expected 'SI' or 'imperial'",
                        source=source, key="units")
    for key in ("title", "source", "notes"):
        if key in raw:
            _text(raw[key], source=source, condition=None, key=key)
    atmos = _text(raw.get("atmosphere", "us1976"), source=source, condition=None, key="atmosphere",
                  choices=("us1976", "ardc1959"))
    geo_raw = _table(raw.get("geometry", {}), source=source, key="geometry")
    all_matrix = all(isinstance(c, dict) and "matrix" in c and "nondimensional" not in c
                     and "dimensional" not in c for c in raw["conditions"].values()) \
        if isinstance(raw["conditions"], dict) else False
    _check_keys(geo_raw, S.GEOMETRY, source=source, where="geometry")
    geo = {}
    for key, (dim, required, _) in S.GEOMETRY.items():
        if key not in geo_raw:
            if required and not all_matrix:
                raise DataError("missing required key in [geometry]", source=source, key=key)
            continue
        v = _number(geo_raw[key], source=source, condition=None, key=key, positive=(dim != "none"))
        geo[key] = U.to_si(v, dim, system)
        if key in RANGES:
            _in_range(geo[key], key, system=system, source=source)
    geometry = Geometry(**{"S": float("nan"), "c": float("nan"), "b": float("nan"), **geo})
    conds_raw = _table(raw["conditions"], source=source, key="conditions")
    if not conds_raw:
        raise DataError("no flight conditions; add a [conditions.NAME] table", source=source, key="conditions")
    assumed = _assumed(raw.get("assumed"), source=source)
    conditions = []
    for cname, craw in conds_raw.items():
        if not cname.strip() or _show(cname) != cname:
            raise DataError("expected a condition name on one line, not empty", source=source,
                            key=f"conditions.{_show(cname)}")
        craw = _table(craw, source=source, condition=cname, key=f"conditions.{cname}")
        cond = _parse_condition(cname, craw, geometry, system, atmos, source)
        conditions.append(dataclasses.replace(cond, assumed={**assumed, **cond.assumed})
                          if assumed else cond)
    cls = raw.get("aircraft_class")
    if cls is not None:
        cls = _text(cls, source=source, condition=None, key="aircraft_class",
                    choices=("I", "II", "II-C", "II-L", "III", "IV"))
    cat = raw.get("category")
    if cat is not None:
        cat = _text(cat, source=source, condition=None, key="category", choices=("A", "B", "C"))
    controls = parse_controls(raw["controls"], system=system, source=source) if "controls" in raw else None
    report = parse_report_table(raw["report"], source=source) if "report" in raw else {}
    extra = {"report": report} if report else {}
    if "uncertainty" in raw:        # kept as written; phugoid.io.uncertainty_toml reads it when asked
        extra["uncertainty"] = raw["uncertainty"]
    return Aircraft(name=name, geometry=geometry, conditions=tuple(conditions),
                    title=str(raw.get("title", "")), source=str(raw["source"]),
                    notes=str(raw.get("notes", "")), units=system, path=source,
                    aircraft_class=cls, category=cat, atmosphere=atmos, controls=controls,
                    extra=extra)


def _parse_condition(cname, craw, geometry, system, atmos, source) -> FlightCondition:
    kw = dict(source=source, condition=_show(cname))
    why_alpha = _why_alpha(craw)
    needs = (("V", "V_kt", "mach"), ("mass", "weight")) + ((("alpha", "alpha_deg"),) if why_alpha else ()) \
        if "nondimensional" in craw or "dimensional" in craw else ()
    _check_keys(craw, S.CONDITION, needs=needs, **kw)
    for key in ("title", "source", "notes"):
        if key in craw:
            _text(craw[key], key=key, **kw)
    forms = [f for f in ("nondimensional", "dimensional", "matrix") if f in craw]
    if not forms:
        raise DataError("no derivatives: give a [nondimensional], [dimensional] or [matrix] table",
                        key="nondimensional", **kw)
    if len(forms) > 1:
        raise DataError(f"give one derivative form per condition, got {', '.join(forms)}", key=forms[1], **kw)
    form = forms[0]

    def num(key, dim, **opt):
        if key not in craw:
            return None
        v = U.to_si(_number(craw[key], key=key, **kw, **opt), dim, system)
        if not math.isfinite(v):
            raise DataError(f"expected a number within float range in SI units, got {craw[key]!r} {system}",
                            key=key, **kw)
        return _in_range(v, key, system=system, **kw) if key in RANGES else v

    g = num("g", "accel", positive=True) or U.G0
    altitude = num("altitude", "length")
    rho = num("rho", "density", positive=True)
    V = num("V", "speed", positive=True)
    if "V_kt" in craw:
        if V is not None:
            raise DataError("give 'V' or 'V_kt', not both", key="V_kt", **kw)
        V = _in_range(_number(craw["V_kt"], key="V_kt", positive=True, **kw) * U.KT, "V", system=system,
                      key="V_kt", why=" (from 'V_kt')", **kw)
    mach = num("mach", "none", positive=True)
    qbar = num("qbar", "pressure", positive=True)
    a = float("nan")
    if altitude is not None:
        try:
            st = atmosphere(altitude, model=atmos)
        except PhugoidError as exc:
            raise DataError(str(exc), key="altitude", **kw) from None
        a = float(np.asarray(st.a).reshape(-1)[0])
        if rho is None:
            rho = float(np.asarray(st.rho).reshape(-1)[0])
    if V is None and mach is not None:
        if altitude is None:
            raise DataError("'mach' needs 'altitude' (or give 'V')", key="mach", **kw)
        V = _in_range(mach * a, "V", system=system, key="mach",
                      why=f" (from 'mach' and the speed of sound at this altitude, a = {a:.4g} m/s)", **kw)
    if V is not None and mach is None and math.isfinite(a):
        mach = V / a
    if V is not None and mach is not None and math.isfinite(a):
        if abs(mach * a - V) > 0.02 * V:
            raise DataError(f"'V' ({V:.4g} m/s) and 'mach' ({mach}) disagree by more than 2 % at this "
                            f"altitude (a = {a:.4g} m/s); fix one of them", key="V", **kw)
    if V is None and qbar is not None and rho is not None:
        V = _in_range(math.sqrt(2 * qbar / rho), "V", system=system, key="qbar",
                      why=" (from 'qbar' and the density: V = sqrt(2 qbar/rho))", **kw)
    if qbar is None and V is not None and rho is not None:
        qbar = 0.5 * rho * V ** 2
    elif qbar is not None and V is not None and rho is not None:
        q2 = 0.5 * rho * V ** 2
        if abs(q2 - qbar) > 0.02 * qbar:
            raise DataError(f"'qbar' disagrees with rho V^2/2 = {q2 / U.factor('pressure', system):.4g} "
                            f"by more than 2 %; check 'qbar', 'V' and 'altitude'", key="qbar", **kw)
    if rho is None and qbar is not None and V is not None:
        rho = _in_range(2 * qbar / V ** 2, "rho", system=system, key="qbar",
                        why=" (from 'qbar' and 'V': rho = 2 qbar/V^2)", **kw)

    mass = num("mass", "mass", positive=True)
    weight = num("weight", "force", positive=True)
    if mass is not None and weight is not None:
        raise DataError("give 'weight' or 'mass', not both", key="weight", **kw)
    if weight is not None:
        mass = _in_range(weight / g, "mass", system=system, key="weight", why=" (from 'weight'/g)", **kw)
    alpha0 = _angle(craw, "alpha", **kw)
    gamma0 = _angle(craw, "gamma", default=0.0, **kw)
    inertia_axes = _text(craw.get("inertia_axes", "body"), key="inertia_axes", choices=("body", "stability"), **kw)
    inert = {}
    for k in ("Ix", "Iy", "Iz", "Ixz"):
        v = num(k, "inertia", positive=(k != "Ixz"))
        inert[k] = v
    if None not in (inert["Ix"], inert["Iz"], inert["Ixz"]):
        most = math.sqrt(inert["Ix"] * inert["Iz"])
        if not abs(inert["Ixz"]) < most:
            f, unit = U.factor("inertia", system), U.label("inertia", system)
            raise DataError(f"expected |Ixz| < sqrt(Ix Iz) = {most / f:.4g} {unit} (the inertia matrix must be "
                            f"positive definite: Ixz^2 < Ix Iz), got {inert['Ixz'] / f:.4g} {unit}",
                            key="Ixz", **kw)
    cat = craw.get("category")
    if cat is not None:
        cat = _text(cat, key="category", choices=("A", "B", "C"), **kw)
    base = dict(name=cname, form=form, title=str(craw.get("title", "")), source=str(craw.get("source", "")),
                category=cat, assumed=_assumed(craw.get("assumed"), **kw),
                notes=str(craw.get("notes", "")), g=g, inertia_axes=inertia_axes)
    for k, v in (("altitude", altitude), ("V", V), ("mach", mach), ("qbar", qbar), ("rho", rho),
                 ("mass", mass)):
        if v is not None:
            base[k] = v
    base["a"] = a
    for k, v in inert.items():
        if v is not None:
            base[k] = v
    if gamma0 is not None:
        base["gamma0"] = gamma0

    if form == "matrix":
        if alpha0 is not None:
            base["alpha0"] = alpha0
        mats = DT.parse_matrices(_table(craw["matrix"], key="matrix", **kw), kw, system=system, alpha0=alpha0,
                                 gamma0=gamma0 or 0.0)
        if not mats:
            raise DataError("no matrices: expected [matrix.longitudinal] or [matrix.lateral]", key="matrix", **kw)
        return FlightCondition(**base, matrices=mats, axes_available=tuple(mats))

    # forms a and b need the flight condition in full
    for key, val in (("V' or 'mach", V), ("mass' or 'weight", mass)):
        if val is None:
            raise DataError("missing required key", key=key, **kw)
    if qbar is None:
        raise DataError("cannot derive dynamic pressure: give 'altitude' or 'qbar'", key="qbar", **kw)
    if alpha0 is None and why_alpha:
        raise DataError(f"missing required key: the trim angle of attack is needed {why_alpha}; give 'alpha_deg' "
                        "(or 'alpha')", key="alpha_deg", **kw)
    base["alpha0"] = 0.0 if alpha0 is None else alpha0   # without it, body axes = stability axes

    t = _table(craw[form], key=form, **kw)
    if form == "nondimensional" and DT.is_cook(t):
        _check_keys(t, {**S.NONDIM_OPTIONS, **S.NONDIM_LON, **S.NONDIM_LAT, **F.NONDIM_AXES, **DT.COOK_KEYS},
                    where="nondimensional", groups=(F.COOK_LON, F.COOK_LAT), **kw)
        derivs, axes, daxes = DT.parse_cook(t, kw, rho=rho, V=V, S_ref=geometry.S, c=geometry.c, b=geometry.b)
        form = base["form"] = "dimensional"     # Cook's derivatives are loaded as dimensional ones
    elif form == "nondimensional":
        derivs, axes = _parse_nondim(t, kw, mach)
        daxes = derivs.pop("_axes")
    else:
        derivs, axes, daxes = DT.parse_dim(t, kw, system, mass, inert, V=V, inertia_axes=inertia_axes,
                                           alpha0=base["alpha0"])
    if not axes:
        raise DataError(f"no derivatives in [{form}]: expected the longitudinal or the lateral ones "
                        "(see docs/aircraft-format.md)", key=form, **kw)
    need = {"longitudinal": ("Iy",), "lateral": ("Ix", "Iz")}
    for ax in axes:
        for k in need[ax]:
            if inert[k] is None:
                raise DataError(f"missing required key for {ax} dynamics", key=k, **kw)
    if "lateral" in axes and inert["Ixz"] is None:
        raise DataError("missing required key for lateral dynamics (give 0 if the product of inertia is zero)",
                        key="Ixz", **kw)
    base.setdefault("Ixz", 0.0)

    coeffs = _parse_coefficients(craw.get("coefficients", {}), kw, form, axes, mass * g, qbar,
                                 geometry.S, gamma0 or 0.0)
    return FlightCondition(**base, coefficients=coeffs, derivatives=derivs, derivative_axes=daxes,
                           axes_available=tuple(a for a in ("longitudinal", "lateral") if a in axes))


def _why_alpha(craw) -> str:
    """Why a condition of form a or b needs its trim angle of attack ("" when it does not)."""
    if craw.get("inertia_axes", "body") != "stability":
        return ("to turn the body-axis inertias (inertia_axes = 'body', the default) into stability axes "
                "(or say inertia_axes = 'stability')")
    tables = [craw.get(f) for f in ("nondimensional", "dimensional")]
    if any(isinstance(t, dict) and t.get("axes") == "body" for t in tables):
        return "to turn the body-axis derivatives (axes = 'body') into stability axes"
    return ""


def _parse_coefficients(craw, kw, form, axes, W, qbar, S_ref, gamma0):
    craw = _table(craw, key="coefficients", **kw)
    _check_keys(craw, S.COEFFICIENTS, where="coefficients", **kw)
    c = {k: _number(v, key=k, limit=MAX_NONDIM, **kw) for k, v in craw.items()}

    def derived(key, value, formula):
        if math.isfinite(value) and abs(value) <= MAX_NONDIM:
            return value
        raise DataError(f"the default {key} = {formula} = {value:.4g} is not between -{MAX_NONDIM:g} and "
                        f"{MAX_NONDIM:g}: check 'V' (or 'mach'), 'qbar', 'mass' (or 'weight') and 'S', "
                        f"or give '{key}'", key=key, **kw)

    if "CL" not in c:
        c["CL"] = derived("CL", W * math.cos(gamma0) / (qbar * S_ref), "W cos(gamma)/(qbar S)")
    if form == "nondimensional" and "longitudinal" in axes and "CD" not in c:
        raise DataError("missing required key in [coefficients] (trim drag coefficient C_D1)", key="CD", **kw)
    c.setdefault("CD", float("nan"))
    if "CTx" not in c and math.isfinite(c["CD"]):
        c["CTx"] = derived("CTx", c["CD"] + W * math.sin(gamma0) / (qbar * S_ref), "CD + W sin(gamma)/(qbar S)")
    c.setdefault("Cm", 0.0)
    c.setdefault("CmT", 0.0)
    return c


def _parse_nondim(t, kw, mach):
    allowed = {**S.NONDIM_OPTIONS, **S.NONDIM_LON, **S.NONDIM_LAT}
    if "axes" in t:
        raise DataError("unknown key in [nondimensional] with Roskam's C-derivatives, which are stability-axis: "
                        "'axes' goes with Cook's nondimensional derivatives (Xu, Zw, Mq ...; see "
                        "docs/aircraft-format.md)", key="axes", **kw)
    _check_keys(t, allowed, where="nondimensional", per_deg=S.per_deg_allowed, groups=(S.NONDIM_LON, S.NONDIM_LAT),
                **kw)
    udef = _text(t.get("u_derivative", "roskam"), key="u_derivative", choices=("roskam", "half", "mach"), **kw)
    rates = _text(t.get("rates", "c/2V"), key="rates", choices=("c/2V", "c/V"), **kw)
    d = {}
    for key, val in t.items():
        if key in S.NONDIM_OPTIONS:
            continue
        if key.endswith("_per_deg"):
            name, v = key[:-8], _number(val, key=key, limit=MAX_NONDIM * U.DEG, **kw) / U.DEG
        else:
            name, v = key, _number(val, key=key, limit=MAX_NONDIM, **kw)
        if name in d:
            raise DataError(f"'{name}' given twice (per rad and per deg)", key=key, **kw)
        d[name] = v
    axes = {}
    for ax, table in (("longitudinal", S.NONDIM_LON), ("lateral", S.NONDIM_LAT)):
        if any(k in d for k in table):
            axes[ax] = True
            for k, (_, req, _) in table.items():
                if req and k not in d:
                    raise DataError(f"missing required {ax} derivative in [nondimensional]", key=k, **kw)
    # normalise to Roskam's definitions: U1 dC/du and rates per (c/2V)
    for k in list(d):
        if k.endswith("_u"):
            if udef == "half":
                d[k] *= 2.0
            elif udef == "mach":
                if mach is None:
                    raise DataError("u_derivative = 'mach' needs the Mach number", key="u_derivative", **kw)
                d[k] *= mach
        if rates == "c/V" and k.split("_")[-1] in ("q", "alphadot", "p", "r"):
            d[k] *= 2.0
    d["_axes"] = "stability"
    return d, axes
