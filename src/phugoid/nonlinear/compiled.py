"""The nonlinear model as compiled kernels: packing, backend choice and calls.

:func:`pack` turns a :class:`~phugoid.nonlinear.model.NonlinearModel` into
the parameter and table vectors of :mod:`phugoid.core.flight_rhs` (the
equations, with their sources) once per model object; the loops of
:mod:`phugoid.core.flight_loops` (fixed-step RK4, many states, Jacobians,
trim) then run on them, compiled by numba.  What the kernels cannot
represent, a user-supplied Python callable (``callables=`` of the
aerodynamic model, ``thrust_function=``), stays on the Python right-hand
side of :class:`~phugoid.nonlinear.model.NonlinearModel`, and
:func:`resolve` says why.

Backends (``backend=`` of :func:`phugoid.simulate_nonlinear`,
:func:`phugoid.trim`, :func:`phugoid.linearize`, :func:`phugoid.trim_batch`,
:func:`phugoid.linearize_batch`):

``"auto"``
    the compiled kernels when numba is installed, the model has no user
    callable, and either numba is already loaded in the process or the job
    is big enough to repay its start-up (importing numba and loading the
    cached kernels take about half a second, as long as some 20,000
    evaluations of the Python right-hand side: :data:`AUTO_MIN_EVALUATIONS`);
    else the Python right-hand side, except for the straight trim, which then
    runs the same Newton loop uncompiled (:func:`python_kernels`: a fraction
    of a millisecond, and no scipy.optimize to import).  So a one-off trim in
    a fresh process (``phugoid trim``) loads neither numba nor scipy.optimize,
    and a session that has loaded numba uses it throughout;
``"numba"``
    the compiled kernels, or an error saying why not;
``"numpy"``
    the Python right-hand side (the reference the compiled kernels are
    tested against: equal to rounding, 1e-10 relative over a simulation).
"""
from __future__ import annotations

import math
import sys

import numpy as np

from phugoid.core import flight_rhs as K
from phugoid.core.flight_loops import kernels
from phugoid.errors import DataError, ModelError

__all__ = ["pack", "resolve", "python_kernels", "BACKENDS", "FORM_CODES", "AUTO_MIN_EVALUATIONS"]

BACKENDS = ("auto", "numba", "numpy")
#: right-hand-side evaluations from which ``"auto"`` loads numba when it is not loaded yet
AUTO_MIN_EVALUATIONS = 20000
FORM_CODES = {"body": K.BODY, "body6": K.BODY6, "hybrid": K.HYBRID, "hybrid6": K.HYBRID6, "full": K.FULL}
_SLOTS = ("elevator", "stabilizer", "flap", "throttle", "aileron", "rudder")


def _why_not(model) -> str:
    if model.aero.callables:
        return f"the aerodynamic model has user callables ({', '.join(model.aero.callables)})"
    if model.thrust.function is not None:
        return "the thrust law is a user function"
    return ""


def _inv(v: float) -> float:
    return 1.0 / v if v != 0.0 else math.inf


