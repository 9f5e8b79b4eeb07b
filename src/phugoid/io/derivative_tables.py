"""The derivative tables of a flight condition in an aircraft file: read, checked, in SI.

``[dimensional]`` (form b, with Nelson's alpha/beta-based keys, u-dot and primed lateral
derivatives as alternatives), Cook's nondimensional derivatives in ``[nondimensional]``, and
``[matrix.longitudinal]`` / ``[matrix.lateral]`` (form c, with their axes and angle
convention).  Called by :mod:`phugoid.io.aircraft_toml`; the keys are catalogued in
:mod:`phugoid.io.schema` and :mod:`phugoid.io.schema_forms`, the conversions are
:mod:`phugoid.core.derivative_forms`.  Every error is a one-line
:class:`~phugoid.errors.DataError` naming the key.
"""
from __future__ import annotations

import numpy as np

from phugoid import units as U
from phugoid.aircraft import MatrixData, rotate_inertia
from phugoid.core import derivative_forms as DF
from phugoid.core.linear import LON_KEYS, body_to_stability_lat, body_to_stability_lon
from phugoid.errors import DataError, one_line as _show
from phugoid.io import schema as S
from phugoid.io import schema_forms as F
from phugoid.io.schema import INPUT_KIND as _INPUT_KIND, MAX_PER_MASS, STATE_KIND as _STATE_KIND
from phugoid.io.schema import check_keys as _check_keys, complete_states as _complete, matrix as _matrix
from phugoid.io.schema import matrix_to_si as _to_si, number as _number, short as _short
from phugoid.io.schema import strings as _strings, table as _table, text as _text, unit_factors as _units

#: the keys of [dimensional] by axis, every form
DIM_LON_ALL = {**S.DIM_LON, **F.DIM_ALT_LON}
DIM_LAT_ALL = {**S.DIM_LAT, **F.DIM_ALT_LAT, **F.DIM_PRIMED}
#: canonical key -> every key that gives it (itself first)
_FORMS = {}
for _k in (*S.DIM_LON, *S.DIM_LAT, *F.DIM_ALT_LON):
    _FORMS.setdefault(_k, [_k])
for _alt, _canon in F.CANONICAL.items():
    _FORMS.setdefault(_canon, [_canon]).append(_alt)
_UNPRIMED_MOMENTS = tuple(k for k in DIM_LAT_ALL if k[0] in "LN" and k not in F.DIM_PRIMED)
_ALPHA_KEYS = tuple(k for k in F.DIM_ALT_LON if "alpha" in k)


def inertias_in(axes, inert, inertia_axes, alpha0):
    """The inertias ``inert`` (given in ``inertia_axes``) in the axes ``axes`` of the derivatives [kg m^2]."""
    if axes == inertia_axes or None in (inert["Ix"], inert["Iz"], inert["Ixz"]):
        return inert
    eps = alpha0 if inertia_axes == "body" else -alpha0     # body -> stability: turn by alpha0
    ix, iz, ixz = rotate_inertia(inert["Ix"], inert["Iz"], inert["Ixz"], eps)
    return {**inert, "Ix": ix, "Iz": iz, "Ixz": ixz}


def _one_form_each(t, kw, where):
    """Two forms of one derivative (``Zw`` and ``Z_alpha``), or primed and unprimed lateral moments, refused."""
    for canon, forms in _FORMS.items():
        given = [k for k in forms if k in t]
        if len(given) > 1:
            raise DataError(f"give '{given[0]}' or '{given[1]}', not both: two forms of one derivative "
                            f"(d{canon[0]}/d{canon[1:].lstrip('_')})", key=given[1], **kw)
    primed = next((k for k in t if k in F.DIM_PRIMED), None)
    plain = next((k for k in t if k in _UNPRIMED_MOMENTS), None)
    if primed and plain:
        raise DataError(f"give the lateral moment derivatives all primed or all unprimed in [{where}], "
                        f"got '{primed}' (primed) and '{plain}' (unprimed)", key=plain, **kw)


