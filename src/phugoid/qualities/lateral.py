"""Lateral-directional flying qualities, MIL-F-8785C 3.3.1: dutch roll, roll mode, spiral.

Each function takes plain numbers (SI, radians) and returns a tuple of
:class:`~phugoid.qualities.criteria.Criterion`, one per requirement checked.
The mode numbers (omega_n, zeta, tau, time to double) come from
:mod:`phugoid.linear.modes`; the limits (Tables VI-VIII) from
:mod:`phugoid.qualities.mil_f_8785c`.
"""
from __future__ import annotations

import math

from phugoid.errors import DataError
from phugoid.qualities.criteria import Criterion, finite_number, graded_criterion
from phugoid.qualities.mil_f_8785c import (
    data,
    limits,
    normalize_category,
    normalize_class,
    status_note,
)

__all__ = ["dutch_roll", "roll_mode", "spiral"]


def dutch_roll(omega_n: float, zeta: float, *, aircraft_class: str, category: str,
               phi_beta: float | None = None,
               flight_phase: str | None = None) -> tuple[Criterion, ...]:
    """Dutch-roll frequency and damping, MIL-F-8785C 3.3.1.1 (Table VI).

    Parameters
    ----------
    omega_n : float
        Dutch-roll natural frequency omega_nd [rad/s].
    zeta : float
        Dutch-roll damping ratio zeta_d [-].
    aircraft_class : str
        Aircraft class (see :func:`~phugoid.qualities.mil_f_8785c.normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    phi_beta : float, optional
        |phi/beta|_d of the dutch-roll mode [rad/rad]. When given and
        omega_nd**2 |phi/beta|_d > 20 (rad/s)^2 the zeta*omega_n minimums are
        raised as Table VI's text requires.
    flight_phase : str, optional
        Flight phase code; ``"CO"`` or ``"GA"`` selects the Category A Class
        IV row (zeta >= 0.4, omega_n >= 1.0).

    Returns
    -------
    tuple of Criterion
        ``"zeta"``, ``"zeta_omega_n"`` [rad/s] and ``"omega_n"`` [rad/s].

    Notes
    -----
    Class III: a zeta_d of 0.7 is the maximum required, so the zeta*omega_n
    minimum is taken as min(table value, 0.7 omega_nd) (Table VI footnote).
    A '-' entry (no requirement) is read as no bound; Level minimums are
    made nested (a Level-k minimum is at least every worse Level's), which
    changes no verdict of the table as printed.
    """
    cls = normalize_class(aircraft_class)
    cat = normalize_category(category)
    w = finite_number("omega_n", omega_n)
    z = finite_number("zeta", zeta)
    if w <= 0:
        raise DataError(f"omega_n must be positive [rad/s], got {w}", key="omega_n")
    if phi_beta is not None:
        finite_number("phi_beta", phi_beta)
    dr = data()["dutch_roll"]
    lim = limits("dutch_roll", aircraft_class=cls, category=cat, omega_n=w,
                 phi_beta=phi_beta, flight_phase=flight_phase)
    v, note = status_note(dr)
    para = dr["paragraph"]
    zw_note = note
    if cls == "III":
        zw_note = (zw_note + "; " if zw_note else "") + "Class III: minimum capped at 0.7*omega_n"
    return (
        graded_criterion("dutch_roll", "zeta", z, lim["zeta"], para, verified=v, note=note),
        graded_criterion("dutch_roll", "zeta_omega_n", z * w, lim["zeta_omega_n"], para,
                         verified=v, note=zw_note),
        graded_criterion("dutch_roll", "omega_n", w, lim["omega_n"], para, verified=v,
                         note=note),
    )


def roll_mode(tau_s: float, *, aircraft_class: str, category: str) -> tuple[Criterion, ...]:
    """Roll-mode time constant, MIL-F-8785C 3.3.1.2 (Table VII).

    Parameters
    ----------
    tau_s : float
        Roll-mode time constant tau_R = -1/lambda_roll [s]; zero, negative or
        non-finite for a roll mode that does not converge.
    aircraft_class : str
        Aircraft class (see :func:`~phugoid.qualities.mil_f_8785c.normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.

    Returns
    -------
    tuple of Criterion
        One ``"tau"`` criterion; margin = Level-1 maximum - tau [s]. A roll
        mode that does not converge is worse than Level 3 with margin None.
    """
    cls = normalize_class(aircraft_class)
    cat = normalize_category(category)
    rm = data()["roll_mode"]
    bands = limits("roll_mode", aircraft_class=cls, category=cat)["tau"]
    v, note = status_note(rm)
    t = float(tau_s)
    if not (math.isfinite(t) and t > 0):
        return (Criterion("roll_mode", "tau", t if not math.isnan(t) else None, 4, None,
                          rm["paragraph"], bands, v, "roll mode does not converge"),)
    return (graded_criterion("roll_mode", "tau", t, bands, rm["paragraph"], verified=v,
                             note=note),)


def spiral(t_double_s: float | None, *, category: str,
           aircraft_class: str | None = None) -> tuple[Criterion, ...]:
    """Spiral stability, MIL-F-8785C 3.3.1.3 (Table VIII).

    Parameters
    ----------
    t_double_s : float or None
        Time for the bank angle to double [s]; ``None`` or ``math.inf`` for
        a stable (convergent or neutral) spiral.
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    aircraft_class : str, optional
        Accepted for a uniform signature; Table VIII depends on category only.

    Returns
    -------
    tuple of Criterion
        One ``"t_double"`` criterion; margin = T2 - Level-1 minimum [s];
        a stable spiral is Level 1 with value inf (JSON null) and margin None.
    """
    if aircraft_class is not None:
        normalize_class(aircraft_class)
    cat = normalize_category(category)
    sp = data()["spiral"]
    bands = limits("spiral", aircraft_class="I", category=cat)["t_double"]
    v, note = status_note(sp)
    t = math.inf if t_double_s is None else float(t_double_s)
    if math.isnan(t) or t <= 0:
        raise DataError(f"t_double_s must be positive [s] (None for a stable spiral), got "
                        f"{t_double_s}", key="t_double_s")
    return (graded_criterion("spiral", "t_double", t, bands, sp["paragraph"], verified=v,
                             note=note),)
