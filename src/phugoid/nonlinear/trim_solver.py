"""The trim problem shared by straight and turning flight.

:func:`phugoid.nonlinear.trim.trim` minimises the weighted trim-error cost
(Stengel (2014a), "Flight conditions for steady, level flight") for straight
flight, and :mod:`phugoid.nonlinear.turn` for a coordinated turn, with the
pieces here: the checks of a request (:func:`check_request`), the
small-angle starting estimate, the bounded least-squares solve, the checks
of a solution (validity of the aerodynamic model, the throttle limit) and the
:class:`~phugoid.errors.TrimError` that names the largest residuals, the
variables at their limits and the closest point.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from phugoid.errors import DataError, ModelError, TrimError
from phugoid.nonlinear.trim_point import _DEG, _alt, flight_description

__all__ = ["check_request", "ARGUMENTS"]

#: The end of the message of a trim above its throttle limit (the CLI words it with its options).
THROTTLE_HINT = "; allow more with max_throttle, or only warn with on_max_throttle='warn'"

#: Names of the checked arguments in messages (the CLI passes its option names instead).
ARGUMENTS = {"V": "V", "h": "h", "gamma": "gamma", "turn_rate": "turn_rate", "max_throttle": "max_throttle"}


def where(model) -> str:
    """The aircraft file and condition of a model, as the errors name them."""
    src = model.source or model.aircraft_name or model.name
    return f"{src}, condition '{model.condition_name}'" if model.condition_name else src


def request_text(model, kind, V, h, gamma) -> str:
    """``<file>, condition 'c': descent trim (V .. m/s, h .. m, gamma .. deg)`` for messages."""
    return (f"{where(model)}: {flight_description(kind, gamma)} trim (V {V:.4g} m/s, h {h:.5g} m, "
            f"gamma {gamma * _DEG:.3g} deg)")


def check_request(model, *, V, h, gamma=0.0, turn_rate=0.0, max_throttle=1.0, names=None) -> None:
    """Refuse a trim request that is not a flight condition of ``model``.

    Parameters
    ----------
    model : NonlinearModel
    V [m/s], h [m], gamma [rad], turn_rate [rad/s], max_throttle [-] : float
        The request, in the units of :func:`phugoid.nonlinear.trim.trim`.
    names : mapping, optional
        Argument name -> the name to use in the message (e.g. ``{"V": "--speed"}``).

    Raises
    ------
    DataError
        One line naming the file, the condition and the argument: a speed
        that is not positive and finite or gives no finite, positive dynamic
        pressure, an altitude that is not finite or outside the model's
        atmosphere table, a flight-path angle that is not finite or beyond
        +/-90 deg, a turn rate that is not finite, a ``max_throttle`` that is
        nan or negative.
    """
    key = {**ARGUMENTS, **dict(names or {})}
    src = model.source or model.aircraft_name or model.name

    def bad(arg, message):
        raise DataError(message, source=src, condition=model.condition_name or None, key=key[arg])

    if not (math.isfinite(V) and V > 0):
        bad("V", f"the trim speed must be a positive, finite number of m/s, got {V:.6g}")
    if not math.isfinite(h):
        bad("h", f"the trim altitude must be a finite number of m, got {h:.6g}")
    if model.atm_h is not None and not (model.atm_h[0] <= h <= model.atm_h[-1]):
        bad("h", f"the trim altitude {h:.6g} m is outside the atmosphere table of the model "
                 f"({model.atm_h[0]:.0f} m to {model.atm_h[-1]:.0f} m)")
    if not (math.isfinite(gamma) and abs(gamma) <= math.pi / 2):
        bad("gamma", f"the flight-path angle must be finite and within +/-90 deg, got {gamma * _DEG:.6g} deg")
    if not math.isfinite(turn_rate):
        bad("turn_rate", f"the turn rate must be a finite number, got {turn_rate * _DEG:.6g} deg/s")
    if math.isnan(max_throttle) or max_throttle < 0:
        bad("max_throttle", f"the throttle limit must be a number >= 0 (inf for none), got {max_throttle:.6g}")
    rho, _ = model.air(_alt(model, h))
    qbar = 0.5 * rho * V * V
    if not (math.isfinite(qbar) and qbar > 0):
        bad("V", f"the trim speed {V:.6g} m/s gives a dynamic pressure of {qbar:.3g} Pa at h {h:.6g} m; "
                 f"a trim needs a positive, finite one")


def free_controls(model, controls, default):
    """The controls a trim moves: ``controls`` checked against the model's inputs, or ``default``."""
    if controls is None:
        return tuple(c for c in default if c in model.inputs)
    bad = [c for c in controls if c not in model.inputs]
    if bad:
        raise ModelError(f"trim controls {', '.join(bad)} are not inputs of {model.name} "
                         f"(inputs: {', '.join(model.inputs)})")
    return tuple(controls)


def solve(fun, z0, lo, hi, max_nfev, scale):
    """Minimise sum(fun(z)^2) within the bounds lo <= z <= hi (scipy ``least_squares``, "trf")."""
    from scipy.optimize import least_squares

    fin_lo, fin_hi = np.isfinite(lo), np.isfinite(hi)
    lo_in = np.where(fin_lo, lo + 1e-10 * (1.0 + np.abs(np.where(fin_lo, lo, 0.0))), lo)
    hi_in = np.where(fin_hi, hi - 1e-10 * (1.0 + np.abs(np.where(fin_hi, hi, 0.0))), hi)
    z0 = np.clip(z0, lo_in, hi_in)
    with np.errstate(all="ignore"):     # a non-finite residual is refused (ValueError) or leaves it unconverged
        return least_squares(fun, z0, bounds=(lo, hi), method="trf", xtol=1e-14, ftol=1e-15, gtol=1e-15,
                             max_nfev=max_nfev, x_scale=scale)