def _required(t, tables, kw, where):
    """Which axes have data; each required derivative of those given in one of its forms."""
    axes = {}
    for ax, table, base in (("longitudinal", tables[0], S.DIM_LON), ("lateral", tables[1], S.DIM_LAT)):
        if any(k in t for k in table):
            axes[ax] = True
            for k, (_, req, _) in base.items():
                if req and not any(f in t for f in _FORMS.get(k, [k])):
                    alts = [f for f in _FORMS.get(k, [k]) if f != k]
                    also = f" (or {' or '.join(repr(a) for a in alts)})" if alts else ""
                    raise DataError(f"missing required {ax} derivative in [{where}]{also}", key=k, **kw)
    return axes


def parse_dim(t, kw, system, mass, inert, *, V, inertia_axes="body", alpha0=None):
    """A ``[dimensional]`` table -> (absolute SI derivatives in their axes, axes present).

    Parameters
    ----------
    t : dict
        The table as read.
    kw : dict
        ``source`` and ``condition`` for the messages.
    system : str
        The file's unit system.
    mass [kg], V [m/s] : float
    inert : dict
        ``Ix``, ``Iy``, ``Iz``, ``Ixz`` [kg m^2] as given (None where absent), in ``inertia_axes``.
    alpha0 : float or None
        Trim angle of attack [rad] (needed when the inertias and the derivatives are in different axes).

    Notes
    -----
    Alpha/beta-based keys become w/v-based ones by Nelson's u0 factors and primed lateral
    moments unprimed ones (:mod:`phugoid.core.derivative_forms`); the result holds only the
    canonical keys of :data:`phugoid.core.linear.LON_KEYS` (and the u-dot ones).
    """
    allowed = {**S.DIM_OPTIONS, **DIM_LON_ALL, **DIM_LAT_ALL}
    _check_keys(t, allowed, where="dimensional", groups=(DIM_LON_ALL, DIM_LAT_ALL), **kw)
    daxes = _text(t.get("axes", "stability"), key="axes", choices=("stability", "body"), **kw)
    per = _text(t.get("per_unit", "absolute"), key="per_unit", choices=("absolute", "mass"), **kw)
    _one_form_each(t, kw, "dimensional")
    if daxes == "body":
        bad = next((k for k in _ALPHA_KEYS if k in t), None)
        if bad:
            raise DataError(f"'{bad}' is a stability-axis derivative (alpha = w/U0 holds in stability axes "
                            f"only); with axes = 'body' give '{F.CANONICAL[bad]}'", key=bad, **kw)
    # per-unit-inertia moments (L/I_x, N/I_z, primed) are per the inertias of the derivatives' own axes
    inert = inertias_in(daxes, inert, inertia_axes, alpha0)
    L, Fo = U.factor("length", system), U.factor("force", system)
    si = {}
    for key, val in t.items():
        if key in S.DIM_OPTIONS:
            continue
        (kind, per_what), _, _ = allowed[key]
        v = _number(val, key=key, **kw)
        if kind == "prime" or per == "mass":
            f = L if kind == "force" else 1.0
        else:
            f = Fo if kind == "force" else Fo * L
        v *= f / {"velocity": L, "rate": 1.0, "accel": L, "control": 1.0}[per_what]
        if per == "mass" and kind != "prime":  # back to absolute, SI
            axis_I = None if kind == "force" else {"L": "Ix", "M": "Iy", "N": "Iz"}[key[0]]
            if axis_I and inert[axis_I] is None:
                raise DataError(f"per_unit = 'mass' needs '{axis_I}' to scale {key}", key=axis_I, **kw)
            v *= mass if kind == "force" else inert[axis_I]
        si[key] = v
    d = {k: v for k, v in si.items() if k not in F.CANONICAL}
    d.update(DF.w_based({k: v for k, v in si.items() if k in F.CANONICAL and k not in F.DIM_PRIMED}, U0=V))
    d.update(_unprime({k: v for k, v in si.items() if k in F.DIM_PRIMED}, inert, V, kw))
    src = {F.CANONICAL.get(k, k): k for k in si}
    _checked(d, src, mass, inert, kw)
    udot_taken(d, kw)
    return d, _required(t, (DIM_LON_ALL, DIM_LAT_ALL), kw, "dimensional"), daxes


