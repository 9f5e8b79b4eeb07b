"""Aerodynamic model for the nonlinear equations of motion.

:class:`AeroModel` gives the force and moment coefficients at any state from
a coefficient build-up about a reference point, optional tables for
nonlinear behaviour (:mod:`phugoid.nonlinear.tables`), and user-supplied
Python callables.  It is built from one flight condition of an aircraft file
by :meth:`AeroModel.from_condition` (or by
:func:`phugoid.nonlinear.model.nonlinear_model`, which also builds the thrust
model of :mod:`phugoid.nonlinear.thrust`).

The build-up
------------
With da = alpha - alpha_ref, dM = M / M_ref - 1, q_hat = q c / (2 V),
alphadot_hat = alpha_dot c / (2 V), p_hat = p_s b / (2 V), r_hat = r_s b / (2 V)::

    C_L = C_L,ref + C_L_alpha da + C_L_u dM + C_L_q q_hat + C_L_alphadot alphadot_hat + sum C_L_d d
    C_D = C_D,ref + C_D_alpha da + C_D_u dM + C_D_q q_hat + sum C_D_d d
    C_m = C_m,ref + C_m_alpha da + C_m_u dM + C_m_q q_hat + C_m_alphadot alphadot_hat + sum C_m_d d
    C_Y = C_Y_beta beta + C_Y_p p_hat + C_Y_r r_hat + sum C_Y_d d     (likewise C_l, C_n)

``reference="condition"`` (default) expands about the file's flight
condition: alpha_ref = alpha0 and C_ref = the trim coefficients C_L1, C_D1,
C_m1, so that the file condition is a trim point of the model with every
control at 0 (controls are deflections from their trim setting) and the
derivatives of the model there are exactly the file's.
``reference="zero"`` expands about alpha = 0 with C_L0, C_D0, C_m0 from the
file (the 747 gives them): controls are then absolute deflections, but the
trim coefficients of the file are not reproduced exactly where the file's
C_L0, C_m0 and C_L1, C_m1 disagree (the 747's do by a few per cent).

The u-derivatives follow Roskam's definition C_X_u = U1 dC_X/du (the loader
converts other definitions); they are applied as a Mach dependence, so at
constant altitude dC/dV = C_u / V_ref, and at another altitude the same
Mach gives the same coefficient (compressibility is what they describe,
Stengel (2014a), "Velocity-dependent derivative definitions").  Dynamic
pressure qbar = rho V^2 / 2 provides the remaining speed dependence (the
2 C_L1 terms of Roskam's Table 5.1).

Axes: lift and drag are normal and opposite to the air-relative velocity
projected on the plane of symmetry (stability axes at the current alpha);
the side force is along body y; rolling and yawing moments are about the
stability axes *of the reference condition* (body axes turned by alpha_ref),
as the file's derivatives are; :class:`phugoid.nonlinear.model.NonlinearModel`
turns them into body axes.  The thrust and its line are those of
:class:`phugoid.nonlinear.thrust.ThrustModel`; the build-up carries only the
thrust pitching-moment terms that its moment arm does not.

Tables and callables
--------------------
``tables={"CL": Table1D(alpha, CL), "CD": Table1D(CL, CD), "Cm":
Table2D(alpha, elevator, Cm)}`` replace, respectively, C_L,ref + C_L_alpha
da; C_D,ref + C_D_alpha da (the polar is evaluated at the static C_L); and
C_m,ref + C_m_alpha da + C_m_de elevator.  The other terms of the build-up
stay.  Tables are linear interpolation, held constant outside their range.
``callables={"Cm": f}`` adds ``f(state)`` to the coefficient, where
``state`` is an :class:`AeroState` (alpha, beta, V, mach, p_hat, q_hat,
r_hat, controls); ``callables={"Cm": (f, "replace")}`` replaces the static
part of the coefficient (every term except alpha_dot) by ``f(state)``.  The
alpha_dot terms are always linear with constant derivatives (the equations
of motion solve them exactly, :mod:`phugoid.core.eom`).

Where the model is valid
------------------------
The build-up is a first-order Taylor expansion of the aerodynamics about the
reference condition.  It is exact for the linearisation there, and good for
excursions over which the derivatives are roughly constant: a few degrees of
angle of attack below the stall, Mach changes of a few hundredths in
transonic flight (more at low speed), small sideslip.  The dependence on
altitude is through density and speed of sound only (no Reynolds number or
aeroelastic change).  The equations of motion themselves are exact
(large angles, speed changes, gravity), so large manoeuvres are right in
their kinematics and only as good as the aerodynamic model in their forces.
:attr:`AeroModel.validity` holds the ranges we regard as valid
(alpha_ref +/- 8 deg, M_ref +/- 0.05 above M 0.6, table ranges where tables
are given); :func:`phugoid.nonlinear.trim.trim` reports a trim outside them.
"""
from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Mapping

