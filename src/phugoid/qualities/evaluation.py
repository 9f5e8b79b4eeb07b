"""Whole-condition evaluation: every mode of a flight condition against MIL-F-8785C.

:func:`evaluate` takes the mode numbers (SI, radians) and gathers the checks
of :mod:`phugoid.qualities.longitudinal` and :mod:`phugoid.qualities.lateral`
into a :class:`~phugoid.qualities.criteria.QualityReport`;
:func:`evaluate_modes` reads those numbers from mode tables
(:func:`phugoid.find_modes`, :mod:`phugoid.linear.modes`). Verdicts of the
modes an aircraft file marks as resting on assumed data
(``FlightCondition.assumed``) are marked as estimates.
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Iterable, Mapping

from phugoid.errors import DataError
from phugoid.qualities.criteria import Criterion, QualityReport
from phugoid.qualities.lateral import dutch_roll, roll_mode, spiral
from phugoid.qualities.longitudinal import phugoid, short_period
from phugoid.qualities.mil_f_8785c import MODES, display_class, normalize_category

__all__ = ["evaluate", "evaluate_modes"]


def evaluate(*, aircraft_class: str, category: str,
             sp_omega_n: float | None = None, sp_zeta: float | None = None,
             n_alpha: float | None = None,
             ph_zeta: float | None = None, ph_omega_n: float | None = None,
             ph_t_double_s: float | None = None,
             dr_omega_n: float | None = None, dr_zeta: float | None = None,
             dr_phi_beta: float | None = None,
             roll_tau_s: float | None = None,
             spiral_t_double_s: float | None = None,
             flight_phase: str | None = None,
             cap_form: str = "8785C",
             assumed: Mapping[str, str] | None = None) -> QualityReport:
    """Check every mode given against MIL-F-8785C.

    Parameters
    ----------
    aircraft_class : str
        Aircraft class (see :func:`~phugoid.qualities.mil_f_8785c.normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    sp_omega_n, sp_zeta : float, optional
        Short-period natural frequency [rad/s] and damping ratio [-].
    n_alpha : float, optional
        Normal load factor per angle of attack [g/rad] (for CAP).
    ph_zeta, ph_omega_n : float, optional
        Phugoid damping ratio [-] and natural frequency [rad/s].
    ph_t_double_s : float, optional
        Phugoid time to double [s]; with ``ph_zeta=None``, ``math.inf``
        means a non-oscillatory, non-divergent phugoid.
    dr_omega_n, dr_zeta : float, optional
        Dutch-roll natural frequency [rad/s] and damping ratio [-].
    dr_phi_beta : float, optional
        Dutch-roll |phi/beta|_d [rad/rad].
    roll_tau_s : float, optional
        Roll-mode time constant [s].
    spiral_t_double_s : float, optional
        Spiral time to double [s]; ``math.inf`` for a stable spiral. ``None``
        means "not given" here (unlike :func:`~phugoid.qualities.lateral.spiral`).
    flight_phase : str, optional
        Flight phase code (``"CO"``, ``"GA"``...) for Table VI's special row.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion (see
        :func:`~phugoid.qualities.longitudinal.short_period`).
    assumed : mapping of str to str, optional
        Mode name -> what its numbers rest on that the source does not give
        (``FlightCondition.assumed``). The verdicts of those modes are marked
        as estimates, with that text as their basis, and a note says so.

    Returns
    -------
    QualityReport
        A mode whose inputs are all None is not checked and not listed.
    """
    cat = normalize_category(category)
    shown = display_class(aircraft_class)
    crits: list[Criterion] = []
    notes: list[str] = []
    if sp_omega_n is not None and sp_zeta is not None:
        if n_alpha is not None and math.isfinite(float(n_alpha)) and float(n_alpha) <= 0:
            notes.append(f"short period: n/alpha = {float(n_alpha):.4g} g/rad is not positive (the lift does not "
                         f"grow with angle of attack), CAP (3.2.2.1.1) not checked")
            n_alpha = None
        elif n_alpha is None:
            notes.append("short period: no n/alpha, CAP (3.2.2.1.1) not checked")
        crits += short_period(sp_omega_n, sp_zeta, n_alpha, aircraft_class=aircraft_class,
                              category=cat, cap_form=cap_form)
    if ph_zeta is not None or ph_t_double_s is not None:
        crits += phugoid(ph_zeta, ph_omega_n, t_double_s=ph_t_double_s)
    if dr_omega_n is not None and dr_zeta is not None:
        crits += dutch_roll(dr_omega_n, dr_zeta, aircraft_class=aircraft_class, category=cat,
                            phi_beta=dr_phi_beta, flight_phase=flight_phase)
        if dr_phi_beta is None:
            notes.append("dutch roll: |phi/beta| not given, the omega_n^2|phi/beta| > 20 "
                         "increment of Table VI not applied")
    if roll_tau_s is not None:
        crits += roll_mode(roll_tau_s, aircraft_class=aircraft_class, category=cat)
    if spiral_t_double_s is not None:
        crits += spiral(spiral_t_double_s, category=cat)
    order = {m: i for i, m in enumerate(MODES)}
    crits.sort(key=lambda c: order[c.mode])  # stable: keeps criterion order within a mode
    report = QualityReport(aircraft_class=shown, category=cat, modes=tuple(crits),
                           notes=tuple(notes))
    return _with_estimates(report, assumed)


def _with_estimates(report: QualityReport, assumed: Mapping[str, str] | None) -> QualityReport:
    """``report`` with the verdicts of the ``assumed`` modes marked as estimates, and a note each."""
    marks: dict[str, str] = {}
    for mode, basis in dict(assumed or {}).items():
        if mode not in MODES:
            raise DataError(f"assumed: '{mode}' is not one of {', '.join(MODES)}",
                            key=f"assumed.{mode}")
        marks[mode] = " ".join(str(basis).split()) or "see the aircraft file's notes"
    checked = report.mode_names()
    if not any(m in marks for m in checked):
        return report
    crits = tuple(dataclasses.replace(c, estimate=True, basis=marks[c.mode])
                  if c.mode in marks else c for c in report.modes)
    notes = tuple(f"{m.replace('_', ' ')}: an estimate, resting on assumed data: {marks[m]}"
                  for m in MODES if m in marks and m in checked)
    return dataclasses.replace(report, modes=crits, notes=report.notes + notes)


_ALIASES = {
    "short_period": ("short_period", "short-period", "sp"),
    "phugoid": ("phugoid", "ph"),
    "dutch_roll": ("dutch_roll", "dutch-roll", "dr"),
    "roll_mode": ("roll_mode", "roll", "roll_subsidence", "roll-subsidence"),
    "spiral": ("spiral",),
}


def _find(tables: Iterable[Any], mode: str) -> tuple[Any, Any]:
    """(table, mode) of the first table holding ``mode`` under any alias, else (None, None)."""
    for table in tables:
        for name in _ALIASES[mode]:
            m = table.get(name)
            if m is not None:
                return table, m
    return None, None


def _all_modes(tables: Iterable[Any]) -> list[Any]:
    out: list[Any] = []
    for table in tables:
        out.extend(getattr(table, "modes", ()) or ())
    return out


def _num(x: Any) -> float | None:
    if x is None:
        return None
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(v) else v


def evaluate_modes(*tables: Any, aircraft_class: str, category: str,
                   n_alpha: float | None = None, flight_phase: str | None = None,
                   cap_form: str = "8785C",
                   assumed: Mapping[str, str] | None = None) -> QualityReport:
    """Evaluate mode tables (objects with ``.get(name)``) against MIL-F-8785C.

    Parameters
    ----------
    *tables
        Objects whose ``get(name)`` returns a mode with attributes ``wn``
        [rad/s], ``zeta`` [-], ``tau_s`` [s], ``t_double_s`` [s] and
        ``t_half_s`` [s] (missing attributes read as None), or None. Names
        looked up: short_period, phugoid, dutch_roll, roll_mode (or roll,
        roll_subsidence), spiral.
    aircraft_class : str
        Aircraft class (see :func:`~phugoid.qualities.mil_f_8785c.normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    n_alpha : float, optional
        Normal load factor per angle of attack [g/rad].
    flight_phase : str, optional
        Flight phase code for Table VI's Category A Class IV row.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion.
    assumed : mapping of str to str, optional
        Modes whose numbers rest on assumed data, and what was assumed
        (pass ``FlightCondition.assumed``); see :func:`evaluate`.

    Returns
    -------
    QualityReport

    Notes
    -----
    Reading of the mode attributes: an oscillatory mode has finite ``wn`` and
    ``zeta``; a phugoid without ``zeta`` is non-oscillatory and is graded on
    ``t_double_s`` (absent = not divergent); a spiral is divergent when
    ``t_double_s`` is finite and positive, otherwise stable.
    """
    def attr(m: Any, name: str) -> float | None:
        return None if m is None else _num(getattr(m, name, None))

    tables = tuple(t for t in tables if t is not None)
    _, sp = _find(tables, "short_period")
    _, ph = _find(tables, "phugoid")
    dr_table, dr = _find(tables, "dutch_roll")
    _, rl = _find(tables, "roll_mode")
    _, spl = _find(tables, "spiral")
    others = _all_modes(tables)
    kw: dict[str, Any] = {}
    notes: list[str] = []
    if sp is not None and attr(sp, "wn") is not None and attr(sp, "zeta") is not None:
        kw.update(sp_omega_n=attr(sp, "wn"), sp_zeta=attr(sp, "zeta"), n_alpha=n_alpha)
    if ph is not None:
        z, t2 = attr(ph, "zeta"), attr(ph, "t_double_s")
        if z is not None and attr(ph, "wn") is not None:
            kw.update(ph_zeta=z, ph_omega_n=attr(ph, "wn"), ph_t_double_s=t2)
        else:
            kw.update(ph_zeta=None, ph_t_double_s=t2 if t2 is not None and t2 > 0 else math.inf)
    else:
        # A phugoid split into real roots appears as 'aperiodic' modes whose note
        # says so: grade it on its fastest divergence (none: not divergent).
        split = [m for m in others if getattr(m, "name", "") == "aperiodic"
                 and "phugoid pair has split" in str(getattr(m, "note", ""))]
        if split:
            t2s = [attr(m, "t_double_s") for m in split]
            t2s = [t for t in t2s if t is not None and t > 0]
            kw.update(ph_zeta=None, ph_t_double_s=min(t2s) if t2s else math.inf)
            notes.append("phugoid: split into real roots, graded on its time to double")
    if dr is not None and attr(dr, "wn") is not None and attr(dr, "zeta") is not None:
        phi_beta = attr(dr, "phi_beta")
        if phi_beta is None:
            # |phi/beta| = |phi|/|v| * V0 (beta = v/V0 for small perturbations)
            ratio = attr(dr, "roll_slip_ratio")
            v0 = _num(getattr(getattr(dr_table, "model", None), "V0", None))
            if ratio is not None and v0 is not None and math.isfinite(v0) and v0 > 0:
                phi_beta = ratio * v0
        kw.update(dr_omega_n=attr(dr, "wn"), dr_zeta=attr(dr, "zeta"), dr_phi_beta=phi_beta)
    if rl is not None:
        tau = attr(rl, "tau_s")
        kw.update(roll_tau_s=tau if tau is not None else -math.inf)
    if spl is not None:
        t2 = attr(spl, "t_double_s")
        kw.update(spiral_t_double_s=t2 if t2 is not None and t2 > 0 else math.inf)
    if any(getattr(m, "name", "") == "roll_spiral" for m in others):
        notes.append("coupled roll-spiral oscillation present: 3.3.1.4 is not checked")
    report = evaluate(aircraft_class=aircraft_class, category=category,
                      flight_phase=flight_phase, cap_form=cap_form, **kw)
    report = dataclasses.replace(report, notes=report.notes + tuple(notes))
    return _with_estimates(report, assumed)
