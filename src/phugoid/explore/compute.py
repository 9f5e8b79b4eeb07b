"""What the explorer shows for one state of the sliders: modes, Levels, sensitivities, a response.

:func:`analyse` is the per-move work: one model and one eigen solve per axis
(:func:`phugoid.linear.forms.longitudinal_model`, :func:`~phugoid.linear.forms.lateral_model`,
:func:`phugoid.linear.modes.find_modes`, in the forms ``phugoid modes`` uses), the MIL-F-8785C
Levels (:func:`phugoid.qualities.evaluate_modes`), the eigenvalue sensitivities of one mode
(:func:`phugoid.linear.sensitivity.mode_sensitivities`) and a linear zero-order-hold response
(:func:`phugoid.linear.response.simulate_linear`).  Nothing is cached between calls.

The inputs a response can fly (:func:`response_inputs`) are sized once, on the file's condition,
by the report's rules (:mod:`phugoid.report.inputs`: an elevator doublet and step sized for about
0.2 g, aileron and rudder doublets for about 5 deg of bank and 2 deg of sideslip) and, for the
built-in Boeing 747, also the five elevator manoeuvres of Gehlot et al. (2019); the same input is
then flown on every modified condition, so that responses compare.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.core.inputs import B747_STUDY_MANEUVERS, b747_study_maneuver
from phugoid.errors import PhugoidError
from phugoid.linear.forms import (default_lateral_form, default_longitudinal_form, lateral_model,
                                  longitudinal_model, n_alpha)
from phugoid.linear.modes import ModeTable, find_modes
from phugoid.linear.response import simulate_linear
from phugoid.linear.sensitivity import LAT_MODES, LON_MODES, mode_sensitivities
from phugoid.linear.timehistory import TimeHistory
from phugoid.qualities import QualityReport, evaluate_modes
from phugoid.report.inputs import Flown, ReportInputs, elevator_input, is_study_aircraft, lateral_inputs

__all__ = ["Snapshot", "ModeRow", "analyse", "details", "response_inputs", "mode_rows", "grading", "MODES",
           "MAX_PLOT_POINTS"]

#: Modes whose sensitivities can be shown.
MODES = LON_MODES + LAT_MODES
#: Most samples of a response sent to the page (every k-th sample of the simulation).
MAX_PLOT_POINTS = 1500
_LEVEL_NAME = {"roll": "roll_mode"}


@dataclass(frozen=True)
class ModeRow:
    """One row of the mode table: a mode's numbers and its MIL-F-8785C Level.

    Attributes
    ----------
    axes, name : str
    eigenvalue : complex
        The upper root of a pair, or the real root [1/s].
    wn [rad/s], zeta [-], period_s [s] : float or None
        ``None`` for a real root.
    t_half_s, t_double_s : float or None
        Time to half or to double amplitude [s].
    level : int or None
        The worst Level over the mode's criteria (4: worse than Level 3); None: not graded.
    margin : float or None
        The margin of the criterion that sets the Level (the smallest when all are Level 1),
        in ``margin_unit`` (positive inside Level 1).
    criterion, margin_unit : str
    """

    axes: str
    name: str
    eigenvalue: complex
    wn: float | None
    zeta: float | None
    period_s: float | None
    t_half_s: float | None
    t_double_s: float | None
    level: int | None = None
    margin: float | None = None
    criterion: str = ""
    margin_unit: str = ""


@dataclass(frozen=True)
class Snapshot:
    """Everything the page shows for one modified condition.

    Attributes
    ----------
    condition : FlightCondition
    lon, lat : ModeTable or None
        Absent axes (or a model that fails) are None, with a note.
    quality : QualityReport or None
        None when the file gives no class or category.
    sensitivities : SensitivityTable or None
    response : TimeHistory or None
    notes : tuple of str
    """

    condition: FlightCondition
    lon: ModeTable | None
    lat: ModeTable | None
    quality: QualityReport | None
    sensitivities: object | None
    response: TimeHistory | None
    notes: tuple = ()

    def poles(self, axes: str) -> np.ndarray:
        """The eigenvalues of one axis [1/s] (empty when absent)."""
        t = self.lon if axes == "longitudinal" else self.lat
        return np.array([], dtype=complex) if t is None else np.asarray(t.eigenvalues, dtype=complex)


def grading(aircraft: Aircraft, cond: FlightCondition) -> tuple:
    """(class, category) from the file (the condition's category first), either may be None."""
    return aircraft.aircraft_class, cond.category or aircraft.category


def _models(aircraft, cond, notes):
    out = {}
    for axes, build, form in (("longitudinal", longitudinal_model, default_longitudinal_form),
                              ("lateral", lateral_model, default_lateral_form)):
        if axes not in cond.axes_available:
            continue
        try:
            out[axes] = build(aircraft, cond, form=form(aircraft, cond))
        except PhugoidError as exc:
            notes.append(f"{axes} model: {' '.join(str(exc).split())}")
    return out


def response_inputs(aircraft: Aircraft, cond: FlightCondition) -> dict:
    """The inputs a response can fly, by label (module notes), sized on ``cond``.

    Returns
    -------
    dict of str to Flown
        Insertion order: elevator doublet, elevator step, the study manoeuvres (built-in 747
        only), aileron doublet, rudder doublet; those the condition's data allow.
    """
    notes: list = []
    models = _models(aircraft, cond, notes)
    out = {}
    lon = models.get("longitudinal")
    if lon is not None and "elevator" in lon.inputs:
        modes = find_modes(lon)
        for shape in ("doublet", "step"):
            try:
                f = elevator_input(lon, modes, ReportInputs(shape=shape))
            except PhugoidError:
                continue
            out[f.label] = f
        if is_study_aircraft(aircraft):
            for key, title in B747_STUDY_MANEUVERS.items():
                t, de = b747_study_maneuver(key)
                out[f"{key}: {title}"] = Flown(t=t, u=de, label=f"{key}: {title}", why="Gehlot et al. (2019)")
    lat = models.get("lateral")
    if lat is not None and lat.inputs:
        try:
            for f in lateral_inputs(lat, find_modes(lat)):
                out[f.label] = f
        except PhugoidError:
            pass
    return out


def _worst(crits):
    worst = max(c.level for c in crits)
    binding = [c for c in crits if c.level == worst]
    with_margin = [c for c in binding if c.margin is not None and math.isfinite(c.margin)]
    c = min(with_margin, key=lambda c: c.margin) if with_margin else binding[0]
    return worst, c.margin, c.criterion, c.unit


def mode_rows(snap: Snapshot) -> list:
    """The rows of the mode table (:class:`ModeRow`), longitudinal then lateral."""
    rows = []
    for axes, table in (("longitudinal", snap.lon), ("lateral", snap.lat)):
        if table is None:
            continue
        for m in table.modes:
            level = margin = None
            crit = unit = ""
            if snap.quality is not None:
                crits = snap.quality.criteria(_LEVEL_NAME.get(m.name, m.name))
                if crits:
                    level, margin, crit, unit = _worst(crits)
            rows.append(ModeRow(axes=axes, name=m.name, eigenvalue=complex(m.eigenvalue), wn=m.wn, zeta=m.zeta,
                                period_s=m.period_s, t_half_s=m.t_half_s, t_double_s=m.t_double_s, level=level,
                                margin=margin, criterion=crit, margin_unit=unit))
    return rows


def _kinds(cond):
    return {"nondimensional": ("nondimensional", "physical"), "dimensional": ("dimensional", "physical")}.get(
        cond.form, ("matrix",))


def analyse(aircraft: Aircraft, cond: FlightCondition, *, aircraft_class: str | None, category: str | None,
            mode: str | None = "short_period", flown: Flown | None = None) -> Snapshot:
    """The snapshot of one modified condition (module notes).

    Parameters
    ----------
    aircraft : Aircraft
    cond : FlightCondition
        The modified condition (:func:`phugoid.explore.state.modified_condition`).
    aircraft_class, category : str or None
        MIL-F-8785C class and flight-phase category; the Levels are not graded without both.
    mode : str or None
        The mode whose eigenvalue sensitivities are computed (one of :data:`MODES`).
    flown : Flown or None
        The input of the time response (from :func:`response_inputs`).

    Returns
    -------
    Snapshot

    Raises
    ------
    PhugoidError
        Only when no axis can be modelled; a failure of one part (an axis, the Levels, the
        sensitivities, the response) is a note.
    """
    notes: list = []
    models = _models(aircraft, cond, notes)
    if not models:
        raise PhugoidError(notes[0] if notes else f"condition '{cond.name}' has no model to build")
    tables = {ax: find_modes(m) for ax, m in models.items()}
    quality = None
    if aircraft_class and category:
        try:
            na = n_alpha(aircraft, cond) if "longitudinal" in models else None
        except PhugoidError:
            na = None
        try:
            quality = evaluate_modes(*tables.values(), aircraft_class=aircraft_class, category=category,
                                     n_alpha=na, assumed=cond.assumed)
            notes.extend(quality.notes)
        except PhugoidError as exc:
            notes.append(f"Levels: {' '.join(str(exc).split())}")
    else:
        notes.append("the file gives no aircraft class or flight-phase category: Levels not graded")
    snap = Snapshot(condition=cond, lon=tables.get("longitudinal"), lat=tables.get("lateral"), quality=quality,
                    sensitivities=None, response=None, notes=tuple(dict.fromkeys(notes)))
    return details(aircraft, snap, mode=mode, flown=flown) if (mode or flown is not None) else snap


def details(aircraft: Aircraft, snap: Snapshot, *, mode: str | None, flown: Flown | None) -> Snapshot:
    """``snap`` with the eigenvalue sensitivities of ``mode`` and the response to ``flown`` added.

    The page shows the mode table first and these right after (the second half of the work of a move).
    A failure of either is a note.
    """
    cond, notes = snap.condition, list(snap.notes)
    sens = None
    if mode:
        try:
            sens = mode_sensitivities(aircraft, cond, mode, kinds=_kinds(cond))
        except PhugoidError as exc:
            notes.append(f"sensitivities: {' '.join(str(exc).split())}")
    response = None
    if flown is not None:
        table = snap.lon if flown.input in ("elevator", "stabilizer") else snap.lat
        model = None if table is None else table.model
        if model is not None and flown.input in model.inputs:
            try:
                response = simulate_linear(model, flown.t, {flown.input: flown.u}, outputs=())
            except PhugoidError as exc:
                notes.append(f"response: {' '.join(str(exc).split())}")
    return replace(snap, sensitivities=sens, response=response, notes=tuple(dict.fromkeys(notes)))