from phugoid.errors import ModelError
from phugoid.io.schema import CONTROLS
from phugoid.nonlinear.tables import Table1D, Table2D
from phugoid.nonlinear.thrust import speed_exponent

__all__ = ["AeroModel", "AeroState", "LON_AERO_CONTROLS", "LAT_AERO_CONTROLS", "CONTROL_SUFFIX"]

#: input name -> derivative suffix (``"elevator" -> "de"``)
CONTROL_SUFFIX = {name: s for s, (name, _ax) in CONTROLS.items()}
LON_AERO_CONTROLS = ("elevator", "stabilizer", "flap")
LAT_AERO_CONTROLS = ("aileron", "rudder")
LON_COEFFS = ("CL", "CD", "Cm")
LAT_COEFFS = ("CY", "Cl", "Cn")

#: What a user callable receives: angles [rad], V [m/s], mach [-], normalised
#: rates [-] and ``controls`` (mapping of input name to deflection [rad]).
AeroState = namedtuple("AeroState", "alpha beta V mach p_hat q_hat r_hat controls")


def _frozen(d):
    return MappingProxyType(dict(d or {}))


@dataclass(frozen=True)
class AeroModel:
    """Force and moment coefficients from a build-up, tables and callables.

    Build one with :meth:`from_condition`.  See the module docstring for the
    equations, axes and range of validity.

    Attributes
    ----------
    S [m^2], c [m], b [m] : float
        Reference area, chord and span.
    alpha_ref [rad], V_ref [m/s], mach_ref [-] : float
        Reference point of the expansion.
    ref : mapping
        Reference values C_L,ref, C_D,ref, C_m,ref (C_Y, C_l, C_n are 0).
    derivs : mapping
        ``derivs["CL"]["alpha"]`` ... per rad, per unit normalised rate, per
        unit dM/M_ref (``"u"``) and per unit control (``"elevator"`` ...).
    controls : tuple of str
        Aerodynamic controls the data give (``elevator``, ``stabilizer``,
        ``flap``, ``aileron``, ``rudder``).
    lateral : bool
        Whether lateral-directional derivatives are present.
    tables, callables : mapping
    dCm_thrust_u, dCm_thrust_alpha : float
        Thrust pitching-moment terms not carried by the thrust moment arm
        (so that C_mT_u and C_mT_alpha of the file are reproduced).
    validity : mapping
        ``alpha`` and ``mach`` ranges regarded as valid (see module notes).
    """

    S: float
    c: float
    b: float
    alpha_ref: float
    V_ref: float
    mach_ref: float
    ref: Mapping[str, float]
    derivs: Mapping[str, Mapping[str, float]]
    controls: tuple[str, ...]
    lateral: bool = False
    tables: Mapping = field(default_factory=dict)
    callables: Mapping = field(default_factory=dict, compare=False)
    dCm_thrust_u: float = 0.0
    dCm_thrust_alpha: float = 0.0
    validity: Mapping = field(default_factory=dict)
    reference: str = "condition"

    def __post_init__(self):
        object.__setattr__(self, "ref", _frozen(self.ref))
        object.__setattr__(self, "derivs", _frozen({k: _frozen(v) for k, v in self.derivs.items()}))
        for k, t in dict(self.tables or {}).items():
            if k not in ("CL", "CD", "Cm"):
                raise ModelError(f"unknown table '{k}'; expected CL (of alpha), CD (of CL) or Cm (of alpha, elevator)")
            if k == "Cm" and not isinstance(t, Table2D):
                raise ModelError("table 'Cm' must be a Table2D of (alpha, elevator)")
            if k in ("CL", "CD") and not isinstance(t, Table1D):
                raise ModelError(f"table '{k}' must be a Table1D")
        object.__setattr__(self, "tables", _frozen(self.tables))
        cal = {}
        for k, f in dict(self.callables or {}).items():
            if k not in LON_COEFFS + LAT_COEFFS:
                raise ModelError(f"unknown coefficient '{k}' for a callable; expected one of "
                                 f"{', '.join(LON_COEFFS + LAT_COEFFS)}")
            fn, mode = (f if isinstance(f, tuple) else (f, "add"))
            if mode not in ("add", "replace") or not callable(fn):
                raise ModelError(f"callable for '{k}' must be f or (f, 'add'|'replace')")
            cal[k] = (fn, mode)
        object.__setattr__(self, "callables", _frozen(cal))
        object.__setattr__(self, "validity", _frozen(self.validity))
        # control slopes per coefficient, nonzero only, for the hot loop
        terms = {}
        for k in LON_COEFFS + LAT_COEFFS:
            dk = self.derivs.get(k, {})
            terms[k] = tuple((cn, float(dk[cn])) for cn in self.controls if float(dk.get(cn, 0.0)) != 0.0)
        object.__setattr__(self, "_terms", terms)

    # -- construction -------------------------------------------------------
    @classmethod
    def from_condition(cls, aircraft, condition, *, reference: str = "condition", tables=None,
                       callables=None) -> "AeroModel":
        """The build-up about one flight condition of an aircraft file.

        Parameters
        ----------
        aircraft : Aircraft
        condition : str or FlightCondition
            Must give nondimensional derivatives (form a) with longitudinal data.
        reference : {"condition", "zero"}
            Expansion point, see the module docstring.
        tables : mapping, optional
            ``{"CL": Table1D, "CD": Table1D, "Cm": Table2D}``.
        callables : mapping, optional
            ``{"Cm": f}`` or ``{"Cm": (f, "replace")}``.

        Raises
        ------
        ModelError
            The condition has no nondimensional derivatives (a form-c matrix
            such as the business jet's, or form-b dimensional data), no
            longitudinal data, or ``reference="zero"`` without C_L0.
        """
        cond = condition if not isinstance(condition, str) else aircraft.condition(condition)
        where = f"{aircraft.path or aircraft.name}: condition '{cond.name}'"
        if cond.form == "matrix":
            raise ModelError(f"{where} gives its state matrix directly (form c); a nonlinear model needs "
                             f"nondimensional derivatives, which this condition does not have")
        if cond.form != "nondimensional":
            raise ModelError(f"{where} gives dimensional derivatives (form b); the nonlinear model is built "
                             f"from nondimensional derivatives (form a) only")
        if "longitudinal" not in cond.axes_available:
            raise ModelError(f"{where} has no longitudinal derivatives; a nonlinear model needs them")
        if reference not in ("condition", "zero"):
            raise ModelError(f"reference must be 'condition' or 'zero', got {reference!r}")
        d, co = cond.derivatives, cond.coefficients
        geo = aircraft.geometry
        if reference == "condition":
            a_ref = cond.alpha0
            ref = {"CL": co["CL"], "CD": co["CD"], "Cm": co.get("Cm", 0.0)}
        else:
            if "CL0" not in d:
                raise ModelError(f"{where}: reference='zero' needs 'CL0' in [nondimensional]")
            a_ref = 0.0
            ref = {"CL": d["CL0"], "CD": d.get("CD0", co["CD"]), "Cm": d.get("Cm0", 0.0)}
        ctrl = [name for s, (name, ax) in CONTROLS.items() if name != "throttle"
                and any(f"{c}_{s}" in d for c in (LON_COEFFS if ax == "longitudinal" else LAT_COEFFS))]
        lateral = "lateral" in cond.axes_available
        derivs = {}
        for k in LON_COEFFS:
            derivs[k] = {"alpha": d.get(f"{k}_alpha", 0.0), "u": d.get(f"{k}_u", 0.0),
                         "q": d.get(f"{k}_q", 0.0), "alphadot": d.get(f"{k}_alphadot", 0.0)}
            for name in ctrl:
                if name in LON_AERO_CONTROLS:
                    derivs[k][name] = d.get(f"{k}_{CONTROL_SUFFIX[name]}", 0.0)
        for k in LAT_COEFFS:
            derivs[k] = {"beta": d.get(f"{k}_beta", 0.0), "p": d.get(f"{k}_p", 0.0), "r": d.get(f"{k}_r", 0.0)}
            for name in ctrl:
                if name in LAT_AERO_CONTROLS:
                    derivs[k][name] = d.get(f"{k}_{CONTROL_SUFFIX[name]}", 0.0)
        mach = cond.mach if math.isfinite(cond.mach) else 1.0
        # thrust moment terms beyond the moment arm (ThrustModel.from_condition)
        CTx1 = float(co.get("CTx", co["CD"]))
        CmT1 = float(co.get("CmT", 0.0))
        nV = speed_exponent(CTx1, d.get("CTx_u", -2 * CTx1))
        dCmT_u = d.get("CmT_u", 0.0) + (2.0 - nV) * CmT1 if CmT1 else d.get("CmT_u", 0.0)
        validity = {"alpha": (cond.alpha0 - math.radians(8.0), cond.alpha0 + math.radians(8.0)),
                    "mach": (max(mach - 0.05, 0.0), mach + 0.05) if mach > 0.6 else (0.0, 0.7)}
        tables = dict(tables or {})
        if "CL" in tables:
            lo, hi = tables["CL"].range
            validity["alpha"] = (lo, hi)
        return cls(S=geo.S, c=geo.c, b=geo.b if math.isfinite(geo.b) else 1.0, alpha_ref=a_ref,
                   V_ref=cond.V, mach_ref=mach, ref=ref, derivs=derivs, controls=tuple(ctrl),
                   lateral=lateral, tables=tables, callables=callables or {},
                   dCm_thrust_u=float(dCmT_u), dCm_thrust_alpha=float(d.get("CmT_alpha", 0.0)),
                   validity=validity, reference=reference)

    def with_tables(self, **tables) -> "AeroModel":
        """A new model with tables added or replaced (``CL=Table1D(...)``)."""
        return replace(self, tables={**dict(self.tables), **tables})

    def with_callable(self, coefficient: str, function, mode: str = "add") -> "AeroModel":
        """A new model with a user callable for ``coefficient`` (``mode`` 'add' or 'replace')."""
        return replace(self, callables={**dict(self.callables), coefficient: (function, mode)})

    # -- evaluation ---------------------------------------------------------
    @property
    def alphadot_derivatives(self) -> tuple[float, float, float]:
        """(C_L_alphadot, C_D_alphadot, C_m_alphadot) per unit alpha_dot c/(2V)."""
        dv = self.derivs
        return (float(dv["CL"]["alphadot"]), float(dv["CD"].get("alphadot", 0.0)),
                float(dv["Cm"]["alphadot"]))

    def longitudinal(self, alpha, mach, q_hat, controls, *, V=None, beta=0.0, p_hat=0.0, r_hat=0.0):
        """(C_L, C_D, C_m) without the alpha_dot terms.

        Parameters
        ----------
        alpha : float or array
            Angle of attack of the body x axis [rad].
        mach : float or array
            Mach number [-].
        q_hat : float or array
            q c / (2 V) [-].
        controls : mapping
            Input name -> deflection [rad] (missing controls are 0).
        V, beta, p_hat, r_hat :
            Passed to user callables only.
        """
        dv, ref, tab = self.derivs, self.ref, self.tables
        da = alpha - self.alpha_ref
        dM = mach / self.mach_ref - 1.0
        cl, cd, cm = dv["CL"], dv["CD"], dv["Cm"]
        CL = tab["CL"](alpha) if "CL" in tab else ref["CL"] + cl["alpha"] * da
        CL = CL + cl["u"] * dM + cl["q"] * q_hat
        for name, s in self._terms["CL"]:
            CL = CL + s * controls.get(name, 0.0)
        if "CD" in tab:
            CD = tab["CD"](CL)
        else:
            CD = ref["CD"] + cd["alpha"] * da
        CD = CD + cd["u"] * dM + cd["q"] * q_hat
        for name, s in self._terms["CD"]:
            CD = CD + s * controls.get(name, 0.0)
        if "Cm" in tab:
            Cm = tab["Cm"](alpha, controls.get("elevator", 0.0))
            terms = [(n, s) for n, s in self._terms["Cm"] if n != "elevator"]
        else:
            Cm = ref["Cm"] + cm["alpha"] * da
            terms = self._terms["Cm"]
        Cm = Cm + cm["u"] * dM + cm["q"] * q_hat + self.dCm_thrust_u * dM + self.dCm_thrust_alpha * da
        for name, s in terms:
            Cm = Cm + s * controls.get(name, 0.0)
        if self.callables:
            st = AeroState(alpha, beta, V, mach, p_hat, q_hat, r_hat, controls)
            out = []
            for k, val in (("CL", CL), ("CD", CD), ("Cm", Cm)):
                if k in self.callables:
                    fn, mode = self.callables[k]
                    val = fn(st) if mode == "replace" else val + fn(st)
                out.append(val)
            CL, CD, Cm = out
        return CL, CD, Cm

    def lateral_coefficients(self, beta, p_hat, r_hat, controls, *, alpha=0.0, V=None, mach=None, q_hat=0.0):
        """(C_Y, C_l, C_n): body-y side force, rolling and yawing moments about the
        reference stability axes.

        Parameters
        ----------
        beta : float or array
            Sideslip [rad].
        p_hat, r_hat : float or array
            p_s b/(2V), r_s b/(2V), rates about the reference stability axes [-].
        controls : mapping
            Input name -> deflection [rad].
        """
        out = []
        dv = self.derivs
        for k in LAT_COEFFS:
            dk = dv[k]
            val = dk["beta"] * beta + dk["p"] * p_hat + dk["r"] * r_hat
            for name, s in self._terms[k]:
                val = val + s * controls.get(name, 0.0)
            out.append(val)
        if self.callables:
            st = AeroState(alpha, beta, V, mach, p_hat, q_hat, r_hat, controls)
            for i, k in enumerate(LAT_COEFFS):
                if k in self.callables:
                    fn, mode = self.callables[k]
                    out[i] = fn(st) if mode == "replace" else out[i] + fn(st)
        return tuple(out)

    def longitudinal_partials(self, alpha, V, a, q, controls) -> dict:
        """Partial derivatives of (C_L, C_D, C_m) for Stengel's analytic Jacobians.

        Parameters
        ----------
        alpha [rad], V [m/s], a (speed of sound) [m/s], q [rad/s] : float
        controls : mapping of input name to deflection [rad]

        Returns
        -------
        dict
            ``out["CL"] = {"C": value, "alpha": dC/dalpha [1/rad], "V": dC/dV
            [s/m], "q": dC/dq [s/rad], "<control>": dC/d(control) [1/rad]}``,
            likewise ``"CD"`` and ``"Cm"``.

        Notes
        -----
        Analytic for the build-up and tables (Stengel (2012): C_L_V =
        dC_L/dV = C_L_M / a, C_L_q = (c / 2V) C_L_qhat, "Pitch-rate
        derivative definitions"); central differences of the whole
        coefficient function when user callables are present.
        """
        c = self.c
        mach = V / a
        q_hat = q * c / (2.0 * V)
        if self.callables:
            return self._numerical_partials(alpha, V, a, q, controls)
        dv, tab = self.derivs, self.tables
        CL, CD, Cm = self.longitudinal(alpha, mach, q_hat, controls, V=V)
        cl, cd, cm = dv["CL"], dv["CD"], dv["Cm"]
        out = {}
        L = {"C": CL, "alpha": tab["CL"].slope(alpha) if "CL" in tab else cl["alpha"],
             "V": cl["u"] / (self.mach_ref * a) - cl["q"] * q_hat / V, "q": cl["q"] * c / (2 * V)}
        for name in self.controls:
            L[name] = float(cl.get(name, 0.0))
        if "CD" in tab:
            k = tab["CD"].slope(CL)
            Dd = {"C": CD, "alpha": k * L["alpha"], "V": k * (cl["u"] / (self.mach_ref * a) - cl["q"] * q_hat / V),
                  "q": k * L["q"]}
            for name in self.controls:
                Dd[name] = k * L[name]
        else:
            Dd = {"C": CD, "alpha": cd["alpha"], "V": 0.0, "q": 0.0}
            for name in self.controls:
                Dd[name] = 0.0
        Dd["V"] += cd["u"] / (self.mach_ref * a) - cd["q"] * q_hat / V
        Dd["q"] += cd["q"] * c / (2 * V)
        for name in self.controls:
            Dd[name] += float(cd.get(name, 0.0))
        M = {"C": Cm, "V": (cm["u"] + self.dCm_thrust_u) / (self.mach_ref * a) - cm["q"] * q_hat / V,
             "q": cm["q"] * c / (2 * V)}
        if "Cm" in tab:
            sa, se = tab["Cm"].slopes(alpha, controls.get("elevator", 0.0))
            M["alpha"] = sa + self.dCm_thrust_alpha
            for name in self.controls:
                M[name] = se if name == "elevator" else float(cm.get(name, 0.0))
        else:
            M["alpha"] = cm["alpha"] + self.dCm_thrust_alpha
            for name in self.controls:
                M[name] = float(cm.get(name, 0.0))
        out["CL"], out["CD"], out["Cm"] = L, Dd, M
        return out

    def _numerical_partials(self, alpha, V, a, q, controls):
        c = self.c

        def f(al=alpha, v=V, qq=q, ctl=controls):
            return self.longitudinal(al, v / a, qq * c / (2 * v), ctl, V=v)

        base = f()
        out = {k: {"C": base[i]} for i, k in enumerate(LON_COEFFS)}
        steps = {"alpha": 1e-5, "V": 1e-5 * V, "q": 1e-5}
        for var, h in steps.items():
            fp = f(**{{"alpha": "al", "V": "v", "q": "qq"}[var]: {"alpha": alpha, "V": V, "q": q}[var] + h})
            fm = f(**{{"alpha": "al", "V": "v", "q": "qq"}[var]: {"alpha": alpha, "V": V, "q": q}[var] - h})
            for i, k in enumerate(LON_COEFFS):
                out[k][var] = (fp[i] - fm[i]) / (2 * h)
        for name in self.controls:
            cp, cm_ = dict(controls), dict(controls)
            cp[name] = cp.get(name, 0.0) + 1e-5
            cm_[name] = cm_.get(name, 0.0) - 1e-5
            fp, fm = f(ctl=cp), f(ctl=cm_)
            for i, k in enumerate(LON_COEFFS):
                out[k][name] = (fp[i] - fm[i]) / 2e-5
        return out
