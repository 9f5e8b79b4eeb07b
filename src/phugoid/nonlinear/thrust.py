"""Thrust model of the nonlinear equations of motion.

:class:`ThrustModel` gives the thrust against throttle, airspeed and
density, T = throttle T_per_throttle (V / V_ref)^n_V (rho / rho_ref)^n_rho,
along a thrust line at ``incidence`` to the body x axis and ``moment_arm``
below the c.g.  :meth:`ThrustModel.from_condition` matches it to the thrust
derivatives of one flight condition of an aircraft file: the thrust at the
condition from C_Tx1 (C_D1 where the file gives none), the speed exponent
from Roskam's C_Tx_u = U1 dC_Tx/du (:func:`speed_exponent`), the moment arm
from C_mT1.  By default the thrust line is the reference stability x axis
(``incidence = -alpha0``), which is what Roskam's thrust derivatives (C_Tx
along x_s, no normal component) assume.

A speed exponent far from those of real engines (0 for a jet at constant
thrust, -1 for a propeller at constant power) usually means a C_Tx_u given
in another definition or with a slip of a digit: the Boeing 747 cruise-high
condition of Gehlot et al. (2019), Tables 3.2-3.4, has C_Tx_u = -0.95 with
C_Tx1 = 0.045, a thrust going as V^-19 (the data file's notes: very likely a
factor-10 slip for -0.095; a jet at constant thrust has -2 C_Tx1 = -0.09).  :meth:`ThrustModel.from_condition`
warns (:class:`ThrustLawWarning`) when |n_V| > 2.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from typing import Callable

from phugoid.errors import PhugoidWarning

__all__ = ["ThrustModel", "ThrustLawWarning", "speed_exponent", "MAX_PLAUSIBLE_SPEED_EXPONENT"]

#: |n_V| above which a thrust law derived from the file's derivatives is flagged [-].
MAX_PLAUSIBLE_SPEED_EXPONENT = 2.0


class ThrustLawWarning(PhugoidWarning):
    """The thrust law derived from an aircraft file is implausible (|n_V| > 2)."""


def speed_exponent(CTx1: float, CTx_u: float) -> float:
    """Speed exponent n_V of the thrust law T ~ V^n_V from the thrust derivatives [-].

    Parameters
    ----------
    CTx1 : float
        Thrust coefficient at the condition, T / (qbar S) [-].
    CTx_u : float
        Roskam's C_Tx_u = U1 dC_Tx/du [-].

    Notes
    -----
    T ~ V^n_V gives dT/du = n_V T / U1; Roskam Part I, Table 5.1, has
    dT/du = qbar S (C_Tx_u + 2 C_Tx1) / U1 with T = qbar S C_Tx1, so
    n_V = (C_Tx_u + 2 C_Tx1) / C_Tx1, i.e. C_Tx_u = (n_V - 2) C_Tx1; 0 where C_Tx1 = 0.
    """
    return (CTx_u + 2.0 * CTx1) / CTx1 if CTx1 != 0.0 else 0.0


@dataclass(frozen=True)
class ThrustModel:
    """Thrust against throttle, airspeed and density.

    T = throttle * T_per_throttle * (V / V_ref)^n_V * (rho / rho_ref)^n_rho

    Parameters
    ----------
    T_per_throttle : float
        Thrust per unit throttle at V_ref and rho_ref [N].
    V_ref : float
        Reference airspeed [m/s].
    rho_ref : float
        Reference density [kg/m^3].
    velocity_exponent : float
        n_V: 0 constant thrust (jet), -1 constant power (propeller);
        Stengel's C_T_V = dC_T/dV and Roskam's C_Tx_u relate to it by
        C_Tx_u = (n_V - 2) C_Tx1.
    density_exponent : float
        n_rho (0: thrust independent of altitude at fixed throttle).
    incidence : float
        Stengel's i, angle of the thrust line above the body x axis [rad].
    moment_arm : float
        Distance of the thrust line below the c.g. [m]: pitching moment
        T * moment_arm (nose up for a positive arm).
    throttle_ref : float
        Throttle at the reference condition [-].
    throttle_limits : tuple of float
        Allowed throttle range [-] (used by trim).
    function : callable, optional
        ``function(throttle, V, rho, mach) -> T [N]`` replacing the law above.

    Notes
    -----
    Without a throttle derivative (C_Tx_dT) in the aircraft file the throttle
    is the thrust relative to the thrust at the reference condition
    (throttle 1 there); with one, dT/d(throttle) = qbar S C_Tx_dT.
    """

    T_per_throttle: float
    V_ref: float
    rho_ref: float
    velocity_exponent: float = 0.0
    density_exponent: float = 0.0
    incidence: float = 0.0
    moment_arm: float = 0.0
    throttle_ref: float = 1.0
    throttle_limits: tuple = (0.0, math.inf)
    function: Callable | None = field(default=None, compare=False)

    def thrust(self, throttle, V, rho, mach=None):
        """Thrust [N] at throttle [-], airspeed V [m/s], density rho [kg/m^3]."""
        if self.function is not None:
            return self.function(throttle, V, rho, mach)
        T = throttle * self.T_per_throttle
        if self.velocity_exponent != 0.0:
            T = T * (V / self.V_ref) ** self.velocity_exponent
        if self.density_exponent != 0.0:
            T = T * (rho / self.rho_ref) ** self.density_exponent
        return T

    def partials(self, throttle, V, rho, mach=None, *, a=None):
        """(T [N], dT/dV [N s/m], dT/dthrottle [N]) at fixed density.

        For a user ``function`` the partials are central differences.
        """
        if self.function is not None:
            hV = 1e-6 * max(abs(V), 1.0)
            ht = 1e-6 * max(abs(throttle), 1.0)
            aa = a if a is not None else (V / mach if mach else None)
            mp = (lambda v: v / aa) if aa else (lambda v: mach)
            T = self.function(throttle, V, rho, mach)
            dV = (self.function(throttle, V + hV, rho, mp(V + hV))
                  - self.function(throttle, V - hV, rho, mp(V - hV))) / (2 * hV)
            dt = (self.function(throttle + ht, V, rho, mach) - self.function(throttle - ht, V, rho, mach)) / (2 * ht)
            return T, dV, dt
        T = self.thrust(throttle, V, rho)
        per = self.thrust(1.0, V, rho)
        return T, self.velocity_exponent * T / V, per

    @classmethod
    def from_condition(cls, aircraft, condition, *, incidence=None, velocity_exponent=None,
                       density_exponent=0.0, throttle_limits=(0.0, math.inf), function=None,
                       alpha_ref=None):
        """Thrust model matching the thrust derivatives of a flight condition.

        Parameters
        ----------
        aircraft : Aircraft
        condition : str or FlightCondition
        incidence : float, optional
            Thrust-line angle above the body x axis [rad]; default
            ``-alpha0`` (along the reference stability x axis, as Roskam's
            derivatives assume).
        velocity_exponent : float, optional
            Default from the file: n_V = (C_Tx_u + 2 C_Tx1) / C_Tx1
            (:func:`speed_exponent`), with a :class:`ThrustLawWarning`
            when |n_V| > 2.
        density_exponent : float
            Default 0.
        throttle_limits : tuple
            Allowed throttle range [-].
        function : callable, optional
            User thrust law, see the class.
        alpha_ref : float, optional
            Reference angle of attack [rad] (default the condition's alpha0).
        """
        cond = condition if not isinstance(condition, str) else aircraft.condition(condition)
        d, co = cond.derivatives, cond.coefficients
        S = aircraft.geometry.S
        a0 = cond.alpha0 if alpha_ref is None else alpha_ref
        i = -cond.alpha0 if incidence is None else float(incidence)
        CTx1 = float(co.get("CTx", co.get("CD", 0.0)))
        if not math.isfinite(CTx1):
            CTx1 = 0.0
        qS = cond.qbar * S
        cai = math.cos(a0 + i)
        T_ref = CTx1 * qS / cai
        if velocity_exponent is None:
            CTx_u = float(d.get("CTx_u", -2.0 * CTx1))
            velocity_exponent = speed_exponent(CTx1, CTx_u)
            if abs(velocity_exponent) > MAX_PLAUSIBLE_SPEED_EXPONENT:
                warnings.warn(
                    f"{aircraft.path or aircraft.name}, condition '{cond.name}', key 'CTx_u': the thrust law "
                    f"from C_Tx_u = {CTx_u:.4g} and C_Tx1 = {CTx1:.4g} goes as V^{velocity_exponent:.3g} "
                    f"(n_V = C_Tx_u / C_Tx1 + 2), far from a jet (0) or a propeller (-1); a jet at constant "
                    f"thrust has C_Tx_u = -2 C_Tx1 = {-2.0 * CTx1:.4g}. Check C_Tx_u, or give "
                    f"velocity_exponent", ThrustLawWarning, stacklevel=3)
        if "CTx_dT" in d and d["CTx_dT"] != 0.0:
            per = float(d["CTx_dT"]) * qS / cai
            t_ref = T_ref / per
        else:
            per = T_ref if T_ref != 0.0 else qS
            t_ref = 1.0 if T_ref != 0.0 else 0.0
        CmT1 = float(co.get("CmT", 0.0))
        arm = CmT1 * qS * aircraft.geometry.c / T_ref if T_ref != 0.0 else 0.0
        # density that reproduces the file's dynamic pressure exactly
        rho_ref = 2.0 * cond.qbar / cond.V ** 2
        return cls(T_per_throttle=float(per), V_ref=float(cond.V), rho_ref=float(rho_ref),
                   velocity_exponent=float(velocity_exponent), density_exponent=float(density_exponent),
                   incidence=i, moment_arm=float(arm), throttle_ref=float(t_ref),
                   throttle_limits=tuple(throttle_limits), function=function)