UDOT = ("Xu_dot", "Zu_dot", "Mu_dot")


def udot_taken(d, kw):
    """A non-zero u-dot derivative is refused while the state-matrix assembly (``core.linear``) does not read them."""
    bad = next((k for k in UDOT if d.get(k, 0.0) != 0.0), None)
    if bad and bad not in LON_KEYS:
        raise DataError("u-dot derivatives are not in phugoid's linear model yet (phugoid.core.linear); give 0 or "
                        "leave it out", key=bad, **kw)


def _checked(d, src, mass, inert, kw):
    """Every derivative per unit mass or inertia within MAX_PER_MASS [SI], or a DataError naming the key given."""
    for name, v in d.items():
        kind = "force" if name[0] in "XYZ" else "moment"
        who = "m" if kind == "force" else {"L": "Ix", "M": "Iy", "N": "Iz"}[name[0]]
        scale = mass if kind == "force" else inert[who]
        if scale is not None and not abs(v) / scale <= MAX_PER_MASS:
            key = src.get(name, name)
            by = "'mass' (or 'weight')" if kind == "force" else f"'{who}'"
            frm = "" if key == name else f" (from '{key}')"
            raise DataError(f"expected {name}/{who}{frm} between -{MAX_PER_MASS:g} and {MAX_PER_MASS:g} (SI units), "
                            f"got {v / scale:.4g}: check '{key}' and {by}", key=key, **kw)


def _unprime(primed, inert, V, kw):
    """Absolute L, N derivatives [SI] from primed ones (per unit inertia, SI), by pairs L'_x, N'_x."""
    if not primed:
        return {}
    for k in ("Ix", "Iz", "Ixz"):
        if inert[k] is None:
            raise DataError(f"primed lateral derivatives need '{k}' (L = Ix L' - Ixz N', N = Iz N' - Ixz L')",
                            key=k, **kw)
    primed = {**{k: v for k, v in primed.items() if k not in DF.ALPHA_BETA},
              **DF.w_based({k: v for k, v in primed.items() if k in DF.ALPHA_BETA}, U0=V)}
    out = {}
    for x in DF.LATERAL_VARIABLES:
        lk, nk = f"L{x}_prime", f"N{x}_prime"
        if lk in primed or nk in primed:
            out[f"L{x}"], out[f"N{x}"] = DF.unprimed(primed.get(lk, 0.0), primed.get(nk, 0.0), Ix=inert["Ix"],
                                                     Iz=inert["Iz"], Ixz=inert["Ixz"])
    return out


# Cook's nondimensional derivatives in [nondimensional] ------------------------------------
COOK_KEYS = {**F.COOK_LON, **F.COOK_LAT}


def is_cook(t) -> bool:
    """True when a ``[nondimensional]`` table gives Cook's derivatives (``Xu``, ``Zw`` ...)."""
    return any(k in COOK_KEYS for k in t)


