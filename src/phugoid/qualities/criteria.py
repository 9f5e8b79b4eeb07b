"""Flying-qualities results: one :class:`Criterion` per check, a :class:`QualityReport` per condition.

Also the grading rule every check uses (:func:`graded_criterion`: the Level
of a value and its margin to Level 1) and the text formatting shared by the
CLI table and the report (:func:`format_level`, :func:`format_band`). The
checks themselves are in :mod:`phugoid.qualities.longitudinal` and
:mod:`phugoid.qualities.lateral`; the limits in
:mod:`phugoid.qualities.mil_f_8785c`.

Conventions
-----------
Level
    1, 2 or 3 as defined in MIL-F-8785C 1.5; **4 means worse than Level 3**.
    A value exactly on a boundary belongs to the better Level (the
    specification's limits read "at least", "maximum", or closed ranges).
Margin
    The signed distance from the value to the nearest boundary of the
    **Level-1 region** of that criterion, in the criterion's own unit (the
    unit of ``value``). Positive: inside the Level-1 region, by that much.
    Negative: outside it; its magnitude is how far the value must move to
    reach Level 1. Zero: on the boundary (Level 1). ``None`` when the
    distance is not finite (a stable spiral, an unbounded side) or not
    expressible in the value's unit (an unstable aperiodic mode).
    Example: Category B short-period damping 0.355 against Level 1
    0.30-2.00 gives margin +0.055; 0.28 gives -0.02 (Level 2).
Estimate
    A verdict whose mode rests on data the aircraft file marks as assumed
    (its ``assumed`` table, ``docs/aircraft-format.md``) is an estimate: the
    Level is shown as ``"3 (estimate)"`` and its JSON entry carries
    ``"estimate": true`` and ``"basis"``, what was assumed.

Notes
-----
A two-dimensional region of a figure (CAP band and omega floor) is checked as
two one-dimensional criteria. Because the Level regions are nested, the
worst of the two Levels equals the Level of the two-dimensional region.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from phugoid.errors import DataError
from phugoid.io.tables import render
from phugoid.qualities.mil_f_8785c import SPECIFICATION, Bands, data

__all__ = [
    "Criterion",
    "QualityReport",
    "format_level",
    "format_band",
    "graded_criterion",
    "finite_number",
    "CRITERION_UNITS",
]

#: Unit of each criterion's value, margin and limits, as printed ("-": dimensionless):
#: CAP = omega_n^2/(n/alpha) [(rad/s)^2/(g/rad)] (MIL-F-8785C 3.2.2.1.1), written 1/(g s^2);
#: the pitch bandwidth omega_BW [rad/s] (MIL-STD-1797A). ``"overall"`` has no value.
CRITERION_UNITS = {
    "zeta": "-",
    "cap": "1/(g s^2)",
    "omega_n": "rad/s",
    "zeta_omega_n": "rad/s",
    "tau": "s",
    "t_double": "s",
    "bandwidth": "rad/s",
    "overall": "",
}


# ---------------------------------------------------------------------------
# Result objects
# ---------------------------------------------------------------------------
def _json_float(x: float | None) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass(frozen=True)
class Criterion:
    """One requirement checked against one mode.

    Attributes
    ----------
    mode : str
        Mode name, one of :data:`~phugoid.qualities.mil_f_8785c.MODES`.
    criterion : str
        What is checked: ``"zeta"``, ``"cap"``, ``"omega_n"``,
        ``"zeta_omega_n"``, ``"tau"``, ``"t_double"`` or ``"overall"``.
    value : float or None
        The checked quantity in its unit (zeta [-], CAP [(rad/s)^2/(g/rad)],
        omega_n and zeta*omega_n [rad/s], tau and t_double [s]); ``None`` for
        an ``"overall"`` entry; ``math.inf`` for the time to double of a
        stable mode.
    level : int
        1, 2, 3, or 4 (worse than Level 3).
    margin : float or None
        Signed distance to the nearest Level-1 boundary in the unit of
        ``value`` (positive inside Level 1; see the module docstring).
    paragraph : str
        The paragraph of the specification the limits come from.
    limits : tuple of (level, low, high)
        The band in which ``value`` must lie for each Level 1-3
        (``-inf``/``inf`` for no bound).
    verified : bool
        True when every limit used was verified against a transcription of
        the specification's text (see the data file); False otherwise.
    note : str
        How the limits were sourced when not verified, or why a check was
        interpreted; empty otherwise.
    estimate : bool
        True when the mode's numbers rest on data the aircraft file marks as
        assumed, so the verdict is an estimate.
    basis : str
        What was assumed (from the aircraft file) when ``estimate``; empty
        otherwise.
    """

    mode: str
    criterion: str
    value: float | None
    level: int
    margin: float | None
    paragraph: str
    limits: Bands = ()
    verified: bool = True
    note: str = ""
    estimate: bool = False
    basis: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: mode, criterion, value, level, margin, paragraph.

        Non-finite floats become ``None`` (JSON ``null``). An estimate also
        has ``"estimate": true`` and ``"basis"`` (the keys are absent
        otherwise).
        """
        out: dict[str, Any] = {
            "mode": self.mode,
            "criterion": self.criterion,
            "value": _json_float(self.value),
            "level": int(self.level),
            "margin": _json_float(self.margin),
            "paragraph": self.paragraph,
        }
        if self.estimate:
            out.update(estimate=True, basis=self.basis)
        return out

    @property
    def unit(self) -> str:
        """Unit of ``value``, ``margin`` and ``limits`` (:data:`CRITERION_UNITS`): ``"-"`` for a
        dimensionless one, ``""`` for an ``"overall"`` entry (no value)."""
        return CRITERION_UNITS.get(self.criterion, "")

    def value_text(self) -> str:
        """The value as printed in tables: a time to double of a mode that does not diverge is
        ``"stable"`` (it is infinite), other values to 4 significant digits."""
        if self.value is not None and math.isinf(self.value) and self.value > 0 and self.criterion == "t_double":
            return "stable"
        return _fmt(self.value)

    def level_text(self) -> str:
        """The Level as printed in tables, e.g. ``"3"`` or ``"3 (estimate)"``."""
        return format_level(self.level, estimate=self.estimate)


