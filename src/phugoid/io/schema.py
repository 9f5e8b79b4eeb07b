"""The catalogue of keys in a phugoid aircraft file.

One table drives validation (unknown keys are errors), unit conversion and the
glossary in ``docs/aircraft-format.md`` (``tests/test_docs.py`` checks that the
glossary lists every key).  Each entry: key -> (dimension, required, description).
``dimension`` is a :mod:`phugoid.units` dimension; ``"angle"`` keys end in
``_deg`` (degrees) or are radians; ``"text"`` keys are strings.

The end of the module holds the checks of single values against the catalogue
(numbers, texts, ranges, state units, matrices) that the readers in
:mod:`phugoid.io.aircraft_toml` and :mod:`phugoid.io.controls` share; each
failure is a one-line :class:`~phugoid.errors.DataError` naming the key.
"""
from __future__ import annotations

import difflib
import math
import reprlib

import numpy as np

from phugoid import units as U
from phugoid.errors import DataError, one_line as show

# Top level -----------------------------------------------------------------
TOP = {
    "name": ("text", True, "short identifier, used on the command line (e.g. `boeing747`)"),
    "title": ("text", False, "full name of the aircraft"),
    "units": ("text", True, "unit system of every dimensional number in the file: `SI` (m, kg, N, Pa) or `imperial` (ft, slug, lbf, lbf/ft^2)"),
    "source": ("text", True, "book or report, table and page the data comes from"),
    "notes": ("text", False, "assumptions, inferred inputs, known typos in the source"),
    "aircraft_class": ("text", False, "MIL-F-8785C class: I, II-C, II-L, III or IV"),
    "category": ("text", False, "default MIL-F-8785C flight-phase category: A, B or C"),
    "atmosphere": ("text", False, "standard atmosphere for speed/density from altitude: `us1976` (default) or `ardc1959`"),
    "geometry": ("table", True, "reference geometry (may be omitted when every condition gives its matrix directly, form c)"),
    "conditions": ("table", True, "named flight conditions"),
    "controls": ("table", False, "control-surface data (hinge moments, aeroelastic ratios)"),
    "report": ("table", False, "what `phugoid report` flies in its time responses: `maneuvers` or `input` (see [report]); default: inputs sized to the aircraft (the built-in 747: its study's manoeuvres)"),
    "assumed": ("table", False, "modes whose numbers rest on data the source does not give, in every condition: `MODE = \"what is assumed\"`, MODE one of short_period, phugoid, dutch_roll, roll_mode, spiral; their flying-qualities verdicts are marked as estimates"),
    "uncertainty": ("table", False, "distributions of the derivatives, mass, inertias and c.g. for `phugoid uncertainty` (Monte Carlo; see docs/uncertainty.md); read by phugoid.io.uncertainty_toml, ignored by the rest of the loader"),
}

#: The ``[report]`` table: the elevator inputs of the report's time responses.
REPORT = {
    "maneuvers": ("list", False, "Boeing 747 study manoeuvres to fly, e.g. `[\"b747-study-1\", \"b747-study-3\"]` (names `b747-study-1` ... `b747-study-5`)"),
    "input": ("table", False, "one elevator input instead, e.g. `{shape = \"doublet\", amplitude_deg = 2, width = 1, t_end = 120}`; keys it leaves out are sized to the aircraft"),
}
#: Keys of ``[report] input`` (times in seconds, the amplitude in degrees, in either unit system).
REPORT_INPUT = {
    "shape": ("text", True, "`doublet`, `step`, `pulse` or `3211`"),
    "amplitude_deg": ("none", False, "amplitude [deg], the sign of the first half (positive: trailing edge down); default: sized for about 0.2 g peak n_z, nose up first"),
    "width": ("none", False, "half-width of a doublet, width of a pulse, unit of a 3211 [s]; default about 1/omega_sp"),
    "t_end": ("none", False, "run length [s], 2 to 3600; default about 1.5 phugoid periods within 60-600 s"),
}

GEOMETRY = {
    "S": ("area", True, "wing reference area"),
    "c": ("length", True, "mean aerodynamic chord (reference chord for C_m and pitch rates)"),
    "b": ("length", True, "wing span (reference length for C_l, C_n and roll/yaw rates)"),
    "xcg": ("none", False, "c.g. position as a fraction of the MAC"),
}