def parse_cook(t, kw, *, rho, V, S_ref, c, b):
    """A ``[nondimensional]`` table of Cook's derivatives -> (absolute SI derivatives, axes present, their axes).

    Parameters
    ----------
    t : dict
        The table (keys already checked against the catalogue).
    rho [kg/m^3], V [m/s], S_ref [m^2], c [m], b [m] : float
        The normalising quantities (:func:`phugoid.core.derivative_forms.cook_factors`).
    """
    cook = next(k for k in t if k in COOK_KEYS)
    other = next((k for k in t if k not in COOK_KEYS and k not in F.NONDIM_AXES), None)
    if other is not None:
        raise DataError(f"give Cook's derivatives or Roskam's C-derivatives in [nondimensional], not both: "
                        f"got '{cook}' (Cook's) and '{_show(other)}' (Roskam's)", key=_show(other), **kw)
    if "axes" not in t:
        raise DataError(f"Cook's derivatives ('{cook}' ...) need their axes: give axes = 'body' or "
                        "'stability' (Cook's wind axes)", key="axes", **kw)
    daxes = _text(t["axes"], key="axes", choices=("stability", "body"), **kw)
    d = {k: _number(v, key=k, limit=S.MAX_NONDIM, **kw) for k, v in t.items() if k in COOK_KEYS}
    axes = {}
    for ax, table in (("longitudinal", F.COOK_LON), ("lateral", F.COOK_LAT)):
        if any(k in d for k in table):
            axes[ax] = True
            for k, (_, req, _) in table.items():
                if req and k not in d:
                    raise DataError(f"missing required {ax} derivative (Cook's) in [nondimensional]", key=k, **kw)
    out = DF.cook_to_dimensional(d, rho=rho, V=V, S=S_ref, c=c, b=b)
    udot_taken(out, kw)
    return out, axes, daxes


# [matrix.*] -----------------------------------------------------------------------------------
_DEFAULT_UNIT = {"speed": {"SI": "m/s", "imperial": "ft/s"}, "length": {"SI": "m", "imperial": "ft"}}


def _default_units(names, kinds, angles, system):
    """The unit of each state or input from ``angles`` (rad or deg) and the file's unit system."""
    out = []
    for n in names:
        kind = kinds[n]
        out.append(angles if kind == "angle" else f"{angles}/s" if kind == "angular rate"
                   else "-" if kind == "dimensionless" else _DEFAULT_UNIT[kind][system])
    return out


def _agree(names, units, kinds, angles, key, kw):
    """Each angle and angular-rate unit of ``units`` is in the unit ``angles`` declares."""
    for n, u in zip(names, units):
        want = {"angle": angles, "angular rate": f"{angles}/s"}.get(kinds.get(n))
        if want and u in U.STATE_UNITS and u != want:
            raise DataError(f"unit {u!r} for {n} contradicts angles = {angles!r} (expected {want!r})", key=key, **kw)


def _to_stability(ax, states, A, B, alpha0, gamma0, kw):
    """A body-axis matrix pair turned into stability axes exactly: T A T^-1, T B (``core.linear``'s T)."""
    idx = {("v" if s == "beta" else s): i for i, s in enumerate(states)}
    names = ("u", "w", "q", "theta") if ax == "longitudinal" else ("v", "p", "r", "phi", "psi")
    if ax == "longitudinal" and len({"u", "w"} & set(idx)) == 1:
        raise DataError("axes = 'body' needs both u and w among the states (the body-axis velocities turn into "
                        "stability axes together); or give V and alpha, which do not depend on the axes",
                        key="states", **kw)
    T5 = body_to_stability_lon(alpha0) if ax == "longitudinal" else body_to_stability_lat(alpha0, gamma0)
    T = np.eye(len(states))
    for i, a in enumerate(names):
        for j, b in enumerate(names):
            if a in idx and b in idx:
                T[idx[a], idx[b]] = T5[i, j]
    return T @ A @ np.linalg.inv(T), T @ B