@dataclass(frozen=True)
class QualityReport:
    """Flying-qualities verdicts of one flight condition.

    Attributes
    ----------
    aircraft_class : str
        Aircraft class as given (``"II"`` kept as ``"II"``).
    category : str
        Flight Phase Category, ``"A"``, ``"B"`` or ``"C"``.
    modes : tuple of Criterion
        Every criterion checked, grouped by mode in
        :data:`~phugoid.qualities.mil_f_8785c.MODES` order (without the
        ``"overall"`` entries; see :attr:`summary`).
    specification : str
        ``"MIL-F-8785C"``.
    notes : tuple of str
        Checks that were skipped and why (e.g. no n/alpha for CAP), and
        which verdicts are estimates and what they rest on.
    """

    aircraft_class: str
    category: str
    modes: tuple[Criterion, ...]
    specification: str = SPECIFICATION
    notes: tuple[str, ...] = ()

    # -- summaries --------------------------------------------------------
    def mode_names(self) -> tuple[str, ...]:
        """Names of the modes checked, in report order."""
        seen: list[str] = []
        for c in self.modes:
            if c.mode not in seen:
                seen.append(c.mode)
        return tuple(seen)

    def criteria(self, mode: str) -> tuple[Criterion, ...]:
        """The criteria checked for ``mode`` (empty if not checked)."""
        return tuple(c for c in self.modes if c.mode == mode)

    def overall(self, mode: str) -> Criterion | None:
        """Summary entry of ``mode``: the worst Level over its criteria.

        ``value`` and ``margin`` are ``None`` (the criteria have different
        units); ``paragraph`` lists the paragraphs of the criteria that set
        the worst Level; ``verified`` is True only if all the mode's criteria
        are verified; ``estimate`` is True if any of them is an estimate.
        """
        crits = self.criteria(mode)
        if not crits:
            return None
        worst = max(c.level for c in crits)
        paragraphs: list[str] = []
        for c in crits:
            if c.level == worst and c.paragraph not in paragraphs:
                paragraphs.append(c.paragraph)
        bases: list[str] = []
        for c in crits:
            if c.estimate and c.basis not in bases:
                bases.append(c.basis)
        return Criterion(mode=mode, criterion="overall", value=None, level=worst,
                         margin=None, paragraph=", ".join(paragraphs),
                         verified=all(c.verified for c in crits),
                         estimate=any(c.estimate for c in crits), basis="; ".join(bases))

    @property
    def summary(self) -> tuple[Criterion, ...]:
        """One ``"overall"`` entry per mode checked."""
        return tuple(self.overall(m) for m in self.mode_names())  # type: ignore[misc]

    def level(self, mode: str) -> int | None:
        """Worst Level of ``mode``, or None when it was not checked."""
        o = self.overall(mode)
        return None if o is None else o.level

    def level_text(self, mode: str) -> str:
        """Worst Level of ``mode`` as printed: ``"1"`` ... ``">3"``, ``"3 (estimate)"``, ``"-"``."""
        o = self.overall(mode)
        return "-" if o is None else o.level_text()

    @property
    def worst_level(self) -> int | None:
        """Worst Level over all modes checked (None if nothing was checked)."""
        levels = [c.level for c in self.modes]
        return max(levels) if levels else None

    # -- output -----------------------------------------------------------
    def entries(self) -> tuple[Criterion, ...]:
        """Criteria and summaries in output order: each mode's criteria, then its overall."""
        out: list[Criterion] = []
        for m in self.mode_names():
            out.extend(self.criteria(m))
            out.append(self.overall(m))  # type: ignore[arg-type]
        return tuple(out)

    def units(self) -> dict[str, str]:
        """``{criterion: unit}`` of the criteria checked (their value, margin and limits; see
        :data:`CRITERION_UNITS`), in output order, without ``"overall"``."""
        return {c.criterion: c.unit for c in self.modes}

    def to_dict(self) -> dict[str, Any]:
        """``{"class": ..., "category": ..., "modes": [entry, ...]}``.

        One entry per criterion checked, each mode followed by its summary
        entry with ``"criterion": "overall"``; entries have the keys mode,
        criterion, value, level, margin, paragraph, and an estimate also
        ``estimate`` and ``basis`` (see :meth:`Criterion.to_dict`).
        """
        return {
            "class": self.aircraft_class,
            "category": self.category,
            "modes": [c.to_dict() for c in self.entries()],
        }

    def table(self) -> str:
        """Plain-text table of the verdicts (no pandas needed), as ``phugoid qualities`` prints it.

        The ``unit`` column is that of the value, the margin and the Level limits of the row
        (:data:`CRITERION_UNITS`; ``-`` dimensionless).
        """
        head = ("mode", "criterion", "value", "unit", "level", "margin", "Level 1", "Level 2",
                "Level 3", "paragraph")
        rows = []
        for c in self.entries():
            bands = {lv: (lo, hi) for lv, lo, hi in c.limits}
            cols = [format_band(bands.get(lv)) for lv in (1, 2, 3)]
            if c.mode == "phugoid" and c.criterion == "zeta":
                cols[2] = f"T2>={data()['phugoid']['level3_t_double_min_s']:g}s"
            rows.append((
                c.mode if c.criterion != "overall" else "",
                c.criterion + ("" if c.verified else " *"),
                c.value_text(),
                c.unit,
                c.level_text(),
                _fmt(c.margin, signed=True),
                *cols,
                c.paragraph,
            ))
        # numbers right-aligned, one format per column (phugoid.io.tables.render)
        lines = [render(head, rows, title=f"{self.specification}  class {self.aircraft_class}  "
                                          f"category {self.category}")]
        if any(not c.verified for c in self.modes):
            lines.append("* limits not verified against the specification's text "
                         "(see docs/flying-qualities.md)")
        lines.extend(f"note: {n}" for n in self.notes)
        return "\n".join(lines)

    def __str__(self) -> str:  # pragma: no cover - thin
        return self.table()