def pack(model):
    """(P, tab) of a model for :mod:`phugoid.core.flight_rhs`, or None when it has user callables.

    Built once per model object (the model is frozen) and kept on it.
    """
    got = model.__dict__.get("_kpack")
    if got is not None:
        return got[0]
    if _why_not(model):
        object.__setattr__(model, "_kpack", (None,))
        return None
    ae, th = model.aero, model.thrust
    P = np.zeros(K.NPAR)
    dv, ref = ae.derivs, ae.ref
    cl, cd, cm = dv["CL"], dv["CD"], dv["Cm"]
    CLad, CDad, Cmad = ae.alphadot_derivatives
    csa, ssa = model._cs
    vals = {K.S: ae.S, K.CBAR: ae.c, K.SPAN: ae.b, K.MASS: model.mass, K.GRAV: model.g, K.IX: model.Ix,
            K.IY: model.Iy, K.IZ: model.Iz, K.IXZ: model.Ixz, K.CSA: csa, K.SSA: ssa, K.ALPHA_REF: ae.alpha_ref,
            K.MACH_REF: ae.mach_ref, K.RHO_REF: model.rho_ref, K.A_REF: model.a_ref,
            K.CL_REF: ref["CL"], K.CD_REF: ref["CD"], K.CM_REF: ref["Cm"],
            K.CL_AL: cl.get("alpha", 0.0), K.CL_U: cl.get("u", 0.0), K.CL_Q: cl.get("q", 0.0), K.CL_AD: CLad,
            K.CD_AL: cd.get("alpha", 0.0), K.CD_U: cd.get("u", 0.0), K.CD_Q: cd.get("q", 0.0), K.CD_AD: CDad,
            K.CM_AL: cm.get("alpha", 0.0), K.CM_U: cm.get("u", 0.0), K.CM_Q: cm.get("q", 0.0), K.CM_AD: Cmad,
            K.DCMT_U: ae.dCm_thrust_u, K.DCMT_AL: ae.dCm_thrust_alpha,
            K.T_PER: th.T_per_throttle, K.T_VREF: th.V_ref, K.T_RHOREF: th.rho_ref, K.T_NV: th.velocity_exponent,
            K.T_NRHO: th.density_exponent, K.T_INC: th.incidence, K.T_CI: math.cos(th.incidence),
            K.T_SI: math.sin(th.incidence), K.T_ARM: th.moment_arm}
    for base, coef in ((K.CL_E, cl), (K.CD_E, cd), (K.CM_E, cm)):
        for j, name in enumerate(("elevator", "stabilizer", "flap")):
            vals[base + j] = float(coef.get(name, 0.0)) if name in ae.controls else 0.0
    if ae.lateral:
        vals[K.LATERAL] = 1.0
        for base, key in ((K.CY_B, "CY"), (K.CR_B, "Cl"), (K.CN_B, "Cn")):
            d = dv[key]
            vals[base], vals[base + 1], vals[base + 2] = d.get("beta", 0.0), d.get("p", 0.0), d.get("r", 0.0)
        for base, key in ((K.CY_A, "CY"), (K.CR_A, "Cl"), (K.CN_A, "Cn")):
            d = dv[key]
            for j, name in enumerate(("aileron", "rudder")):
                vals[base + j] = float(d.get(name, 0.0)) if name in ae.controls else 0.0
    parts = []

    def put(arr):
        off = sum(p.size for p in parts)
        parts.append(np.ascontiguousarray(arr, dtype=float).ravel())
        return float(off)

    if model.atm_h is not None:
        h = model.atm_h
        vals.update({K.ATM_ON: 1.0, K.ATM_H0: float(h[0]), K.ATM_DH: float(h[1] - h[0]), K.ATM_N: float(h.size),
                     K.ATM_RHO: put(model.atm_rho), K.ATM_A: put(model.atm_a)})
    tabs = ae.tables
    for key, on, ox, oy, n in (("CL", K.TCL_ON, K.TCL_X, K.TCL_Y, K.TCL_N),
                               ("CD", K.TCD_ON, K.TCD_X, K.TCD_Y, K.TCD_N)):
        if key in tabs:
            vals.update({on: 1.0, ox: put(tabs[key].x), oy: put(tabs[key].y), n: float(tabs[key].x.size)})
    if "Cm" in tabs:
        t2 = tabs["Cm"]
        vals.update({K.TCM_ON: 1.0, K.TCM_X: put(t2.x), K.TCM_NX: float(t2.x.size), K.TCM_Y: put(t2.y),
                     K.TCM_NY: float(t2.y.size), K.TCM_Z: put(t2.z)})
    for base, names in ((K.U_LON, model.inputs_for("hybrid")), (K.U_FULL, model.inputs)):
        for j, name in enumerate(_SLOTS):
            vals[base + j] = float(names.index(name)) if name in names else -1.0
    vals.update({K.INV_MASS: _inv(model.mass), K.INV_IY: _inv(model.Iy),
                 K.INV_GM: _inv(model.Ix * model.Iz - model.Ixz * model.Ixz), K.INV_MACH_REF: _inv(ae.mach_ref),
                 K.INV_T_VREF: _inv(th.V_ref), K.INV_T_RHOREF: _inv(th.rho_ref)})
    if model.atm_h is not None:
        vals[K.INV_ATM_DH] = _inv(vals[K.ATM_DH])
    for k, v in vals.items():
        P[k] = float(v)
    tab = np.concatenate(parts) if parts else np.zeros(1)
    P.setflags(write=False)
    tab.setflags(write=False)
    object.__setattr__(model, "_kpack", ((P, tab),))
    return P, tab


def resolve(model, backend: str, evaluations: float = math.inf):
    """(kernels, P, tab, reason): the compiled kernels of ``model``, or (None, None, None, why not).

    ``evaluations``: about how many right-hand-side evaluations the job needs (for ``"auto"``).

    Raises
    ------
    ModelError
        An unknown backend, or ``"numba"`` for a model with user callables.
    DataError
        ``"numba"`` without numba installed.
    """
    if backend not in BACKENDS:
        raise ModelError(f"unknown backend {backend!r}; expected one of {', '.join(BACKENDS)}")
    if backend == "numpy":
        return None, None, None, "backend 'numpy' asked for"
    if backend == "auto" and evaluations < AUTO_MIN_EVALUATIONS and sys.modules.get("numba") is None:
        return None, None, None, (f"backend 'auto': a small job (about {evaluations:.0f} evaluations) and numba "
                                  f"not loaded yet")
    pk = pack(model)
    if pk is None:
        why = _why_not(model)
        if backend == "numba":
            raise ModelError(f"{model.name}: backend 'numba' cannot compile this model: {why}; use backend='auto' "
                             f"(the Python right-hand side) or 'numpy'")
        return None, None, None, why
    try:
        kern = kernels("numba")
    except ImportError:
        if backend == "numba":
            raise DataError("backend 'numba' needs numba: pip install 'phugoid[fast]'") from None
        return None, None, None, "numba is not installed"
    return kern, pk[0], pk[1], ""


def python_kernels(model):
    """(kernels, P, tab): the loops of :mod:`phugoid.core.flight_loops` as Python functions, or None
    for a model with user callables."""
    pk = pack(model)
    return None if pk is None else (kernels("numpy"), pk[0], pk[1])


def altitude_error(model, h: float):
    """Raise the ModelError of ``NonlinearModel.air`` for an altitude outside its table."""
    model.air(float(h))
    raise ModelError(f"{model.source or model.name}, condition '{model.condition_name}': altitude {h:.6g} m "
                     f"is outside the atmosphere table of the model")