def parse_matrices(t, kw, *, system="SI", alpha0=None, gamma0=0.0):
    """``[matrix.longitudinal]`` and ``[matrix.lateral]`` -> {axis: MatrixData} in SI, stability axes."""
    out = {}
    for ax, m in t.items():
        if ax not in ("longitudinal", "lateral"):
            raise DataError("expected [matrix.longitudinal] or [matrix.lateral]", key=f"matrix.{_show(ax)}", **kw)
        m = _table(m, key=f"matrix.{ax}", **kw)
        _check_keys(m, {**S.MATRIX, **F.MATRIX_OPTIONS}, where=f"matrix.{ax}", **kw)
        maxes = _text(m.get("axes", "stability"), key="axes", choices=("stability", "body"), **kw)
        angles = _text(m["angles"], key="angles", choices=("rad", "deg"), **kw) if "angles" in m else None
        for k in ("A", "states") + (() if angles else ("state_units",)):
            if k not in m:
                raise DataError(f"missing required key in [matrix.{ax}]", key=k, **kw)
        allowed_states = S.LON_STATES if ax == "longitudinal" else S.LAT_STATES
        states = _names(m, "states", f"{ax} state names", "state", ax, allowed_states, kw)
        _complete(ax, states, kw)
        n = len(states)
        if "state_units" in m:
            su = _strings(m, "state_units", "units, one per state", kw)
            if len(su) != n:
                raise DataError(f"expected {n} units, one per state, got {len(su)}", key="state_units", **kw)
        else:
            su = _default_units(states, _STATE_KIND, angles, system)
        D = _units(states, su, _STATE_KIND, "state_units", kw)
        if angles:
            _agree(states, su, _STATE_KIND, angles, "state_units", kw)
        known_inputs = [n_ for n_, ax_ in S.CONTROLS.values() if ax_ == ax]
        inputs = _names(m, "inputs", "input names", "input", ax, known_inputs, kw) if "inputs" in m else []
        if "input_units" in m:
            iu = _strings(m, "input_units", "units, one per input", kw)
        else:
            iu = ["-" if _INPUT_KIND[i] == "dimensionless" else (angles or "rad") for i in inputs]
        if len(iu) != len(inputs):
            raise DataError(f"expected {len(inputs)} input units, one per input, got {len(iu)}",
                            key="input_units", **kw)
        E = _units(inputs, iu, _INPUT_KIND, "input_units", kw)
        if angles:
            _agree(inputs, iu, _INPUT_KIND, angles, "input_units", kw)
        A = _matrix(m["A"], n, n, "A", kw, what="one row and one column per state")
        if "B" in m:
            B = _matrix(m["B"], n, len(inputs), "B", kw, what="one row per state, one column per input")
        elif inputs:
            raise DataError("'inputs' given without 'B'", key="B", **kw)
        else:
            B = np.zeros((n, 0))
        A, B = _to_si(A, D, D, "A", kw), _to_si(B, D, E, "B", kw)
        if maxes == "body":
            if alpha0 is None:
                raise DataError(f"missing required key: the trim angle of attack is needed to turn the body-axis "
                                f"[matrix.{ax}] (axes = 'body') into stability axes", key="alpha_deg", **kw)
            A, B = _to_stability(ax, states, A, B, alpha0, gamma0, kw)
        out[ax] = MatrixData(A=A, B=B, states=tuple(states), state_units=tuple(U.STATE_UNITS[u][1] for u in su),
                             inputs=tuple(inputs), input_units=tuple(U.STATE_UNITS[u][1] for u in iu))
    return out


def _names(m, key: str, what: str, noun: str, ax: str, allowed, kw) -> list:
    """The list of names ``m[key]`` (``what``: its description; states or inputs of a [matrix] table):
    each one of ``allowed``, listed once; otherwise a one-line DataError naming the key."""
    names = _strings(m, key, what, kw)
    for x in names:
        if x not in allowed:
            raise DataError(f"unknown {ax} {noun} {_short(x)}; expected one of {', '.join(allowed)}", key=key, **kw)
    twice = sorted({x for x in names if names.count(x) > 1})
    if twice:
        raise DataError(f"{noun} {', '.join(twice)} listed more than once", key=key, **kw)
    return names