# Flight condition ------------------------------------------------------------
CONDITION = {
    "title": ("text", False, "description of the condition"),
    "category": ("text", False, "MIL-F-8785C flight-phase category of this condition (A, B or C), overriding the aircraft's"),
    "source": ("text", False, "where this condition's numbers come from (table, page)"),
    "notes": ("text", False, "assumptions for this condition"),
    "altitude": ("length", False, "geometric pressure altitude; needed unless `qbar` and `V` (or `rho`) are given"),
    "mach": ("none", False, "Mach number; `V` is derived from it and the atmosphere when absent"),
    "V": ("speed", False, "true airspeed; derived from `mach` when absent"),
    "V_kt": ("none", False, "true airspeed in knots (alternative to `V`)"),
    "qbar": ("pressure", False, "dynamic pressure as printed by the source; derived as rho V^2/2 when absent (checked within 2 % when both are known)"),
    "rho": ("density", False, "air density, overriding the atmosphere model"),
    "alpha": ("angle", False, "trim angle of attack of the body x axis [rad] (or `alpha_deg`)"),
    "gamma": ("angle", False, "trim flight-path angle [rad] (or `gamma_deg`); default 0"),
    "weight": ("force", False, "weight W; mass = W/g (give `weight` or `mass`)"),
    "mass": ("mass", False, "mass (give `weight` or `mass`)"),
    "g": ("accel", False, "gravitational acceleration the source used (default 9.80665 m/s^2 = 32.174 ft/s^2)"),
    "inertia_axes": ("text", False, "axes the inertias are given in: `body` (default) or `stability`; body inertias are rotated through alpha"),
    "Ix": ("inertia", False, "roll moment of inertia I_xx"),
    "Iy": ("inertia", False, "pitch moment of inertia I_yy"),
    "Iz": ("inertia", False, "yaw moment of inertia I_zz"),
    "Ixz": ("inertia", False, "product of inertia I_xz = integral of x z dm (positive when the principal axis is nose-down of x)"),
    "coefficients": ("table", False, "steady-state (trim) coefficients"),
    "nondimensional": ("table", False, "form a: nondimensional stability-axis derivatives"),
    "dimensional": ("table", False, "form b: dimensional derivatives"),
    "matrix": ("table", False, "form c: state matrices given directly"),
    "assumed": ("table", False, "as the top-level `assumed`, for this condition (adds to and overrides the aircraft's)"),
}

#: Mode names an ``assumed`` table may hold (those graded by ``phugoid.qualities``).
ASSUMED_MODES = ("short_period", "phugoid", "dutch_roll", "roll_mode", "spiral")

COEFFICIENTS = {
    "CL": ("none", False, "trim lift coefficient C_L1; default W cos(gamma)/(qbar S)"),
    "CD": ("none", False, "trim drag coefficient C_D1 (required for form a longitudinal)"),
    "CTx": ("none", False, "trim thrust coefficient along stability x, C_Tx1; default C_D1 + W sin(gamma)/(qbar S)"),
    "Cm": ("none", False, "trim pitching-moment coefficient C_m1 (default 0)"),
    "CmT": ("none", False, "trim thrust pitching-moment coefficient C_mT1 (default 0)"),
}

