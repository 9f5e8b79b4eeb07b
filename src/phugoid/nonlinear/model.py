"""The nonlinear flight model of an aircraft: state derivatives in five forms.

:func:`nonlinear_model` builds a :class:`NonlinearModel` (mass, inertias,
the aerodynamic model of :mod:`phugoid.nonlinear.aero`, the thrust model of
:mod:`phugoid.nonlinear.thrust`, and the standard atmosphere varying with
altitude) from a flight condition of an aircraft file.  The forces and
moments are this module's; the equations of motion they drive are the plain
functions of :mod:`phugoid.core.eom`.  The state derivative is available in
five forms:

=========  ==============================================  ===============================
form       states                                          equations
=========  ==============================================  ===============================
body       u, w, q, theta                                  Stengel (2012), 4th order
body6      u, w, q, theta, x, z (z down)                   Stengel (2012), 6th order
hybrid     V, gamma, q, alpha                              Stengel (2012), hybrid
hybrid6    V, gamma, q, alpha, x, h (h up)                 hybrid with range, height
full       u, v, w, x, y, z, p, q, r, phi, theta, psi      Stengel (2014b), 12 states, I_xz
=========  ==============================================  ===============================

The 4-state forms hold the altitude fixed (density and speed of sound of the
trim altitude, as the linear models assume); the others follow the altitude
state through the atmosphere of the aircraft file (``us1976`` or
``ardc1959``), scaled so that the file's dynamic pressure is reproduced
exactly at the file's condition.  A steady uniform wind (earth axes) enters
every form through the air-relative velocity.

Trim is :mod:`phugoid.nonlinear.trim`, linearisation
:mod:`phugoid.nonlinear.linearize`, time responses
:mod:`phugoid.nonlinear.simulate` (scipy's ``solve_ivp`` methods, the
ODE-solver families of Stengel (2014b), or a fixed-step RK4).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Mapping

import numpy as np

from phugoid.core import eom
from phugoid.core.atmosphere import atmosphere
from phugoid.errors import ModelError
from phugoid.nonlinear.aero import LAT_AERO_CONTROLS, LON_AERO_CONTROLS, AeroModel
from phugoid.nonlinear.thrust import ThrustModel

__all__ = ["NonlinearModel", "nonlinear_model", "FORMS", "METHODS"]

FORMS: dict[str, tuple[str, ...]] = {
    "body": ("u", "w", "q", "theta"),
    "body6": ("u", "w", "q", "theta", "x", "z"),
    "hybrid": ("V", "gamma", "q", "alpha"),
    "hybrid6": ("V", "gamma", "q", "alpha", "x", "h"),
    "full": ("u", "v", "w", "x", "y", "z", "p", "q", "r", "phi", "theta", "psi"),
}
UNITS = {"u": "m/s", "v": "m/s", "w": "m/s", "V": "m/s", "q": "rad/s", "p": "rad/s", "r": "rad/s",
         "theta": "rad", "phi": "rad", "psi": "rad", "alpha": "rad", "gamma": "rad", "beta": "rad",
         "x": "m", "y": "m", "z": "m", "h": "m"}
#: earth-axis wind components each form accepts (x north/forward, y east, z down) [m/s]
WIND = {"body": ("wind_x", "wind_z"), "body6": ("wind_x", "wind_z"), "hybrid": ("wind_x", "wind_z"),
        "hybrid6": ("wind_x", "wind_z"), "full": ("wind_x", "wind_y", "wind_z")}
METHODS = ("RK45", "DOP853", "LSODA", "BDF", "Radau", "RK23", "RK4")


def _split(x):
    """Components of the last axis: Python floats for a 1-D array, arrays otherwise."""
    if isinstance(x, np.ndarray) and x.ndim == 1:
        return x.tolist()
    if isinstance(x, (list, tuple)):
        return [float(v) for v in x]
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        return x.tolist()
    return [x[..., i] for i in range(x.shape[-1])]


def _join(parts, scalar):
    if scalar:
        return np.array(parts, dtype=float)
    return np.stack(np.broadcast_arrays(*[np.asarray(p, dtype=float) for p in parts]), axis=-1)


def _is_single(x) -> bool:
    return isinstance(x, (list, tuple)) or (isinstance(x, np.ndarray) and x.ndim == 1)


@dataclass(frozen=True)
class NonlinearModel:
    """A nonlinear rigid-body flight model of one aircraft (SI units, radians).

    Build one with :func:`nonlinear_model`.  Call :meth:`f` (or
    :meth:`f_hybrid`, :meth:`f_body`, :meth:`f_full`) for the state
    derivative; all accept one state (1-D arrays, fast scalar path) or
    stacked states of shape (..., n) for batched evaluation.

    Attributes
    ----------
    name : str
        ``aircraft/condition``.
    aero : AeroModel
    thrust : ThrustModel
    mass [kg], g [m/s^2] : float
    Ix, Iy, Iz, Ixz : float
        Body-axis inertias [kg m^2].
    alpha_s : float
        Angle of the reference stability axes (the file condition's alpha0)
        to the body x axis [rad]; the lateral moments and rates of the
        aerodynamic model are about these axes.
    h_ref [m], V_ref [m/s], rho_ref [kg/m^3], a_ref [m/s], gamma_ref [rad] : float
        The file condition.
    inputs : tuple of str
        Controls: the aerodynamic controls with data and ``throttle``.
    control_limits : mapping
        Input name -> (min, max) [rad; throttle -] used by trim.
    atmosphere : str
    aircraft_name, condition_name : str
    source : str
        The aircraft file (or the aircraft's name), for messages.
    """

    name: str
    aero: AeroModel
    thrust: ThrustModel
    mass: float
    g: float
    Ix: float
    Iy: float
    Iz: float
    Ixz: float
    alpha_s: float
    h_ref: float
    V_ref: float
    rho_ref: float
    a_ref: float
    gamma_ref: float
    inputs: tuple[str, ...]
    control_limits: Mapping = field(default_factory=dict)
    atmosphere: str = "us1976"
    atm_h: np.ndarray = field(default=None, repr=False, compare=False)
    atm_rho: np.ndarray = field(default=None, repr=False, compare=False)
    atm_a: np.ndarray = field(default=None, repr=False, compare=False)
    aircraft_name: str = ""
    condition_name: str = ""
    source: str = ""

    def __post_init__(self):
        object.__setattr__(self, "control_limits", MappingProxyType(dict(self.control_limits)))
        object.__setattr__(self, "inputs", tuple(self.inputs))
        csa, ssa = math.cos(self.alpha_s), math.sin(self.alpha_s)
        object.__setattr__(self, "_cs", (csa, ssa))
        lon = tuple(i for i in self.inputs if i in LON_AERO_CONTROLS or i == "throttle")
        object.__setattr__(self, "_inputs_of", {"lon": lon, "full": self.inputs})
        object.__setattr__(self, "_input_units_of", {k: tuple("-" if i == "throttle" else "rad" for i in v)
                                                     for k, v in self._inputs_of.items()})
        object.__setattr__(self, "_input_index", {k: np.array([self.inputs.index(i) for i in v], dtype=np.intp)
                                                  for k, v in self._inputs_of.items()})
        if self.atm_h is not None:      # uniform grid: O(1) lookup for one altitude
            h = self.atm_h
            object.__setattr__(self, "_atm_fast", (float(h[0]), float(h[1] - h[0]), h.size,
                                                   self.atm_rho.tolist(), self.atm_a.tolist()))

    # -- bookkeeping ------------------------------------------------------------
    @property
    def lateral(self) -> bool:
        """Whether the aerodynamic model has lateral-directional derivatives."""
        return self.aero.lateral

    def states(self, form: str) -> tuple[str, ...]:
        """State names of a form."""
        if form not in FORMS:
            raise ModelError(f"unknown form '{form}'; expected one of {', '.join(FORMS)}")
        return FORMS[form]

    def inputs_for(self, form: str) -> tuple[str, ...]:
        """Inputs of a form: the longitudinal controls and throttle, or all for ``full``."""
        if form not in FORMS:
            self.states(form)
        return self._inputs_of["full" if form == "full" else "lon"]

    def input_units(self, form: str) -> tuple[str, ...]:
        """Units of :meth:`inputs_for` (``rad``; ``-`` for throttle)."""
        if form not in FORMS:
            self.states(form)
        return self._input_units_of["full" if form == "full" else "lon"]

    def air(self, h):
        """(rho [kg/m^3], a [m/s]) at altitude h [m]; the reference values for ``None``."""
        if h is None:
            return self.rho_ref, self.a_ref
        if self.atm_h is None:
            return self.rho_ref, self.a_ref
        if isinstance(h, float):
            h0, dh, n, rl, al = self._atm_fast
            k = (h - h0) / dh
            if not (0.0 <= k <= n - 1):     # also refuses nan
                raise ModelError(f"{self.source}, condition '{self.condition_name}': altitude {h:.6g} m is "
                                 f"outside the atmosphere table of the model ({self.atm_h[0]:.0f} m to "
                                 f"{self.atm_h[-1]:.0f} m)")
            i = int(k)
            if i >= n - 1:
                i = n - 2
            f = k - i
            return ((rl[i] + f * (rl[i + 1] - rl[i])) * self.rho_ref,
                    (al[i] + f * (al[i + 1] - al[i])) * self.a_ref)
        h = np.asarray(h, dtype=float)
        if not np.all((h >= self.atm_h[0]) & (h <= self.atm_h[-1])):
            raise ModelError(f"{self.source}, condition '{self.condition_name}': altitude outside the "
                             f"atmosphere table of the model ({self.atm_h[0]:.0f} m to {self.atm_h[-1]:.0f} m)")
        return np.interp(h, self.atm_h, self.atm_rho) * self.rho_ref, np.interp(h, self.atm_h, self.atm_a) * self.a_ref

    # -- forces -------------------------------------------------------------
    def longitudinal_forces(self, V, alpha, q, controls, rho, a):
        """Thrust, drag, lift [N], pitching moment [N m] and the alpha_dot sensitivities.

        Parameters
        ----------
        V : float or array
            Airspeed [m/s].
        alpha : float or array
            Angle of attack [rad].
        q : float or array
            Pitch rate [rad/s].
        controls : mapping
            Input name -> value [rad; throttle -].
        rho, a : float or array
            Density [kg/m^3] and speed of sound [m/s].

        Returns
        -------
        tuple
            (T, D, L, M, D_ad, L_ad, M_ad): forces [N], moment [N m], and drag,
            lift [N s/rad] and moment [N m s/rad] per unit alpha_dot.
        """
        ae = self.aero
        qS = 0.5 * rho * V * V * ae.S
        mach = V / a
        c = ae.c
        CL, CD, Cm = ae.longitudinal(alpha, mach, q * c / (2.0 * V), controls, V=V)
        T = self.thrust.thrust(controls.get("throttle", 0.0), V, rho, mach)
        M = qS * c * Cm
        if self.thrust.moment_arm != 0.0:
            M = M + T * self.thrust.moment_arm
        k = qS * c / (2.0 * V)
        CLad, CDad, Cmad = ae.alphadot_derivatives
        return T, qS * CD, qS * CL, M, k * CDad, k * CLad, k * c * Cmad

    def _body_forces_lon(self, Va, alpha, q, ctl, rho, a):
        T, D, L, M, Dad, Lad, Mad = self.longitudinal_forces(Va, alpha, q, ctl, rho, a)
        m = eom._ns(alpha)
        ca, sa = m.cos(alpha), m.sin(alpha)
        i = self.thrust.incidence
        ci, si = math.cos(i), math.sin(i)
        X = T * ci - D * ca + L * sa
        Z = -T * si - D * sa - L * ca
        X_ad = -Dad * ca + Lad * sa
        Z_ad = -Dad * sa - Lad * ca
        return X, Z, M, X_ad, Z_ad, Mad

    # -- state derivatives ------------------------------------------------------
    def f(self, form: str, x, u, wind=None, *, h=None):
        """State derivative of a form (see the module table).

        Parameters
        ----------
        form : str
        x : array_like, shape (..., n)
            State [SI, rad].
        u : array_like, shape (..., m)
            Inputs in the order of :meth:`inputs_for` [rad; throttle -].
        wind : array_like, shape (..., 2) or (..., 3), optional
            Earth-axis wind velocity (x forward/north, [y east,] z down) [m/s].
        h : float or array, optional
            Altitude of the 4-state forms [m]; the file condition's by default.
        """
        if form == "hybrid" or form == "hybrid6":
            return self.f_hybrid(x, u, wind, h=h)
        if form == "body" or form == "body6":
            return self.f_body(x, u, wind, h=h)
        if form == "full":
            return self.f_full(x, u, wind)
        raise ModelError(f"unknown form '{form}'; expected one of {', '.join(FORMS)}")

    def _controls(self, u, names):
        vals = _split(u) if len(names) else []
        return dict(zip(names, vals))

    def f_hybrid(self, x, u, wind=None, *, h=None):
        """Hybrid (V, gamma, q, alpha[, x, h]) state derivative; see :meth:`f`."""
        xs = _split(x)
        V, gam, q, alpha = xs[:4]
        six = len(xs) == 6
        rho, a = self.air(xs[5] if six else h)
        ctl = self._controls(u, self.inputs_for("hybrid"))
        eps = 0.0
        Va, aa = V, alpha
        if wind is not None:
            wx, wz = _split(wind)
            m = eom._ns(gam, V)
            sg, cg = m.sin(gam), m.cos(gam)
            Wt = wx * cg - wz * sg
            Wn = wx * sg + wz * cg
            Va = m.sqrt((V - Wt) ** 2 + Wn * Wn)
            eps = m.atan2(Wn, V - Wt)
            aa = alpha - eps
        T, D, L, M, Dad, Lad, Mad = self.longitudinal_forces(Va, aa, q, ctl, rho, a)
        out = eom.hybrid_longitudinal(V, gam, q, alpha, T, D, L, M, mass=self.mass, Iy=self.Iy, g=self.g,
                                      thrust_incidence=self.thrust.incidence, D_ad=Dad, L_ad=Lad, M_ad=Mad,
                                      eps=eps, V_air=None if wind is None else Va)
        return _join(out if six else out[:4], _is_single(x))

    def f_body(self, x, u, wind=None, *, h=None):
        """Body-axis (u, w, q, theta[, x, z]) state derivative; see :meth:`f`."""
        xs = _split(x)
        ub, wb, q, th = xs[:4]
        six = len(xs) == 6
        rho, a = self.air(-xs[5] if six else h)
        ctl = self._controls(u, self.inputs_for("body"))
        m = eom._ns(ub, wb, th)
        ua, wa = ub, wb
        if wind is not None:
            wx, wz = _split(wind)
            st, ct = m.sin(th), m.cos(th)
            ua = ub - (wx * ct - wz * st)
            wa = wb - (wx * st + wz * ct)
        Va = m.sqrt(ua * ua + wa * wa)
        alpha = m.atan2(wa, ua)
        X, Z, M, X_ad, Z_ad, M_ad = self._body_forces_lon(Va, alpha, q, ctl, rho, a)
        air = {} if wind is None else {"u_air": ua, "w_air": wa}
        out = eom.body_longitudinal(ub, wb, q, th, X, Z, M, mass=self.mass, Iy=self.Iy, g=self.g,
                                    X_ad=X_ad, Z_ad=Z_ad, M_ad=M_ad, **air)
        return _join(out if six else out[:4], _is_single(x))

    def f_full(self, x, u, wind=None):
        """12-state (u, v, w, x, y, z, p, q, r, phi, theta, psi) derivative; see :meth:`f`."""
        ub, vb, wb, _x, _y, z, p, q, r, phi, th, psi = _split(x)
        rho, a = self.air(-z)
        ctl = self._controls(u, self.inputs)
        m = eom._ns(ub, vb, wb, phi, th)
        ua, va, wa = ub, vb, wb
        if wind is not None:
            wn, we, wd = _split(wind)
            H = eom.body_to_earth(phi, th, psi)
            ua = ub - (H[..., 0, 0] * wn + H[..., 1, 0] * we + H[..., 2, 0] * wd)
            va = vb - (H[..., 0, 1] * wn + H[..., 1, 1] * we + H[..., 2, 1] * wd)
            wa = wb - (H[..., 0, 2] * wn + H[..., 1, 2] * we + H[..., 2, 2] * wd)
            if m is math:
                ua, va, wa = float(ua), float(va), float(wa)
        Va = m.sqrt(ua * ua + va * va + wa * wa)
        alpha = m.atan2(wa, ua)
        beta = m.asin(va / Va)
        X, Z, M, X_ad, Z_ad, M_ad = self._body_forces_lon(Va, alpha, q, ctl, rho, a)
        Y = 0.0
        Lb = 0.0
        Nb = 0.0
        ae = self.aero
        if ae.lateral:
            csa, ssa = self._cs
            ps = p * csa + r * ssa
            rs = -p * ssa + r * csa
            k = ae.b / (2.0 * Va)
            CY, Cl, Cn = ae.lateral_coefficients(beta, ps * k, rs * k, ctl, alpha=alpha, V=Va, mach=Va / a,
                                                 q_hat=q * ae.c / (2 * Va))
            qS = 0.5 * rho * Va * Va * ae.S
            Y = qS * CY
            Ls, Ns = qS * ae.b * Cl, qS * ae.b * Cn
            Lb = Ls * csa - Ns * ssa
            Nb = Ls * ssa + Ns * csa
        air = {} if wind is None else {"u_air": ua, "v_air": va, "w_air": wa}
        out = eom.rigid_body(ub, vb, wb, p, q, r, phi, th, psi, X, Y, Z, Lb, M, Nb, mass=self.mass, Ix=self.Ix,
                             Iy=self.Iy, Iz=self.Iz, Ixz=self.Ixz, g=self.g, X_ad=X_ad, Z_ad=Z_ad, M_ad=M_ad, **air)
        return _join(out, _is_single(x))

    def side_force(self, x, u):
        """Aerodynamic side force along body y [N] of a 12-state (for turn coordination)."""
        ub, vb, wb, _x, _y, z, p, q, r, phi, th, psi = _split(x)
        if not self.aero.lateral:
            return 0.0 * ub
        rho, a = self.air(-z)
        m = eom._ns(ub, vb, wb)
        Va = m.sqrt(ub * ub + vb * vb + wb * wb)
        beta = m.asin(vb / Va)
        csa, ssa = self._cs
        k = self.aero.b / (2.0 * Va)
        ctl = self._controls(u, self.inputs)
        CY = self.aero.lateral_coefficients(beta, (p * csa + r * ssa) * k, (-p * ssa + r * csa) * k, ctl,
                                            alpha=m.atan2(wb, ub), V=Va, mach=Va / a)[0]
        return 0.5 * rho * Va * Va * self.aero.S * CY

    def with_options(self, **changes) -> "NonlinearModel":
        """A new model with fields replaced (e.g. ``control_limits=...``)."""
        return replace(self, **changes)


# ---------------------------------------------------------------------------
# construction
# ---------------------------------------------------------------------------

DEFAULT_LIMITS = {"elevator": (-math.radians(30), math.radians(30)),
                  "stabilizer": (-math.radians(15), math.radians(15)),
                  "flap": (-math.radians(45), math.radians(45)),
                  "aileron": (-math.radians(30), math.radians(30)),
                  "rudder": (-math.radians(30), math.radians(30))}


def _atmosphere_table(model: str, h_ref: float):
    lo = max(-4900.0, h_ref - 20000.0)
    hi = min(h_ref + 20000.0, 79000.0)
    dh = 25.0
    k0 = int(math.floor((lo - h_ref) / dh))
    k1 = int(math.ceil((hi - h_ref) / dh))
    hs = h_ref + dh * np.arange(k0, k1 + 1)
    hs = hs[(hs >= -5000.0) & (hs <= 80000.0)]
    st = atmosphere(hs, model=model, backend="builtin")
    s0 = atmosphere(h_ref, model=model, backend="builtin")
    rho = np.asarray(st.rho, dtype=float) / float(s0.rho)
    a = np.asarray(st.a, dtype=float) / float(s0.a)
    for arr in (hs, rho, a):
        arr.setflags(write=False)
    return hs, rho, a


def nonlinear_model(aircraft, condition=None, *, reference: str = "condition", tables=None, callables=None,
                    thrust_incidence=None, velocity_exponent=None, density_exponent: float = 0.0,
                    thrust_function=None, throttle_limits=(0.0, math.inf), control_limits=None) -> NonlinearModel:
    """Build the nonlinear model of an aircraft from one flight condition of its file.

    Parameters
    ----------
    aircraft : Aircraft
        From :func:`phugoid.load_aircraft`.
    condition : str or FlightCondition, optional
        The condition whose derivatives define the aerodynamic model (and the
        reference point of the build-up); the only one if omitted.
    reference : {"condition", "zero"}
        Expansion point of the coefficient build-up (:mod:`phugoid.nonlinear.aero`).
    tables, callables : mapping, optional
        Nonlinear tables and user callables (:class:`~phugoid.nonlinear.aero.AeroModel`).
    thrust_incidence : float, optional
        Thrust-line angle above the body x axis [rad]; default ``-alpha0``
        (along the reference stability axis, as Roskam's derivatives assume).
    velocity_exponent : float, optional
        Thrust velocity exponent n_V; default from C_Tx_u.
    density_exponent : float
        Thrust density exponent n_rho (default 0).
    thrust_function : callable, optional
        ``f(throttle, V, rho, mach) -> T [N]`` replacing the thrust law.
    throttle_limits : tuple of float
        Throttle range for trim [-].
    control_limits : mapping, optional
        Input name -> (min, max) [rad]; defaults +/- 30 deg for elevator,
        aileron and rudder, +/- 15 deg stabilizer, +/- 45 deg flap.

    Raises
    ------
    ModelError
        The condition has no nondimensional derivatives (e.g. the business
        jet, which publishes only its state matrix), no longitudinal data or
        no mass and pitch inertia.
    """
    cond = condition if (condition is not None and not isinstance(condition, str)) \
        else aircraft.condition(condition)
    aero = AeroModel.from_condition(aircraft, cond, reference=reference, tables=tables, callables=callables)
    thrust = ThrustModel.from_condition(aircraft, cond, incidence=thrust_incidence,
                                        velocity_exponent=velocity_exponent, density_exponent=density_exponent,
                                        throttle_limits=throttle_limits, function=thrust_function,
                                        alpha_ref=cond.alpha0)
    Ix, Iy, Iz, Ixz = cond.body_inertias()
    where = f"{aircraft.path or aircraft.name}: condition '{cond.name}'"
    if not (math.isfinite(cond.mass) and math.isfinite(Iy)):
        raise ModelError(f"{where}: the nonlinear model needs the mass and I_y")
    if aero.lateral and not (math.isfinite(Ix) and math.isfinite(Iz)):
        raise ModelError(f"{where}: lateral derivatives need I_x and I_z")
    if not math.isfinite(Ix):
        Ix = Iz = Iy
    h_ref = cond.altitude if math.isfinite(cond.altitude) else 0.0
    a_ref = cond.a if math.isfinite(cond.a) else cond.V / aero.mach_ref
    atm_h = atm_rho = atm_a = None
    if math.isfinite(cond.altitude):
        atm_h, atm_rho, atm_a = _atmosphere_table(aircraft.atmosphere, h_ref)
    limits = dict(DEFAULT_LIMITS)
    limits.update(dict(control_limits or {}))
    limits["throttle"] = tuple(throttle_limits)
    inputs = tuple(i for i in ("elevator", "stabilizer", "flap") if i in aero.controls) + ("throttle",) + \
        tuple(i for i in LAT_AERO_CONTROLS if i in aero.controls)
    return NonlinearModel(name=f"{aircraft.name}/{cond.name}", aero=aero, thrust=thrust, mass=cond.mass,
                          g=cond.g, Ix=Ix, Iy=Iy, Iz=Iz, Ixz=Ixz, alpha_s=cond.alpha0, h_ref=h_ref,
                          V_ref=cond.V, rho_ref=2.0 * cond.qbar / cond.V ** 2, a_ref=a_ref,
                          gamma_ref=cond.gamma0, inputs=inputs,
                          control_limits={k: v for k, v in limits.items() if k in inputs},
                          atmosphere=aircraft.atmosphere, atm_h=atm_h, atm_rho=atm_rho, atm_a=atm_a,
                          aircraft_name=aircraft.name, condition_name=cond.name,
                          source=str(aircraft.path or aircraft.name))