# ---------------------------------------------------------------------------
# Text
# ---------------------------------------------------------------------------
def _fmt(x: float | None, *, signed: bool = False) -> str:
    if x is None:
        return "-"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:+.4g}" if signed else f"{x:.4g}"


def format_level(level: int | None, *, estimate: bool = False) -> str:
    """A Level as printed in tables.

    ``"1"``, ``"2"``, ``"3"``, ``">3"`` (worse than 3), ``"-"`` (none); with
    ``estimate`` (the verdict rests on assumed data) `` (estimate)`` is
    appended, e.g. ``"3 (estimate)"``.
    """
    if level is None:
        return "-"
    text = ">3" if level >= 4 else str(level)
    return f"{text} (estimate)" if estimate else text


def format_band(band: tuple[float, float] | None, *, unicode: bool = False) -> str:
    """A limit band (lo, hi) as text: ``">=0.3"``, ``"0.3-2"``, ``"any"``, ``"stable"`` (``≥``/``≤`` with unicode)."""
    if band is None:
        return ""
    ge, le, dash = ("≥ ", "≤ ", " - ") if unicode else (">=", "<=", "-")
    lo, hi = band
    if lo == math.inf:  # value must be infinite: e.g. "no divergence" (time to double)
        return "stable"
    if math.isinf(lo) and math.isinf(hi):
        return "any"
    if math.isinf(hi):
        return f"{ge}{lo:.4g}"
    if math.isinf(lo):
        return f"{le}{hi:.4g}"
    return f"{lo:.4g}{dash}{hi:.4g}"