# Form a ---------------------------------------------------------------------
_N = "none"
NONDIM_OPTIONS = {
    "u_derivative": ("text", False, "definition of the u-derivatives C_X_u: `roskam` (default, U1 dC/du), `half` ((U0/2) dC/du, the XV-5A report) or `mach` (dC/dM)"),
    "rates": ("text", False, "rate normalisation: `c/2V` (default: q c/2V, alphadot c/2V, p b/2V, r b/2V) or `c/V`"),
}
NONDIM_LON = {
    "CL0": (_N, False, "lift coefficient at zero alpha (reference for the nonlinear build-up)"),
    "CD0": (_N, False, "drag coefficient at zero alpha"),
    "Cm0": (_N, False, "pitching moment coefficient at zero alpha"),
    "CL_u": (_N, True, "lift due to speed (see `u_derivative`)"),
    "CD_u": (_N, True, "drag due to speed"),
    "Cm_u": (_N, True, "pitching moment due to speed"),
    "CTx_u": (_N, True, "thrust along x due to speed; -2 C_Tx1 for constant thrust, -3 C_Tx1 for constant power (roskam definition)"),
    "CmT_u": (_N, False, "thrust pitching moment due to speed"),
    "CL_alpha": (_N, True, "lift-curve slope [1/rad]"),
    "CD_alpha": (_N, True, "drag due to alpha [1/rad]"),
    "Cm_alpha": (_N, True, "pitch stiffness [1/rad]"),
    "CmT_alpha": (_N, False, "thrust pitching moment due to alpha [1/rad]"),
    "CL_alphadot": (_N, True, "lift due to alpha_dot c/2V"),
    "Cm_alphadot": (_N, True, "pitching moment due to alpha_dot c/2V"),
    "CL_q": (_N, True, "lift due to pitch rate q c/2V"),
    "Cm_q": (_N, True, "pitch damping, per q c/2V"),
    "CD_q": (_N, False, "drag due to pitch rate (usually 0)"),
    "CD_alphadot": (_N, False, "drag due to alpha_dot c/2V (usually 0; gives X_wdot)"),
}
NONDIM_LAT = {
    "CY_beta": (_N, True, "side force due to sideslip [1/rad]"),
    "Cl_beta": (_N, True, "dihedral effect, rolling moment due to sideslip [1/rad]"),
    "Cn_beta": (_N, True, "weathercock stability [1/rad]"),
    "CY_p": (_N, False, "side force due to roll rate p b/2V"),
    "Cl_p": (_N, True, "roll damping, per p b/2V"),
    "Cn_p": (_N, True, "yawing moment due to roll rate"),
    "CY_r": (_N, False, "side force due to yaw rate r b/2V"),
    "Cl_r": (_N, True, "rolling moment due to yaw rate"),
    "Cn_r": (_N, True, "yaw damping, per r b/2V"),
}
# control suffix -> input name, axis
CONTROLS = {
    "de": ("elevator", "longitudinal"),
    "ih": ("stabilizer", "longitudinal"),
    "df": ("flap", "longitudinal"),
    "dT": ("throttle", "longitudinal"),
    "da": ("aileron", "lateral"),
    "dr": ("rudder", "lateral"),
}
for _s, (_name, _ax) in CONTROLS.items():
    if _ax == "longitudinal":
        for _c in ("CL", "CD", "Cm", "CTx"):
            NONDIM_LON[f"{_c}_{_s}"] = (_N, False, f"{_c} due to {_name} deflection [1/rad; throttle per unit]")
    else:
        for _c in ("CY", "Cl", "Cn"):
            NONDIM_LAT[f"{_c}_{_s}"] = (_N, False, f"{_c} due to {_name} deflection [1/rad]")

#: what a form-a derivative may be taken with respect to and then be written ``KEY_per_deg``
#: (per degree): an angle (alpha, beta, a surface deflection) or a nondimensional rate (q c/2V ...,
#: an angle too).  Not the speed (``_u``), the throttle (``_dT``) or the zero-alpha ``CL0``, ``CD0``, ``Cm0``.
ANGLE_VARIABLES = ("alpha", "alphadot", "beta", "q", "p", "r", *(s for s, (n, _) in CONTROLS.items() if n != "throttle"))


def per_deg_allowed(key: str) -> bool:
    """True when the form-a derivative ``key`` is per angle, so that ``KEY_per_deg`` is accepted."""
    return (key in NONDIM_LON or key in NONDIM_LAT) and "_" in key and key.rsplit("_", 1)[1] in ANGLE_VARIABLES


