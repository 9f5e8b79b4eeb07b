"""One flight condition's state matrices in Python floats: the fast path of :mod:`phugoid.linear.forms`.

The equations are those of the batched kernels, evaluated on Python floats for one condition
(``core.derivatives`` for the dimensional derivatives, ``core.linear``'s ``*_scalar`` builders for
the closed-form elimination of the mass matrix): about a hundred float operations instead of a numpy
call per matrix entry, so ``longitudinal_model`` takes microseconds.  Whenever the fast path cannot
decide (data that are not plain numbers, body-axis derivatives, a zero pivot, a non-finite or absurdly
large entry) it returns ``None`` and :mod:`phugoid.linear.forms` builds the model by its general
path, which gives the same matrices (``tests/test_speed_single.py``, 1e-12) and reports every error.

Where the optional extension ``phugoid.core._cmatrices`` is built (``pip install`` with a C compiler;
source ``phugoid/core/_cmatrices.c``, loaded by :mod:`phugoid.core.extension`) the same formulas run
compiled on the condition's numbers packed into one array (:func:`_pack`), in the same order of
operations (the same floats, bit for bit); the Python floats below are the path without it and for
what it leaves (u-dot derivatives, anything it cannot decide) (``tests/test_speed_single.py``).

What depends only on the condition (its control columns, whether its data are plain numbers, their
packed array) is worked out once per condition object and kept in the condition's ``_derived``
store; no model or matrix is cached.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.core import derivatives as CD
from phugoid.core import extension
from phugoid.core import linear as CL
from phugoid.io.schema import CONTROLS
from phugoid.linear.model import LinearModel

_NUMBERS = frozenset((float, int))
#: entries of a state matrix beyond this magnitude make its eigenvalues meaningless [SI]
MAX_ENTRY = 1e150

_CTRL_KEYS = {
    ("nondimensional", "longitudinal"): ("CL", "CD", "Cm", "CTx"),
    ("nondimensional", "lateral"): ("CY", "Cl", "Cn"),
    ("dimensional", "longitudinal"): ("X", "Z", "M"),
    ("dimensional", "lateral"): ("Y", "L", "N"),
}


def controls(cond: FlightCondition, axis: str) -> tuple:
    """((suffix, input name), ...) of the controls ``cond`` has data for on ``axis`` (``"longitudinal"``
    or ``"lateral"``), in :data:`phugoid.io.schema.CONTROLS` order.

    Worked out once per condition object (it depends on the condition's own data alone) and kept in
    its ``_derived`` store.
    """
    key = "controls_" + axis
    out = cond._derived.get(key)
    if out is None:
        d = cond.derivatives
        prefixes = _CTRL_KEYS.get(("nondimensional" if cond.form == "nondimensional" else "dimensional", axis))
        out = tuple((s, name) for s, (name, ax) in CONTROLS.items()
                    if ax == axis and any(f"{c}_{s}" in d for c in prefixes))
        cond._derived[key] = out
    return out


def inputs(cond: FlightCondition, axis: str) -> tuple:
    """(suffixes, input names, input units) of the controls of ``cond`` on ``axis`` (once per condition)."""
    key = "inputs_" + axis
    out = cond._derived.get(key)
    if out is None:
        ctrl = controls(cond, axis)
        names = tuple(n for _, n in ctrl)
        units = tuple("-" if n == "throttle" else "rad" for n in names)
        out = cond._derived[key] = (tuple(s for s, _ in ctrl), names, units)
    return out


def _plain(cond: FlightCondition) -> bool:
    """True when the condition's data are Python numbers in stability axes (once per condition)."""
    ok = cond._derived.get("plain")
    if ok is None:
        nums = (cond.V, cond.qbar, cond.mass, cond.g, cond.alpha0, cond.gamma0, *cond.stability_inertias(),
                *cond.derivatives.values(), *cond.coefficients.values())
        ok = (cond.form in ("nondimensional", "dimensional") and cond.derivative_axes == "stability"
              and _NUMBERS.issuperset(map(type, nums)))
        cond._derived["plain"] = ok
    return ok


def _data(cond: FlightCondition) -> CD.ZeroDefault:
    """The condition's derivatives as a ZeroDefault of floats, every key the formulas read present
    (0.0 where the data have none), once per condition."""
    d = cond._derived.get("data")
    if d is None:
        d = CD.ZeroDefault(dict.fromkeys(_READ_KEYS, 0.0))
        d.update({k: float(v) for k, v in cond.derivatives.items()})
        cond._derived["data"] = d
    return d


#: every key the single-condition formulas read (nondimensional and dimensional, controls included)
_READ_KEYS = (CD.LON_READS + CD.LAT_READS + CL.LON_KEYS + CL.LAT_KEYS
              + tuple(f"{f}_{s}" for s in CD.LON_CONTROLS for f in ("X", "Z", "M"))
              + tuple(f"{f}_{s}" for s in CD.LAT_CONTROLS for f in ("Y", "L", "N")))


_CMATRICES = None if extension.switched_off() else extension.load("phugoid.core._cmatrices")
#: the packed layouts of _cmatrices.c: the keys after the fixed numbers, and per control
_LON_PACK = {"nondimensional": (("CD_u", "CTx_u", "CD_alpha", "CD_alphadot", "CD_q", "CL_u", "CL_alpha", "CL_q",
                                 "CL_alphadot", "Cm_u", "CmT_u", "Cm_alpha", "CmT_alpha", "Cm_q", "Cm_alphadot"),
                                ("CL_{}", "CD_{}", "Cm_{}", "CTx_{}")),
             "dimensional": (("Xu", "Xw", "Xq", "Xw_dot", "Zu", "Zw", "Zq", "Zw_dot", "Mu", "Mw", "Mq", "Mw_dot",
                              "Xu_dot", "Zu_dot", "Mu_dot"), ("X_{}", "Z_{}", "M_{}", "-"))}
_LAT_PACK = {"nondimensional": (("CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r"),
                                ("CY_{}", "Cl_{}", "Cn_{}")),
             "dimensional": (("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"), ("Y_{}", "L_{}", "N_{}"))}


def _pack(cond: FlightCondition, axis: str):
    """The condition's numbers in the layout of ``_cmatrices.c`` (a float64 array), or ``False`` where
    the compiled builder does not apply (data that are not plain numbers, u-dot derivatives, missing
    trim coefficients): the Python path then decides.  Once per condition (``_derived`` store)."""
    key = "packed_" + axis
    out = cond._derived.get(key)
    if out is not None:
        return out
    out = False
    if _plain(cond):
        d, dim = _data(cond), cond.form == "dimensional"
        keys, per = (_LON_PACK if axis == "longitudinal" else _LAT_PACK)[cond.form]
        co = cond.coefficients
        if axis == "longitudinal":
            head = [float(dim), cond.qbar, cond.V, cond.mass, cond.stability_inertias()[1], cond.gamma0, cond.g]
            if not dim and all(k in co for k in ("CL", "CD", "Cm", "CmT")):
                CTx = co.get("CTx")
                head += [co["CL"], co["CD"], co["CD"] if CTx is None else CTx, co["Cm"], co["CmT"]]
            elif dim and not (d["Xu_dot"] or d["Zu_dot"] or d["Mu_dot"]):
                head += [0.0] * 5
            else:
                head = None
        else:
            Ix, _, Iz, Ixz = cond.stability_inertias()
            head = [float(dim), cond.qbar, cond.V, cond.mass, Ix, Iz, Ixz, cond.gamma0, cond.g]
        if head is not None:
            values = head + [d[k] for k in keys]
            for s in inputs(cond, axis)[0]:
                values += [d[f.format(s)] for f in per]
            out = np.array(values, dtype=float)
    cond._derived[key] = out
    return out


def _compiled(aircraft: Aircraft, cond: FlightCondition, axis: str, n: int, m: int, scaled: bool):
    """One array holding A (n n) and B (n m) by the compiled builder, or ``None`` (see :func:`_pack`)."""
    packed = _pack(cond, axis)
    geo = aircraft.geometry
    length = geo.c if axis == "longitudinal" else geo.b
    if packed is False or type(geo.S) not in _NUMBERS or type(length) not in _NUMBERS:
        return None
    AB = np.empty(n * (n + m))
    if axis == "longitudinal":
        ok = _CMATRICES.lon(packed, m, geo.S, length, scaled, AB)
    else:
        ok = _CMATRICES.lat(packed, m, geo.S, length, n, scaled, AB)
    return AB if ok else None


def _dimensional(aircraft: Aircraft, cond: FlightCondition, axis: str, suffixes):
    if cond.form == "dimensional":
        return _data(cond)
    geo = aircraft.geometry
    if axis == "longitudinal":
        co = cond.coefficients
        CD1 = co["CD"]
        CTx1 = co.get("CTx")
        return CD.longitudinal_scalar(_data(cond), qbar=cond.qbar, S=geo.S, c=geo.c, V=cond.V, CL1=co["CL"],
                                      CD1=CD1, CTx1=CD1 if CTx1 is None else CTx1, Cm1=co["Cm"], CmT1=co["CmT"],
                                      controls=suffixes)
    return CD.lateral_scalar(_data(cond), qbar=cond.qbar, S=geo.S, b=geo.b, V=cond.V, controls=suffixes)


def _fine(A) -> bool:
    """Every entry of the flat list A finite and within MAX_ENTRY (the general path's ``_checked``):
    the 2-norm (``math.hypot``, no overflow) is, which is enough; when it is not, the general path
    decides."""
    return math.hypot(*A) <= MAX_ENTRY


def longitudinal_flat(aircraft: Aircraft, cond: FlightCondition, suffixes):
    """Stability-axis (u, w, q, theta) A (16 floats, row by row) and B (4 m floats), or ``None``.

    ``None`` when the general path must build the model (see the module docstring).
    """
    geo = aircraft.geometry
    if not (_plain(cond) and type(geo.S) in _NUMBERS and type(geo.c) in _NUMBERS):
        return None
    try:
        A, B = CL.longitudinal_matrices_scalar(_dimensional(aircraft, cond, "longitudinal", suffixes),
                                               mass=cond.mass, Iy=cond.stability_inertias()[1], U0=cond.V,
                                               W0=0.0, theta0=cond.gamma0, g=cond.g, controls=suffixes)
    except ArithmeticError:  # a zero pivot: the general path reports it
        return None
    return (A, B) if _fine(A) else None


def lateral_flat(aircraft: Aircraft, cond: FlightCondition, suffixes, n):
    """Stability-axis (v, p, r, phi, psi) A and B of the first ``n`` states (4 or 5), flat, or ``None``.

    The psi column of the first four rows is zero (psi enters no equation when the model is built
    from derivatives), so the 4-state model drops nothing.
    """
    geo = aircraft.geometry
    if not (_plain(cond) and type(geo.S) in _NUMBERS and type(geo.b) in _NUMBERS):
        return None
    Ix, Iy, Iz, Ixz = cond.stability_inertias()
    try:
        A, B = CL.lateral_matrices_scalar(_dimensional(aircraft, cond, "lateral", suffixes), mass=cond.mass,
                                          Ix=Ix, Iz=Iz, Ixz=Ixz, U0=cond.V, W0=0.0, theta0=cond.gamma0, g=cond.g,
                                          controls=suffixes)
    except ArithmeticError:
        return None
    if not _fine(A):
        return None
    if n == 4:
        A, B = A[0:4] + A[5:9] + A[10:14] + A[15:19], B[:4 * len(suffixes)]
    return A, B


def scale_state(A, B, n, k, t):
    """(T A T^-1, T B) in place on flat row-major lists, T = diag(1, .., t, .., 1) (t at state k of n states).

    Row k is multiplied by t and column k by 1/t (T^-1's diagonal as an inversion of T computes it),
    in the order the matrix products multiply, so every entry is the one of ``T @ A @ inv(T)``.
    """
    ti = 1.0 / t
    row = k * n
    for j in range(n):
        A[row + j] *= t
        A[j * n + k] *= ti
    m = len(B) // n
    for j in range(k * m, (k + 1) * m):
        B[j] *= t
    return A, B


def model(A, B, states, state_units, inputs, input_units, axes, form, V0, g, name, rho):
    """The LinearModel of flat row-major A (n n) and B (n m) float lists, or ``None`` when an entry is
    not finite (after a change of coordinates; the general path then reports it).

    One array holds both matrices (A and B are read-only views of it); the names are this module's
    tuples (n states, m inputs), so the model is made without repeating LinearModel's checks.
    """
    if not math.isfinite(sum(A) + sum(B)):
        return None
    return _model(np.array(A + B), states, state_units, inputs, input_units, axes, form, V0, g, name, rho)


def _model(AB, states, state_units, inputs, input_units, axes, form, V0, g, name, rho):
    """The LinearModel whose A and B are read-only views of the array AB (A's n n entries, then B's)."""
    n = len(states)
    return LinearModel._trusted(AB[:n * n].reshape(n, n), AB[n * n:].reshape(n, len(inputs)), states, state_units,
                                inputs, input_units, axes, form, V0, g, name, rho)


def longitudinal(aircraft: Aircraft, cond: FlightCondition, form: str, states, state_units):
    """The longitudinal LinearModel of ``cond`` in ``form`` (``"napolitano"`` or ``"stability"``, whose
    change of coordinates from (u, w, q, theta) is diagonal: alpha = w/V), or ``None`` when this path
    does not apply or cannot decide (the general path of :func:`phugoid.longitudinal_model` then builds
    the model, or reports the error).  ``states``, ``state_units``: the form's name tuples.
    """
    if form not in _LON_FAST or cond.form == "matrix" or "longitudinal" not in cond.axes_available:
        return None
    suffixes, names, units = inputs(cond, "longitudinal")
    if _CMATRICES is not None:
        AB = _compiled(aircraft, cond, "longitudinal", 4, len(names), form == "napolitano")
        if AB is not None:
            return _model(AB, states, state_units, names, units, "longitudinal", form, cond.V, cond.g,
                          f"{aircraft.name}/{cond.name}", cond.rho)
    fast = longitudinal_flat(aircraft, cond, suffixes)
    if fast is None:
        return None
    A, B = fast
    V0 = cond.V
    if form == "napolitano":
        if not V0:
            return None
        scale_state(A, B, 4, 1, 1 / V0)
    return model(A, B, states, state_units, names, units, "longitudinal", form, V0, cond.g,
                 f"{aircraft.name}/{cond.name}", cond.rho)


def lateral(aircraft: Aircraft, cond: FlightCondition, form: str, states, state_units):
    """The lateral LinearModel of ``cond`` in ``form`` (``"beta"``, ``"v"`` or ``"fifth"``: diagonal
    changes of coordinates from (v, p, r, phi, psi), beta = v/V), or ``None`` (see :func:`longitudinal`)."""
    if form not in _LAT_FAST or cond.form == "matrix" or "lateral" not in cond.axes_available:
        return None
    suffixes, names, units = inputs(cond, "lateral")
    n = len(states)
    if _CMATRICES is not None:
        AB = _compiled(aircraft, cond, "lateral", n, len(names), form != "v")
        if AB is not None:
            return _model(AB, states, state_units, names, units, "lateral", form, cond.V, cond.g,
                          f"{aircraft.name}/{cond.name}", cond.rho)
    fast = lateral_flat(aircraft, cond, suffixes, n)
    if fast is None:
        return None
    A, B = fast
    V0 = cond.V
    if form != "v":
        if not V0:
            return None
        scale_state(A, B, n, 0, 1 / V0)
    return model(A, B, states, state_units, names, units, "lateral", form, V0, cond.g,
                 f"{aircraft.name}/{cond.name}", cond.rho)


_LON_FAST = frozenset(("napolitano", "stability"))
_LAT_FAST = frozenset(("beta", "v", "fifth"))