# ---------------------------------------------------------------------------
# Grading
# ---------------------------------------------------------------------------
def _grade(value: float, bands: Bands) -> int:
    for level, lo, hi in bands:
        if lo <= value <= hi:
            return level
    return 4


def _margin(value: float, lo: float, hi: float) -> float:
    """Signed distance from value to the band [lo, hi] (positive inside)."""
    if lo <= value <= hi:
        d = math.inf
        if math.isfinite(lo):
            d = min(d, value - lo)
        if math.isfinite(hi):
            d = min(d, hi - value)
        return d
    return -(lo - value) if value < lo else -(value - hi)


def graded_criterion(mode: str, name: str, value: float, bands: Bands, paragraph: str, *,
                     verified: bool = True, note: str = "") -> Criterion:
    """Grade ``value`` against ``bands``: the best Level whose band holds it, and the margin.

    Parameters
    ----------
    mode, name : str
        Mode and criterion names.
    value : float
        The checked quantity, in the unit of ``bands``.
    bands : tuple of (level, low, high)
        Level 1-3 bands, Level 1 first (closed intervals).
    paragraph : str
        Paragraph of the specification.
    verified : bool
        Whether the limits were verified against the specification's text.
    note : str
        How unverified limits were sourced.

    Returns
    -------
    Criterion
        Level 4 when no band holds ``value``; margin to the Level-1 band
        (None when not finite).
    """
    level = _grade(value, bands)
    _, lo1, hi1 = bands[0]
    margin = _margin(value, lo1, hi1)
    return Criterion(mode=mode, criterion=name, value=value, level=level,
                     margin=margin if math.isfinite(margin) else None,
                     paragraph=paragraph, limits=bands, verified=verified, note=note)


def finite_number(name: str, x: float) -> float:
    """``float(x)``, or a :class:`~phugoid.errors.DataError` naming ``name`` if not a finite number."""
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise DataError(f"{name} must be a number, got {x!r}", key=name) from None
    if not math.isfinite(v):
        raise DataError(f"{name} must be finite, got {v}", key=name)
    return v