# Form b ---------------------------------------------------------------------
# dimension class: (force|moment, per velocity|rate|accel|control)
DIM_OPTIONS = {
    "axes": ("text", False, "`stability` (default) or `body`"),
    "per_unit": ("text", False, "`absolute` (force per unit velocity, moment per unit rate; default) or `mass` (forces divided by m, moments by the inertia of their axis: L/Ix, M/Iy, N/Iz)"),
}
DIM_LON = {
    "Xu": (("force", "velocity"), True, "dX/du"), "Xw": (("force", "velocity"), True, "dX/dw"),
    "Xq": (("force", "rate"), False, "dX/dq"), "Xw_dot": (("force", "accel"), False, "dX/dw_dot"),
    "Zu": (("force", "velocity"), True, "dZ/du"), "Zw": (("force", "velocity"), True, "dZ/dw"),
    "Zq": (("force", "rate"), False, "dZ/dq"), "Zw_dot": (("force", "accel"), False, "dZ/dw_dot"),
    "Mu": (("moment", "velocity"), True, "dM/du"), "Mw": (("moment", "velocity"), True, "dM/dw"),
    "Mq": (("moment", "rate"), True, "dM/dq"), "Mw_dot": (("moment", "accel"), False, "dM/dw_dot"),
}
DIM_LAT = {
    "Yv": (("force", "velocity"), True, "dY/dv"), "Yp": (("force", "rate"), False, "dY/dp"),
    "Yr": (("force", "rate"), False, "dY/dr"),
    "Lv": (("moment", "velocity"), True, "dL/dv"), "Lp": (("moment", "rate"), True, "dL/dp"),
    "Lr": (("moment", "rate"), True, "dL/dr"),
    "Nv": (("moment", "velocity"), True, "dN/dv"), "Np": (("moment", "rate"), True, "dN/dp"),
    "Nr": (("moment", "rate"), True, "dN/dr"),
}
for _s, (_name, _ax) in CONTROLS.items():
    if _ax == "longitudinal":
        for _f, _k in (("X", "force"), ("Z", "force"), ("M", "moment")):
            DIM_LON[f"{_f}_{_s}"] = ((_k, "control"), False, f"d{_f}/d({_name})")
    else:
        for _f, _k in (("Y", "force"), ("L", "moment"), ("N", "moment")):
            DIM_LAT[f"{_f}_{_s}"] = ((_k, "control"), False, f"d{_f}/d({_name})")

# Form c ---------------------------------------------------------------------
MATRIX = {
    "A": ("matrix", True, "state matrix, rows and columns in the order of `states`"),
    "B": ("matrix", False, "control matrix, columns in the order of `inputs`"),
    "states": ("list", True, "state names: u, w, alpha, q, theta, V, gamma, x, h (longitudinal); beta, v, p, r, phi, psi (lateral)"),
    "state_units": ("list", True, "unit of each state: m/s, ft/s, kt, rad, deg, rad/s, deg/s, m, ft"),
    "inputs": ("list", False, "input names: elevator, stabilizer, flap, throttle, aileron, rudder"),
    "input_units": ("list", False, "unit of each input: rad, deg, or - (throttle)"),
}

LON_STATES = ("u", "w", "alpha", "q", "theta", "V", "gamma", "x", "h")
LAT_STATES = ("beta", "v", "p", "r", "phi", "psi")


# Checks of single values ------------------------------------------------------
_REPR = reprlib.Repr()
_REPR.maxstring, _REPR.maxother, _REPR.maxlevel, _REPR.maxlist, _REPR.maxdict = 60, 60, 3, 6, 4


def short(value) -> str:
    """A short one-line repr of a value for a message (long strings and deep lists cut)."""
    if isinstance(value, bool):
        return f"{str(value).lower()} (a boolean)"
    if isinstance(value, int) and value.bit_length() > 1000:
        return f"an integer of about {int(value.bit_length() * 0.30103) + 1} digits"
    return show(_REPR.repr(value))


def check_keys(table: dict, allowed: dict, *, source, condition=None, where="", per_deg=None, groups=None,
                needs=()):
    """Every key of ``table`` must be in ``allowed`` (an angle key may end in ``_deg``).

    ``per_deg(key)`` says which keys may instead be written ``KEY_per_deg``; ``groups`` are the
    sub-tables (axes) of ``allowed`` whose required keys count when one of their keys is given;
    ``needs`` are tuples of alternative keys of which one must be given (for the hint).
    """
    for key in table:
        if key in allowed:
            continue
        if key.endswith("_deg") and not key.endswith("_per_deg") and key[:-4] in allowed \
                and allowed[key[:-4]][0] == "angle":
            continue
        base = key[:-8] if key.endswith("_per_deg") else None
        if base in allowed:
            if per_deg is not None and per_deg(base):
                continue
            raise DataError(f"'_per_deg' is not accepted on '{show(base)}': only on the [nondimensional] "
                            "derivatives with respect to an angle (alpha, alphadot, beta, the rates q, p, r and "
                            "the control deflections) and on the Ch_ derivatives of [controls]; give "
                            f"'{show(base)}' in the file's units (per radian)",
                            source=source, condition=condition, key=show(key))
        there = f" in [{where}]" if where else ""
        hint = _foreign_hint(key, allowed)
        if hint is None:
            close = close_match(key, allowed)
            hint = f"; did you mean '{close}'?" if close else ""
        if not hint:
            missing = _missing_required(table, allowed, groups, needs)
            if missing and len(missing) <= 3:
                hint = f"; the table lacks the required {', '.join(missing)}"
        if key == "":
            raise DataError(f"an empty key name{there}{hint} (allowed: see docs/aircraft-format.md)",
                            source=source, condition=condition)
        raise DataError(f"unknown key{there}{hint} (allowed: see docs/aircraft-format.md)", source=source,
                        condition=condition, key=show(key))


