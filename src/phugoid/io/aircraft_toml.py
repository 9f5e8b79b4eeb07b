"""Read phugoid aircraft files (TOML), validate them and convert to SI.

The format is documented in ``docs/aircraft-format.md``; the key catalogue is
:mod:`phugoid.io.schema`.  Every error is a :class:`~phugoid.errors.DataError`
naming the file, the condition and the key.
"""
from __future__ import annotations

import math
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np

from phugoid import units as U
from phugoid.aircraft import Aircraft, FlightCondition, Geometry, MatrixData
from phugoid.core.atmosphere import atmosphere
from phugoid.errors import DataError, PhugoidError, UnknownAircraftError
from phugoid.io import schema as S
from phugoid.io.controls import parse_controls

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
    if text in builtin_names():
        p = builtin_path(text)
    elif not p.exists():
        raise UnknownAircraftError(
            f"no built-in aircraft or file named '{text}'; built-in aircraft: "
            f"{', '.join(builtin_names())} (or give a path to a .toml file)")
    if p.is_dir():
        raise UnknownAircraftError(f"'{text}' is a directory; expected an aircraft .toml file")
    try:
        raw = tomllib.loads(p.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise DataError(f"not valid TOML: {exc}", source=str(p)) from None
    except UnicodeDecodeError:
        raise DataError("not a text (UTF-8) file", source=str(p)) from None
    return parse_aircraft(raw, source=str(p))


# ---------------------------------------------------------------------------
def _check_keys(table: dict, allowed: dict, *, source, condition=None, where=""):
    for key in table:
        if key not in allowed:
            if key.endswith("_deg") and key[:-4] in allowed and allowed[key[:-4]][0] == "angle":
                continue
            if key.endswith("_per_deg") and key[:-8] in allowed:
                continue
            close = _close_match(key, allowed)
            hint = f"; did you mean '{close}'?" if close else ""
            raise DataError(f"unknown key{(' in [' + where + ']') if where else ''}{hint} "
                            f"(allowed: see docs/aircraft-format.md)", source=source,
                            condition=condition, key=key)


def _close_match(key, allowed):
    import difflib
    m = difflib.get_close_matches(key, list(allowed), n=1, cutoff=0.6)
    if not m:
        low = {k.lower(): k for k in allowed}
        if key.lower() in low:
            return low[key.lower()]
    return m[0] if m else None


def _number(value, *, source, condition, key, positive=False, nonzero=False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DataError(f"expected a number, got {value!r}", source=source, condition=condition, key=key)
    v = float(value)
    if not math.isfinite(v):
        raise DataError(f"expected a finite number, got {value!r}", source=source, condition=condition, key=key)
    if positive and v <= 0:
        raise DataError(f"expected a positive number, got {value!r}", source=source, condition=condition, key=key)
    if nonzero and v == 0:
        raise DataError("expected a non-zero number", source=source, condition=condition, key=key)
    return v


def _text(value, *, source, condition, key, choices=None) -> str:
    if not isinstance(value, str):
        raise DataError(f"expected a string, got {value!r}", source=source, condition=condition, key=key)
    if choices is not None and value not in choices:
        raise DataError(f"expected one of {', '.join(map(repr, choices))}, got {value!r}",
                        source=source, condition=condition, key=key)
    return value


def _table(value, *, source, condition=None, key):
    if not isinstance(value, dict):
        raise DataError("expected a table", source=source, condition=condition, key=key)
    return value


def _angle(tbl, key, *, source, condition, default=None):
    """Angle from ``key`` [rad] or ``key_deg`` [deg]; both given is an error."""
    has_r, has_d = key in tbl, f"{key}_deg" in tbl
    if has_r and has_d:
        raise DataError(f"give '{key}' [rad] or '{key}_deg' [deg], not both", source=source,
                        condition=condition, key=key)
    if has_d:
        return _number(tbl[f"{key}_deg"], source=source, condition=condition, key=f"{key}_deg") * U.DEG
    if has_r:
        return _number(tbl[key], source=source, condition=condition, key=key)
    return default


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
    if system not in U.UNIT_SYSTEMS:
        raise DataError(f"unknown unit system {system!r}; expected 'SI' or 'imperial'",
                        source=source, key="units")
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
    geometry = Geometry(**{"S": float("nan"), "c": float("nan"), "b": float("nan"), **geo})
    conds_raw = _table(raw["conditions"], source=source, key="conditions")
    if not conds_raw:
        raise DataError("no flight conditions; add a [conditions.NAME] table", source=source, key="conditions")
    conditions = []
    for cname, craw in conds_raw.items():
        craw = _table(craw, source=source, condition=cname, key=f"conditions.{cname}")
        conditions.append(_parse_condition(cname, craw, geometry, system, atmos, source))
    cls = raw.get("aircraft_class")
    if cls is not None:
        cls = _text(cls, source=source, condition=None, key="aircraft_class",
                    choices=("I", "II", "II-C", "II-L", "III", "IV"))
    cat = raw.get("category")
    if cat is not None:
        cat = _text(cat, source=source, condition=None, key="category", choices=("A", "B", "C"))
    controls = parse_controls(raw["controls"], system=system, source=source) if "controls" in raw else None
    return Aircraft(name=name, geometry=geometry, conditions=tuple(conditions),
                    title=str(raw.get("title", "")), source=str(raw["source"]),
                    notes=str(raw.get("notes", "")), units=system, path=source,
                    aircraft_class=cls, category=cat, atmosphere=atmos, controls=controls)


def _parse_condition(cname, craw, geometry, system, atmos, source) -> FlightCondition:
    kw = dict(source=source, condition=cname)
    _check_keys(craw, S.CONDITION, **kw)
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
        return U.to_si(_number(craw[key], key=key, **kw, **opt), dim, system)

    g = num("g", "accel", positive=True) or U.G0
    altitude = num("altitude", "length")
    rho = num("rho", "density", positive=True)
    V = num("V", "speed", positive=True)
    if "V_kt" in craw:
        if V is not None:
            raise DataError("give 'V' or 'V_kt', not both", key="V_kt", **kw)
        V = _number(craw["V_kt"], key="V_kt", positive=True, **kw) * U.KT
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
        V = mach * a
    if V is not None and mach is None and math.isfinite(a):
        mach = V / a
    if V is not None and mach is not None and math.isfinite(a):
        if abs(mach * a - V) > 0.02 * V:
            raise DataError(f"'V' ({V:.4g} m/s) and 'mach' ({mach}) disagree by more than 2 % at this "
                            f"altitude (a = {a:.4g} m/s); fix one of them", key="V", **kw)
    if V is None and qbar is not None and rho is not None:
        V = math.sqrt(2 * qbar / rho)
    if qbar is None and V is not None and rho is not None:
        qbar = 0.5 * rho * V ** 2
    elif qbar is not None and V is not None and rho is not None:
        q2 = 0.5 * rho * V ** 2
        if abs(q2 - qbar) > 0.02 * qbar:
            raise DataError(f"'qbar' disagrees with rho V^2/2 = {q2 / U.factor('pressure', system):.4g} "
                            f"by more than 2 %; check 'qbar', 'V' and 'altitude'", key="qbar", **kw)
    if rho is None and qbar is not None and V is not None:
        rho = 2 * qbar / V ** 2

    mass = num("mass", "mass", positive=True)
    weight = num("weight", "force", positive=True)
    if mass is not None and weight is not None:
        raise DataError("give 'weight' or 'mass', not both", key="weight", **kw)
    if weight is not None:
        mass = weight / g
    alpha0 = _angle(craw, "alpha", **kw)
    gamma0 = _angle(craw, "gamma", default=0.0, **kw)
    inertia_axes = _text(craw.get("inertia_axes", "body"), key="inertia_axes", choices=("body", "stability"), **kw)
    inert = {}
    for k in ("Ix", "Iy", "Iz", "Ixz"):
        v = num(k, "inertia", positive=(k != "Ixz"))
        inert[k] = v
    cat = craw.get("category")
    if cat is not None:
        cat = _text(cat, key="category", choices=("A", "B", "C"), **kw)
    base = dict(name=cname, form=form, title=str(craw.get("title", "")), source=str(craw.get("source", "")),
                category=cat,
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
        mats = _parse_matrices(_table(craw["matrix"], key="matrix", **kw), kw)
        return FlightCondition(**base, matrices=mats, axes_available=tuple(mats))

    # forms a and b need the flight condition in full
    for key, val in (("V' or 'mach", V), ("mass' or 'weight", mass)):
        if val is None:
            raise DataError("missing required key", key=key, **kw)
    if qbar is None:
        raise DataError("cannot derive dynamic pressure: give 'altitude' or 'qbar'", key="qbar", **kw)
    if alpha0 is None:
        raise DataError("missing required key (trim angle of attack)", key="alpha_deg", **kw)
    base["alpha0"] = alpha0

    if form == "nondimensional":
        derivs, axes = _parse_nondim(_table(craw["nondimensional"], key="nondimensional", **kw), kw, mach)
    else:
        derivs, axes = _parse_dim(_table(craw["dimensional"], key="dimensional", **kw), kw, system,
                                  mass, inert)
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
    daxes = derivs.pop("_axes")
    return FlightCondition(**base, coefficients=coeffs, derivatives=derivs, derivative_axes=daxes,
                           axes_available=tuple(a for a in ("longitudinal", "lateral") if a in axes))


def _parse_coefficients(craw, kw, form, axes, W, qbar, S_ref, gamma0):
    craw = _table(craw, key="coefficients", **kw)
    _check_keys(craw, S.COEFFICIENTS, where="coefficients", **kw)
    c = {k: _number(v, key=k, **kw) for k, v in craw.items()}
    if "CL" not in c:
        c["CL"] = W * math.cos(gamma0) / (qbar * S_ref)
    if form == "nondimensional" and "longitudinal" in axes and "CD" not in c:
        raise DataError("missing required key in [coefficients] (trim drag coefficient C_D1)", key="CD", **kw)
    c.setdefault("CD", float("nan"))
    if "CTx" not in c and math.isfinite(c["CD"]):
        c["CTx"] = c["CD"] + W * math.sin(gamma0) / (qbar * S_ref)
    c.setdefault("Cm", 0.0)
    c.setdefault("CmT", 0.0)
    return c


def _parse_nondim(t, kw, mach):
    allowed = {**S.NONDIM_OPTIONS, **S.NONDIM_LON, **S.NONDIM_LAT}
    _check_keys(t, allowed, where="nondimensional", **kw)
    udef = _text(t.get("u_derivative", "roskam"), key="u_derivative", choices=("roskam", "half", "mach"), **kw)
    rates = _text(t.get("rates", "c/2V"), key="rates", choices=("c/2V", "c/V"), **kw)
    d = {}
    for key, val in t.items():
        if key in S.NONDIM_OPTIONS:
            continue
        if key.endswith("_per_deg"):
            name, v = key[:-8], _number(val, key=key, **kw) / U.DEG
        else:
            name, v = key, _number(val, key=key, **kw)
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


def _parse_dim(t, kw, system, mass, inert):
    allowed = {**S.DIM_OPTIONS, **S.DIM_LON, **S.DIM_LAT}
    _check_keys(t, allowed, where="dimensional", **kw)
    daxes = _text(t.get("axes", "stability"), key="axes", choices=("stability", "body"), **kw)
    per = _text(t.get("per_unit", "absolute"), key="per_unit", choices=("absolute", "mass"), **kw)
    L, F = U.factor("length", system), U.factor("force", system)
    d = {}
    for key, val in t.items():
        if key in S.DIM_OPTIONS:
            continue
        (kind, per_what), _, _ = allowed[key]
        v = _number(val, key=key, **kw)
        if per == "absolute":
            f = F if kind == "force" else F * L
        else:
            f = L if kind == "force" else 1.0
        f /= {"velocity": L, "rate": 1.0, "accel": L, "control": 1.0}[per_what]
        v *= f
        if per == "mass":  # back to absolute, SI
            if kind == "force":
                v *= mass
            else:
                axis_I = {"L": "Ix", "M": "Iy", "N": "Iz"}[key[0]]
                if inert[axis_I] is None:
                    raise DataError(f"per_unit = 'mass' needs '{axis_I}' to scale {key}", key=axis_I, **kw)
                v *= inert[axis_I]
        d[key] = v
    axes = {}
    for ax, table in (("longitudinal", S.DIM_LON), ("lateral", S.DIM_LAT)):
        if any(k in d for k in table):
            axes[ax] = True
            for k, (_, req, _) in table.items():
                if req and k not in d:
                    raise DataError(f"missing required {ax} derivative in [dimensional]", key=k, **kw)
    d["_axes"] = daxes
    return d, axes


def _parse_matrices(t, kw):
    out = {}
    for ax, m in t.items():
        if ax not in ("longitudinal", "lateral"):
            raise DataError("expected [matrix.longitudinal] or [matrix.lateral]", key=f"matrix.{ax}", **kw)
        m = _table(m, key=f"matrix.{ax}", **kw)
        _check_keys(m, S.MATRIX, where=f"matrix.{ax}", **kw)
        for k in ("A", "states", "state_units"):
            if k not in m:
                raise DataError(f"missing required key in [matrix.{ax}]", key=k, **kw)
        n = len(m["states"])
        try:
            A = np.array(m["A"], dtype=float)
        except (TypeError, ValueError):
            raise DataError(f"expected a {n}x{n} array of numbers (one row and column per state)",
                            key="A", **kw) from None
        if A.shape != (n, n):
            raise DataError(f"expected a {n}x{n} array (one row and column per state), got shape {A.shape}",
                            key="A", **kw)
        if not np.all(np.isfinite(A)):
            raise DataError("expected finite numbers (no NaN or inf)", key="A", **kw)
        inputs = tuple(m.get("inputs", ()))
        if "B" in m:
            try:
                B = np.array(m["B"], dtype=float).reshape(n, -1) if m["B"] else np.zeros((n, 0))
            except (TypeError, ValueError):
                raise DataError(f"expected a {n}x{len(inputs)} array of numbers", key="B", **kw) from None
            if B.shape != (n, len(inputs)):
                raise DataError(f"expected a {n}x{len(inputs)} array (one column per input), got shape {B.shape}",
                                key="B", **kw)
            if not np.all(np.isfinite(B)):
                raise DataError("expected finite numbers (no NaN or inf)", key="B", **kw)
        else:
            if inputs:
                raise DataError("'inputs' given without 'B'", key="B", **kw)
            B = np.zeros((n, 0))
        allowed_states = S.LON_STATES if ax == "longitudinal" else S.LAT_STATES
        for s in m["states"]:
            if s not in allowed_states:
                raise DataError(f"unknown {ax} state {s!r}; expected one of {', '.join(allowed_states)}",
                                key="states", **kw)
        su = list(m["state_units"])
        if len(su) != n:
            raise DataError(f"expected {n} units, one per state", key="state_units", **kw)
        D = []
        for u in su:
            if u not in U.STATE_UNITS:
                raise DataError(f"unknown unit {u!r}; expected one of {', '.join(U.STATE_UNITS)}",
                                key="state_units", **kw)
            D.append(U.STATE_UNITS[u][0])
        iu = list(m.get("input_units", ["rad"] * len(inputs)))
        if len(iu) != len(inputs):
            raise DataError(f"expected {len(inputs)} input units", key="input_units", **kw)
        E = []
        for u in iu:
            if u not in ("rad", "deg", "-", "1"):
                raise DataError(f"unknown input unit {u!r}; expected rad, deg or -", key="input_units", **kw)
            E.append(U.STATE_UNITS[u][0])
        known_inputs = [n_ for n_, _ in S.CONTROLS.values()]
        for i in inputs:
            if i not in known_inputs:
                raise DataError(f"unknown input {i!r}; expected one of {', '.join(known_inputs)}",
                                key="inputs", **kw)
        D, E = np.array(D), np.array(E)
        A_si = (D[:, None] * A) / D[None, :]
        B_si = (D[:, None] * B) / E[None, :] if B.size else B
        out[ax] = MatrixData(A=A_si, B=B_si, states=tuple(m["states"]),
                             state_units=tuple(U.STATE_UNITS[u][1] for u in su), inputs=inputs,
                             input_units=tuple(U.STATE_UNITS[u][1] for u in iu))
    return out