def validity_warnings(model, alpha, V, h) -> tuple[str, ...]:
    """Warnings for a trim outside the alpha and Mach ranges where the aerodynamic model is valid."""
    out = []
    lo, hi = model.aero.validity.get("alpha", (-math.inf, math.inf))
    if not (lo <= alpha <= hi):
        out.append(f"alpha {alpha * _DEG:.3g} deg is outside the range where the aerodynamic model is "
                   f"regarded as valid ({lo * _DEG:.3g} to {hi * _DEG:.3g} deg)")
    _, a = model.air(_alt(model, h))
    mlo, mhi = model.aero.validity.get("mach", (0, math.inf))
    M = V / a
    if not (mlo <= M <= mhi):
        out.append(f"Mach {M:.3g} is outside the range where the aerodynamic model is regarded as valid "
                   f"({mlo:.3g} to {mhi:.3g})")
    return tuple(out)


def initial_guess(model, V, h, gamma, n=1.0):
    """Small-angle estimate of (alpha, throttle) for a straight or turning flight."""
    ae = model.aero
    rho, a = model.air(_alt(model, h))
    qS = 0.5 * rho * V * V * ae.S
    W = model.mass * model.g
    CLa = ae.derivs["CL"]["alpha"] or 5.0
    CL0 = ae.longitudinal(ae.alpha_ref, V / a, 0.0, {}, V=V)[0]
    alpha = ae.alpha_ref + (n * W * math.cos(gamma) / qS - CL0) / CLa
    alpha = float(np.clip(alpha, -0.3, 0.6))
    CD = ae.longitudinal(alpha, V / a, 0.0, {}, V=V)[1]
    T = qS * CD + W * math.sin(gamma)
    per = model.thrust.thrust(1.0, V, rho, V / a)
    thr = T / per if per else 0.0
    lo, hi = model.control_limits.get("throttle", (0.0, math.inf))
    return alpha, float(np.clip(thr, lo, hi if math.isfinite(hi) else thr + 1))


def closest_text(names, values) -> str:
    """``alpha 2.4 deg, elevator -0.2 deg, throttle 0.9``: the free variables, angles in degrees."""
    parts = []
    for n, v in zip(names, values):
        parts.append(f"{n} {v:.4g}" if n == "throttle" else f"{n} {v * _DEG:.4g} deg")
    return ", ".join(parts)


def raise_not_converged(point, names, z, lo, hi):
    """Raise the :class:`TrimError` of a trim whose cost did not reach zero.

    The message names the largest weighted residuals, the free variables at
    their limits, and the closest point; ``err.residual`` and ``err.point``
    hold them.
    """
    order = np.argsort(-np.abs(point.residual))
    worst = ", ".join(f"{point.residual_names[i]} {point.residual[i]:.3g} g" for i in order[:3])
    at_lo = [n for n, v, a in zip(names, z, lo) if math.isfinite(a) and abs(v - a) <= 1e-6 * max(1, abs(a))]
    at_hi = [n for n, v, b in zip(names, z, hi) if math.isfinite(b) and abs(v - b) <= 1e-6 * max(1, abs(b))]
    at_lim = [n for n in names if n in at_lo or n in at_hi]
    hint = f"; at its limit: {', '.join(at_lim)}" if at_lim else ""
    if point.gamma < 0 and "throttle" in at_lo:
        hint += " (the descent is too steep: holding the speed would need less thrust than the lowest throttle)"
    if len(names) < len(point.residual_names) and not at_lim:
        hint += f"; only {len(names)} free variables ({', '.join(names)}) for {len(point.residual_names)} equations"
    raise TrimError(f"{request_text(point.model, point.kind, point.V, point.h, point.gamma)} did not converge: "
                    f"residual {worst}{hint}; closest point {closest_text(names, z)}",
                    residual=point.residual, point=point)


def check_throttle(point, max_throttle: float, on_max_throttle: str):
    """The point with its throttle checked against ``max_throttle`` [-].

    Above the limit (by more than
    :data:`~phugoid.nonlinear.trim_point.THROTTLE_ROUNDING`) raise a
    :class:`TrimError` that says the throttle needed and the limit
    (``on_max_throttle="raise"``) or add a warning to the point (``"warn"``).
    """
    if point.max_throttle != max_throttle:
        point = replace(point, max_throttle=float(max_throttle))
    if "throttle" not in point.inputs or not point.over_max_throttle:
        return point
    model, thr = point.model, point.throttle
    rho, a = model.air(_alt(model, point.h))
    T_max = model.thrust.thrust(max_throttle, point.V, rho, point.V / a)
    ratio = f", {point.thrust / T_max:.3g} times the thrust at the limit" if T_max > 0 else ""
    text = f"throttle {thr:.4g} (thrust {point.thrust:.4g} N{ratio})"
    if on_max_throttle == "warn":
        return replace(point, warnings=point.warnings + (f"{text} is above max_throttle {max_throttle:g}",))
    raise TrimError(f"{request_text(model, point.kind, point.V, point.h, point.gamma)} needs {text}, above "
                    f"max_throttle {max_throttle:g}{THROTTLE_HINT}", residual=point.residual, point=point)