def _missing_required(table, allowed, groups, needs=()):
    out = [" or ".join(f"'{k}'" for k in alt) for alt in needs if not any(k in table for k in alt)]
    for group in (groups or (allowed,)):
        if groups and not any(k in table or f"{k}_per_deg" in table for k in group):
            continue
        out += [f"'{k}'" for k, (_, req, _) in group.items()
                if req and not any(x in table for x in (k, f"{k}_per_deg", f"{k}_deg"))]
    return out


_ABBREVIATIONS = {"alpha": ("a", "alfa"), "alphadot": ("ad", "adot", "alfadot", "alpha_dot"), "beta": ("b",)}


def _norm(key: str) -> str:
    return key.replace("_", "").replace(" ", "").lower()


def close_match(key, allowed):
    """The allowed key ``key`` was probably meant as, or None when none is close.

    A key written without underscores or in another case (``cm_q``, ``CMQ``) or with the usual
    abbreviations (``Cma``, ``CLad``, ``Cnb``) is matched exactly; otherwise a suggestion needs a
    difflib similarity of 0.8 or more (so ``axes`` is not sent to ``rates``).
    """
    key, names = str(key), [str(k) for k in allowed]
    spelled = {}
    for k in names:
        forms = {_norm(k)}
        head, _, tail = k.partition("_")
        for full, shorts in _ABBREVIATIONS.items():
            if tail == full:
                forms |= {_norm(head + s) for s in shorts}
        for f in forms:
            spelled.setdefault(f, set()).add(k)
    same = spelled.get(_norm(key), set())
    if len(same) == 1:
        return next(iter(same))
    m = difflib.get_close_matches(key, names, n=1, cutoff=0.8)
    return m[0] if m else None


def _foreign_hint(key, allowed):
    """An explicit hint for force coefficients of other conventions (CZ_*, CX_*), or None."""
    head, _, tail = str(key).strip().partition("_")
    if head.upper() not in ("CZ", "CX") or not any(str(k).startswith(("CL", "CD")) for k in allowed):
        return None
    if head.upper() == "CZ":
        if not tail:
            return "; phugoid takes the lift coefficient: CL = -CZ in stability axes"
        if tail.lower() in ("alpha", "a"):
            return ("; phugoid takes lift derivatives, not CZ: in stability axes CL_alpha = -CZ_alpha - CD1 "
                    "(the lift and drag turn with alpha)")
        if f"CL_{tail}" in allowed:
            return f"; phugoid takes lift derivatives, not CZ: in stability axes CL_{tail} = -CZ_{tail}"
        return "; phugoid takes lift derivatives (CL_*), not CZ: CL = -CZ in stability axes"
    if not tail:
        return "; phugoid takes drag and thrust coefficients, not CX: CX = CTx - CD in stability axes"
    if tail.lower() in ("alpha", "a"):
        return ("; phugoid takes drag derivatives, not CX: in stability axes CD_alpha = CL1 - CX_alpha "
                "(the lift and drag turn with alpha)")
    if tail == "u":
        return "; phugoid takes drag and thrust derivatives, not CX: CX_u = CTx_u - CD_u in stability axes"
    if f"CD_{tail}" in allowed:
        return (f"; phugoid takes drag and thrust derivatives, not CX: in stability axes CX = CTx - CD, "
                f"so give CD_{tail} (and CTx_{tail})")
    return "; phugoid takes drag and thrust derivatives (CD_*, CTx_*), not CX: CX = CTx - CD in stability axes"


#: the largest nondimensional number (coefficient, form-a or hinge-moment derivative) accepted [per rad]
MAX_NONDIM = 1e4
#: the largest form-b derivative accepted, per unit mass or inertia [SI], and matrix entry [SI]
MAX_PER_MASS = 1e6
MAX_ENTRY = 1e6

#: physical ranges checked at load time [SI]: key -> (low, high, dimension)
RANGES = {
    "S": (1e-4, 1e5, "area"), "c": (1e-3, 1e3, "length"), "b": (1e-3, 1e3, "length"),
    "V": (0.1, 1e4, "speed"), "mach": (1e-4, 30.0, "none"), "rho": (1e-7, 100.0, "density"),
    "qbar": (1e-9, 1e10, "pressure"),
    "mass": (1e-3, 1e7, "mass"), "g": (0.1, 100.0, "accel"),
    "Ix": (1e-9, 1e11, "inertia"), "Iy": (1e-9, 1e11, "inertia"), "Iz": (1e-9, 1e11, "inertia"),
}


def in_range(v, name, *, system="SI", source, condition=None, key=None, why=""):
    """``v`` [SI] within RANGES[name], or a DataError naming ``key`` (the key that caused it)."""
    lo, hi, dim = RANGES[name]
    if math.isfinite(v) and lo <= v <= hi:
        return v
    f, unit = U.factor(dim, system), U.label(dim, system)
    unit = "" if unit == "-" else f" {unit}"
    rng = f"{lo / f:.4g} and {hi / f:.4g}{unit}"
    got = f"{v / f:.4g}{unit}" if math.isfinite(v) else "not a finite number"
    raise DataError(f"expected {name} between {rng}, got {got}{why}", source=source, condition=condition,
                    key=key or name)


def number(value, *, source, condition, key, positive=False, nonzero=False, limit=None) -> float:
    """A finite number (not a boolean, within float range); ``|value| <= limit`` when given."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DataError(f"expected a number, got {short(value)}", source=source, condition=condition, key=key)
    try:
        v = float(value)
    except OverflowError:
        raise DataError(f"expected a number within float range (|x| < 1.8e308), got {short(value)}",
                        source=source, condition=condition, key=key) from None
    if not math.isfinite(v):
        raise DataError(f"expected a finite number, got {value!r}", source=source, condition=condition, key=key)
    if positive and v <= 0:
        raise DataError(f"expected a positive number, got {value!r}", source=source, condition=condition, key=key)
    if nonzero and v == 0:
        raise DataError("expected a non-zero number", source=source, condition=condition, key=key)
    if limit is not None and abs(v) > limit:
        raise DataError(f"expected a value between -{limit:g} and {limit:g}, got {v:.4g}", source=source,
                        condition=condition, key=key)
    return v


def text(value, *, source, condition, key, choices=None) -> str:
    """A string (one of ``choices`` when given)."""
    if not isinstance(value, str):
        raise DataError(f"expected a string, got {short(value)}", source=source, condition=condition, key=key)
    if choices is not None and value not in choices:
        raise DataError(f"expected one of {', '.join(map(repr, choices))}, got {short(value)}",
                        source=source, condition=condition, key=key)
    return value


def table(value, *, source, condition=None, key):
    """A TOML table (a dict)."""
    if not isinstance(value, dict):
        raise DataError("expected a table", source=source, condition=condition, key=key)
    return value


def angle(tbl, key, *, source, condition, default=None, limit_deg=90.0):
    """Angle from ``key`` [rad] or ``key_deg`` [deg], within +-limit_deg; both given is an error."""
    has_r, has_d = key in tbl, f"{key}_deg" in tbl
    if has_r and has_d:
        raise DataError(f"give '{key}' [rad] or '{key}_deg' [deg], not both", source=source,
                        condition=condition, key=key)
    if not (has_r or has_d):
        return default
    k = f"{key}_deg" if has_d else key
    v = number(tbl[k], source=source, condition=condition, key=k)
    rad = v * U.DEG if has_d else v
    if abs(rad) > limit_deg * U.DEG:
        got = f"{v:.4g} deg" if has_d else f"{v:.4g} rad = {v / U.DEG:.4g} deg; for degrees write '{key}_deg'"
        raise DataError(f"expected an angle between -{limit_deg:g} and {limit_deg:g} deg "
                        f"(+-{limit_deg * U.DEG:.4g} rad), got {got}", source=source, condition=condition, key=k)
    return rad


#: the kind of quantity of each state/input unit, state and input of a form-c matrix
UNIT_KIND = {"m/s": "speed", "ft/s": "speed", "kt": "speed", "rad": "angle", "deg": "angle",
             "rad/s": "angular rate", "deg/s": "angular rate", "m": "length", "ft": "length",
             "-": "dimensionless", "1": "dimensionless"}
STATE_KIND = {**dict.fromkeys(("u", "v", "w", "V"), "speed"),
              **dict.fromkeys(("alpha", "beta", "theta", "phi", "psi", "gamma"), "angle"),
              **dict.fromkeys(("p", "q", "r"), "angular rate"), **dict.fromkeys(("x", "h"), "length")}
INPUT_KIND = {name: ("dimensionless" if name == "throttle" else "angle") for name, _ in CONTROLS.values()}
_COMPLETE = {"longitudinal": "u or V; q; two of (w or alpha), theta and gamma; optionally x and h",
             "lateral": "beta or v; p; r; phi; optionally psi"}


def strings(m, key, what, kw) -> list:
    """``m[key]``, a list of strings."""
    v = m[key]
    if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
        raise DataError(f"expected a list of {what} (strings), got {short(v)}", key=key, **kw)
    return v


def unit_factors(names, units, kinds, key, kw):
    """SI factors of ``units``, each of the kind its state or input needs."""
    out = []
    for name, u in zip(names, units):
        if u not in U.STATE_UNITS:
            raise DataError(f"unknown unit {short(u)} for {name}; expected one of {', '.join(U.STATE_UNITS)}",
                            key=key, **kw)
        need = kinds[name]
        if UNIT_KIND[u] != need:
            fits = ", ".join(x for x, k in UNIT_KIND.items() if k == need)
            noun = {"angle": "an angle", "angular rate": "an angular-rate"}.get(need, f"a {need}")
            raise DataError(f"unit {u!r} for {name}: expected {noun} unit ({fits})", key=key, **kw)
        out.append(U.STATE_UNITS[u][0])
    return np.array(out, dtype=float)


def complete_states(ax, states, kw):
    """The states must be one complete set (the model forms change coordinates from it)."""
    s = set(states)
    if ax == "longitudinal":
        attitude = [x for x in (("w", "alpha"), ("theta",), ("gamma",)) if s & set(x)]
        ok = (len(s & {"u", "V"}) == 1 and "q" in s and len(s & {"w", "alpha"}) <= 1 and len(attitude) == 2)
    else:
        ok = len(s & {"beta", "v"}) == 1 and {"p", "r", "phi"} <= s
    if not ok:
        raise DataError(f"states ({', '.join(states)}) are not a complete {ax} set: expected {_COMPLETE[ax]}",
                        key="states", **kw)


def matrix(value, rows, cols, key, kw, *, what):
    """A rows x cols list of lists of finite numbers (booleans and strings are not numbers)."""
    shape = f"expected a {rows}x{cols} array of numbers ({what})"
    if cols == 0 and (value == [] or value == [[]] * rows):
        return np.zeros((rows, 0))
    if not isinstance(value, list) or len(value) != rows:
        got = f"{len(value)} rows" if isinstance(value, list) else short(value)
        raise DataError(f"{shape}, got {got}", key=key, **kw)
    out = np.zeros((rows, cols))
    for i, row in enumerate(value):
        if not isinstance(row, list) or len(row) != cols:
            got = f"{len(row)} numbers" if isinstance(row, list) else short(row)
            raise DataError(f"{shape}, got {got} in row {i + 1}", key=key, **kw)
        for j, x in enumerate(row):
            at = f"in row {i + 1}, column {j + 1}"
            if isinstance(x, bool) or not isinstance(x, (int, float)):
                raise DataError(f"expected a number {at}, got {short(x)}", key=key, **kw)
            try:
                out[i, j] = float(x)
            except OverflowError:
                raise DataError(f"expected a number within float range (|x| < 1.8e308) {at}, got {short(x)}",
                                key=key, **kw) from None
            if not math.isfinite(out[i, j]):
                raise DataError(f"expected finite numbers (no NaN or inf), got {x!r} {at}", key=key, **kw)
    return out


def matrix_to_si(M, D_rows, D_cols, key, kw):
    """``M`` with rows scaled by ``D_rows`` and columns divided by ``D_cols``; entries within MAX_ENTRY."""
    if not M.size:
        return M
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        M_si = (D_rows[:, None] * M) / D_cols[None, :]
    bad = ~(np.abs(M_si) <= MAX_ENTRY)
    if np.any(bad):
        i, j = (int(k) for k in np.argwhere(bad)[0])
        raise DataError(f"expected entries of magnitude at most {MAX_ENTRY:g} in SI units (m, s, rad), got "
                        f"{M_si[i, j]:.4g} in row {i + 1}, column {j + 1} (as given: {M[i, j]:.4g})", key=key, **kw)
    return M_si
