"""MIL-F-8785C flying-qualities requirements for the classical modes.

Each function takes plain numbers (SI, radians) and returns a tuple of
:class:`Criterion`, one per requirement checked; :func:`evaluate` gathers
them into a :class:`QualityReport`. The limits live in
``phugoid/data/mil_f_8785c.toml`` with their paragraph, table and
verification status; nothing numeric about the specification is written in
this module.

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
Aircraft class
    ``"I"``, ``"II-L"``, ``"II-C"``, ``"III"``, ``"IV"`` (arabic 1-4 also
    accepted). Plain ``"II"`` is accepted and means **II-L** (land-based)
    wherever the specification distinguishes II-L from II-C (Category C rows
    of Tables VI and VII, and Figure 3); elsewhere both are Class II.
Category
    Flight Phase Category ``"A"``, ``"B"`` or ``"C"`` (1.3.2).

Notes
-----
Paragraphs implemented (MIL-F-8785C, 5 November 1980):
3.2.1.2 phugoid; 3.2.2.1.1 short-period frequency via the control
anticipation parameter CAP = omega_nsp**2 / (n/alpha) (Figures 1-3);
3.2.2.1.2 short-period damping (Table IV); 3.3.1.1 dutch roll (Table VI);
3.3.1.2 roll-mode time constant (Table VII); 3.3.1.3 spiral time to double
(Table VIII). Optionally the MIL-HDBK-1797 (MIL-STD-1797A App. A 4.2.1.2)
CAP form replaces the Figure 1-3 frequency check. What was verified against
the specification's text, and how, is recorded in the data file and in
``docs/flying-qualities.md``.

A two-dimensional region of a figure (CAP band and omega floor) is checked as
two one-dimensional criteria. Because the Level regions are nested, the
worst of the two Levels equals the Level of the two-dimensional region.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterable

from phugoid.errors import DataError

__all__ = [
    "Criterion",
    "QualityReport",
    "MODES",
    "SPECIFICATION",
    "normalize_class",
    "normalize_category",
    "phugoid",
    "short_period",
    "dutch_roll",
    "roll_mode",
    "spiral",
    "evaluate",
    "evaluate_modes",
    "limits",
    "data",
]

SPECIFICATION = "MIL-F-8785C"
DATA_FILE = Path(__file__).resolve().parent.parent / "data" / "mil_f_8785c.toml"

#: Mode names used in results, in report order.
MODES = ("short_period", "phugoid", "dutch_roll", "roll_mode", "spiral")

_CLASSES = ("I", "II-L", "II-C", "III", "IV")
_CLASS_ALIASES = {
    "1": "I", "I": "I",
    "2": "II-L", "II": "II-L", "II-L": "II-L", "IIL": "II-L",
    "II-C": "II-C", "IIC": "II-C", "2C": "II-C", "2-C": "II-C", "2L": "II-L", "2-L": "II-L",
    "3": "III", "III": "III",
    "4": "IV", "IV": "IV",
}
_DISPLAY = {"1": "I", "2": "II", "3": "III", "4": "IV", "2L": "II-L", "2-L": "II-L",
            "2C": "II-C", "2-C": "II-C", "IIL": "II-L", "IIC": "II-C"}

Bands = tuple[tuple[int, float, float], ...]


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
        Mode name, one of :data:`MODES`.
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

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: mode, criterion, value, level, margin, paragraph.

        Non-finite floats become ``None`` (JSON ``null``).
        """
        return {
            "mode": self.mode,
            "criterion": self.criterion,
            "value": _json_float(self.value),
            "level": int(self.level),
            "margin": _json_float(self.margin),
            "paragraph": self.paragraph,
        }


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
        Every criterion checked, grouped by mode in :data:`MODES` order
        (without the ``"overall"`` entries; see :attr:`summary`).
    specification : str
        ``"MIL-F-8785C"``.
    notes : tuple of str
        Checks that were skipped and why (e.g. no n/alpha for CAP).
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
        are verified.
        """
        crits = self.criteria(mode)
        if not crits:
            return None
        worst = max(c.level for c in crits)
        paragraphs: list[str] = []
        for c in crits:
            if c.level == worst and c.paragraph not in paragraphs:
                paragraphs.append(c.paragraph)
        return Criterion(mode=mode, criterion="overall", value=None, level=worst,
                         margin=None, paragraph=", ".join(paragraphs),
                         verified=all(c.verified for c in crits))

    @property
    def summary(self) -> tuple[Criterion, ...]:
        """One ``"overall"`` entry per mode checked."""
        return tuple(self.overall(m) for m in self.mode_names())  # type: ignore[misc]

    def level(self, mode: str) -> int | None:
        """Worst Level of ``mode``, or None when it was not checked."""
        o = self.overall(mode)
        return None if o is None else o.level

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

    def to_dict(self) -> dict[str, Any]:
        """``{"class": ..., "category": ..., "modes": [entry, ...]}``.

        One entry per criterion checked, each mode followed by its summary
        entry with ``"criterion": "overall"``; entries have exactly the keys
        mode, criterion, value, level, margin, paragraph.
        """
        return {
            "class": self.aircraft_class,
            "category": self.category,
            "modes": [c.to_dict() for c in self.entries()],
        }

    def table(self) -> str:
        """Plain-text table of the verdicts (no pandas needed)."""
        head = ("mode", "criterion", "value", "level", "margin", "Level 1", "Level 2",
                "Level 3", "paragraph")
        rows = [head]
        for c in self.entries():
            bands = {lv: (lo, hi) for lv, lo, hi in c.limits}
            cols = [format_band(bands.get(lv)) for lv in (1, 2, 3)]
            if c.mode == "phugoid" and c.criterion == "zeta":
                cols[2] = f"T2>={data()['phugoid']['level3_t_double_min_s']:g}s"
            rows.append((
                c.mode if c.criterion != "overall" else "",
                c.criterion + ("" if c.verified else " *"),
                _fmt(c.value),
                format_level(c.level),
                _fmt(c.margin, signed=True),
                *cols,
                c.paragraph,
            ))
        widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
        lines = [f"{self.specification}  class {self.aircraft_class}  category {self.category}"]
        for k, r in enumerate(rows):
            lines.append("  ".join(s.ljust(w) for s, w in zip(r, widths)).rstrip())
            if k == 0:
                lines.append("  ".join("-" * w for w in widths))
        if any(not c.verified for c in self.modes):
            lines.append("* limits not verified against the specification's text "
                         "(see docs/flying-qualities.md)")
        lines.extend(f"note: {n}" for n in self.notes)
        return "\n".join(lines)

    def __str__(self) -> str:  # pragma: no cover - thin
        return self.table()


def _fmt(x: float | None, *, signed: bool = False) -> str:
    if x is None:
        return "-"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:+.4g}" if signed else f"{x:.4g}"


def format_level(level: int | None) -> str:
    """A Level as printed in tables: ``"1"``, ``"2"``, ``"3"``, ``">3"`` (worse than 3), ``"-"`` (none)."""
    if level is None:
        return "-"
    return ">3" if level >= 4 else str(level)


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
# Data
# ---------------------------------------------------------------------------
@lru_cache(maxsize=1)
def data() -> dict[str, Any]:
    """The parsed limits file ``phugoid/data/mil_f_8785c.toml`` (cached).

    Returns
    -------
    dict
        The TOML content; treat it as read-only.
    """
    try:
        with open(DATA_FILE, "rb") as fh:
            return tomllib.load(fh)
    except (OSError, tomllib.TOMLDecodeError) as exc:  # pragma: no cover - packaging error
        raise DataError(f"cannot read the flying-qualities limits: {exc}",
                        source=str(DATA_FILE)) from exc


def normalize_class(aircraft_class: str) -> str:
    """Canonical class name used for table look-up.

    Parameters
    ----------
    aircraft_class : str
        ``"I"``, ``"II"``, ``"II-L"``, ``"II-C"``, ``"III"``, ``"IV"`` or
        arabic ``"1"``-``"4"`` (case-insensitive). ``"II"`` maps to ``"II-L"``.

    Returns
    -------
    str
        One of ``"I"``, ``"II-L"``, ``"II-C"``, ``"III"``, ``"IV"``.
    """
    key = str(aircraft_class).strip().upper().replace(" ", "")
    try:
        return _CLASS_ALIASES[key]
    except KeyError:
        raise DataError(f"aircraft class '{aircraft_class}' is not one of I, II, II-L, II-C, "
                        "III, IV (MIL-F-8785C 1.3)", key="class") from None


def _display_class(aircraft_class: str) -> str:
    key = str(aircraft_class).strip().upper().replace(" ", "")
    normalize_class(key)
    return _DISPLAY.get(key, key)


def normalize_category(category: str) -> str:
    """Canonical Flight Phase Category ``"A"``, ``"B"`` or ``"C"`` (1.3.2)."""
    key = str(category).strip().upper()
    if key not in ("A", "B", "C"):
        raise DataError(f"flight phase category '{category}' is not one of A, B, C "
                        "(MIL-F-8785C 1.3.2)", key="category")
    return key


def _finite(name: str, x: float) -> float:
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise DataError(f"{name} must be a number, got {x!r}", key=name) from None
    if not math.isfinite(v):
        raise DataError(f"{name} must be finite, got {v}", key=name)
    return v


# ---------------------------------------------------------------------------
# Grading helpers
# ---------------------------------------------------------------------------
def _nest_min(mins: list[float]) -> list[float]:
    """Make per-Level minimums nested: a Level-k minimum is at least every worse Level's."""
    out = list(mins)
    for k in range(len(out) - 2, -1, -1):
        out[k] = max(out[k], out[k + 1])
    return out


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


def _criterion(mode: str, name: str, value: float, bands: Bands, paragraph: str, *,
               verified: bool = True, note: str = "") -> Criterion:
    level = _grade(value, bands)
    _, lo1, hi1 = bands[0]
    margin = _margin(value, lo1, hi1)
    return Criterion(mode=mode, criterion=name, value=value, level=level,
                     margin=margin if math.isfinite(margin) else None,
                     paragraph=paragraph, limits=bands, verified=verified, note=note)


def _status_note(section: dict[str, Any]) -> tuple[bool, str]:
    verified = bool(section.get("verified", False))
    note = "" if verified else f"{section.get('status', 'unverified')}: {section.get('how', '')}"
    return verified, note


def _classes_match(row: dict[str, Any], cls: str) -> bool:
    return cls in row["classes"]


def _category_match(row: dict[str, Any], cat: str) -> bool:
    return row["category"] in (cat, "*")


# ---------------------------------------------------------------------------
# Limits
# ---------------------------------------------------------------------------
def _sp_damping_bands(cat: str) -> Bands:
    t = data()["short_period"]["damping"][cat]
    return tuple((k, float(t[f"level{k}"][0]), float(t[f"level{k}"][1])) for k in (1, 2, 3))


def _sp_cap_bands(cat: str, cap_form: str) -> tuple[Bands, dict[str, Any], str]:
    sp = data()["short_period"]
    if cap_form == "8785C":
        t = sp["frequency"]["cap"][cat]
        meta, paragraph = t, sp["frequency"]["paragraph"]
    else:
        t = sp["cap_1797"][cat]
        meta, paragraph = sp["cap_1797"], sp["cap_1797"]["paragraph"]
    bands = tuple((k, float(t[f"level{k}"][0]), float(t[f"level{k}"][1])) for k in (1, 2, 3))
    return bands, meta, paragraph


def _sp_floor(cls: str, cat: str) -> tuple[Bands, dict[str, Any]] | None:
    for row in data()["short_period"]["frequency"].get("omega_n_floor", []):
        if row["category"] == cat and _classes_match(row, cls):
            mins = _nest_min([float(row.get(f"level{k}", -math.inf)) for k in (1, 2, 3)])
            bands = tuple((k, m, math.inf) for k, m in zip((1, 2, 3), mins))
            return bands, row
    return None


def _dr_rows(cls: str, cat: str, flight_phase: str | None) -> list[dict[str, Any]]:
    rows = data()["dutch_roll"]["rows"]
    chosen: list[dict[str, Any]] = []
    phase = None if flight_phase is None else str(flight_phase).strip().upper()
    for level in (1, 2, 3):
        cands = [r for r in rows if r["level"] == level and _category_match(r, cat)
                 and _classes_match(r, cls)]
        special = [r for r in cands if "flight_phases" in r]
        plain = [r for r in cands if "flight_phases" not in r]
        if phase is not None and any(phase in r["flight_phases"] for r in special):
            row = next(r for r in special if phase in r["flight_phases"])
        elif plain:
            row = plain[0]
        else:  # pragma: no cover - data file error
            raise DataError(f"no Table VI row for Level {level}, category {cat}, class {cls}",
                            source=str(DATA_FILE))
        chosen.append(row)
    return chosen


def _nan_to(x: float, default: float) -> float:
    x = float(x)
    return default if math.isnan(x) else x


def limits(mode: str, *, aircraft_class: str, category: str, cap_form: str = "8785C",
           omega_n: float | None = None, phi_beta: float | None = None,
           flight_phase: str | None = None) -> dict[str, Bands]:
    """Per-criterion Level bands of a mode, e.g. for drawing boundaries on charts.

    Parameters
    ----------
    mode : str
        One of :data:`MODES`.
    aircraft_class : str
        Aircraft class (see :func:`normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion: MIL-F-8785C Figures 1-3 (CAP band
        and omega_n floor) or the MIL-HDBK-1797 CAP form (CAP band only).
    omega_n : float, optional
        Dutch-roll natural frequency [rad/s]; needed only for the Class III
        zeta*omega_n relief and the |phi/beta| increment.
    phi_beta : float, optional
        Dutch-roll |phi/beta|_d [rad/rad].
    flight_phase : str, optional
        Flight phase code (e.g. ``"CO"``, ``"GA"``) for the Table VI row
        specific to Category A Class IV air-to-air combat and ground attack.

    Returns
    -------
    dict
        Criterion name -> ``((level, low, high), ...)`` for Levels 1-3, in
        the criterion's unit (CAP [(rad/s)^2/(g/rad)], omega_n [rad/s],
        tau and t_double [s]).

    Notes
    -----
    Values and their paragraphs are in ``phugoid/data/mil_f_8785c.toml``.
    """
    cls = normalize_class(aircraft_class)
    cat = normalize_category(category)
    cap_form = _cap_form(cap_form)
    d = data()
    if mode == "short_period":
        out: dict[str, Bands] = {"zeta": _sp_damping_bands(cat)}
        out["cap"] = _sp_cap_bands(cat, cap_form)[0]
        if cap_form == "8785C":
            floor = _sp_floor(cls, cat)
            if floor is not None:
                out["omega_n"] = floor[0]
        return out
    if mode == "phugoid":
        p = d["phugoid"]
        return {"zeta": ((1, float(p["level1_zeta_min"]), math.inf),
                         (2, float(p["level2_zeta_min"]), math.inf)),
                "t_double": ((3, float(p["level3_t_double_min_s"]), math.inf),)}
    if mode == "dutch_roll":
        rows = _dr_rows(cls, cat, flight_phase)
        dr = d["dutch_roll"]
        zmins = _nest_min([float(r["zeta_min"]) for r in rows])
        wmins = _nest_min([float(r["omega_n_min"]) for r in rows])
        zw = [_nan_to(r["zeta_omega_n_min"], -math.inf) for r in rows]
        if phi_beta is not None and omega_n is not None:
            x = float(omega_n) ** 2 * abs(float(phi_beta))
            if x > float(dr["phi_beta_threshold"]):
                inc = dr["phi_beta_increment"]
                zw = [max(m, 0.0) + float(inc[f"level{k}"]) * (x - float(dr["phi_beta_threshold"]))
                      for k, m in zip((1, 2, 3), zw)]
        if cls == "III" and omega_n is not None:
            cap = float(dr["class_III_zeta_cap"]) * float(omega_n)
            zw = [min(m, cap) for m in zw]
        zw = _nest_min(zw)
        return {
            "zeta": tuple((k, m, math.inf) for k, m in zip((1, 2, 3), zmins)),
            "zeta_omega_n": tuple((k, m, math.inf) for k, m in zip((1, 2, 3), zw)),
            "omega_n": tuple((k, m, math.inf) for k, m in zip((1, 2, 3), wmins)),
        }
    if mode == "roll_mode":
        for row in d["roll_mode"]["rows"]:
            if row["category"] == cat and _classes_match(row, cls):
                return {"tau": tuple((k, -math.inf, float(m))
                                     for k, m in zip((1, 2, 3), row["max_s"]))}
        raise DataError(f"no Table VII row for category {cat}, class {cls}",  # pragma: no cover
                        source=str(DATA_FILE))
    if mode == "spiral":
        mins = d["spiral"][cat]["min_s"]
        return {"t_double": tuple((k, float(m), math.inf) for k, m in zip((1, 2, 3), mins))}
    raise DataError(f"mode '{mode}' is not one of {', '.join(MODES)}", key="mode")


def _cap_form(cap_form: str) -> str:
    key = str(cap_form).strip().upper().replace("MIL-HDBK-", "").replace("MIL-F-", "")
    if key in ("8785C", "8785"):
        return "8785C"
    if key in ("1797", "1797A"):
        return "1797"
    raise DataError(f"cap_form '{cap_form}' is not '8785C' or '1797'", key="cap_form")


# ---------------------------------------------------------------------------
# Per-mode checks
# ---------------------------------------------------------------------------
def phugoid(zeta: float | None, omega_n: float | None = None, *,
            t_double_s: float | None = None) -> tuple[Criterion, ...]:
    """Phugoid stability, MIL-F-8785C 3.2.1.2.

    Parameters
    ----------
    zeta : float or None
        Phugoid damping ratio [-]. ``None`` when the phugoid has split into
        two real roots (no oscillation).
    omega_n : float, optional
        Phugoid natural frequency [rad/s]; used to get the time to double of
        an unstable oscillation when ``t_double_s`` is not given.
    t_double_s : float, optional
        Time to double amplitude [s] of an unstable phugoid; ``None`` or
        ``math.inf`` when it does not diverge.

    Returns
    -------
    tuple of Criterion
        One criterion: ``"zeta"`` for an oscillatory phugoid, ``"t_double"``
        for a non-oscillatory one.

    Notes
    -----
    Level 1 zeta >= 0.04, Level 2 zeta >= 0, Level 3 T2 >= 55 s (3.2.1.2).
    Margin is zeta - 0.04. A phugoid split into two real roots is not an
    oscillation; it is graded under 3.2.1.1 instead: no aperiodic airspeed
    divergence for Levels 1 and 2, and a time to double of at least 6 s for
    Level 3. So two stable real roots are Level 1, and a divergent one is
    Level 3 if T2 >= 6 s, else worse than Level 3 (margin ``None``: the
    Level-1 boundary is "no divergence", not a time).
    """
    p = data()["phugoid"]
    verified, note = _status_note(p)
    para = p["paragraph"]
    z1, z2 = float(p["level1_zeta_min"]), float(p["level2_zeta_min"])
    t3 = float(p["level3_t_double_min_s"])
    bands: Bands = ((1, z1, math.inf), (2, z2, math.inf))
    t2 = math.inf if t_double_s is None else float(t_double_s)
    if t2 <= 0 or math.isnan(t2):
        raise DataError(f"t_double_s must be positive [s] (None for a non-divergent mode), got "
                        f"{t_double_s}", key="t_double_s")
    if zeta is None:
        ss = data()["speed_stability"]
        sv, snote = _status_note(ss)
        t6 = float(ss["level3_t_double_min_s"])
        level = 1 if math.isinf(t2) else (3 if t2 >= t6 else 4)
        return (Criterion("phugoid", "t_double", t2, level, None, ss["paragraph"],
                          ((1, math.inf, math.inf), (2, math.inf, math.inf), (3, t6, math.inf)),
                          sv, snote or "non-oscillatory phugoid: graded as an aperiodic "
                          "airspeed divergence (3.2.1.1)"),)
    z = _finite("zeta", zeta)
    c = _criterion("phugoid", "zeta", z, bands, para, verified=verified, note=note)
    if c.level == 4:  # unstable oscillation: Level 3 if T2 >= 55 s
        if math.isinf(t2) and omega_n is not None:
            w = _finite("omega_n", omega_n)
            t2 = math.log(2.0) / (-z * w) if z < 0 and w > 0 else math.inf
        if math.isinf(t2):
            raise DataError("an unstable phugoid (zeta < 0) needs t_double_s or omega_n to be "
                            "graded against 3.2.1.2 c", key="t_double_s")
        level = 3 if t2 >= t3 else 4
        c = Criterion(c.mode, c.criterion, c.value, level, c.margin, para, bands, verified,
                      (note + "; " if note else "")
                      + f"zeta < 0: Level 3 needs T2 >= {t3:g} s; T2 = {t2:.4g} s")
    return (c,)


def short_period(omega_n: float, zeta: float, n_alpha: float | None = None, *,
                 aircraft_class: str, category: str,
                 cap_form: str = "8785C") -> tuple[Criterion, ...]:
    """Short-period damping (3.2.2.1.2) and frequency (3.2.2.1.1).

    Parameters
    ----------
    omega_n : float
        Short-period natural frequency omega_nsp [rad/s].
    zeta : float
        Short-period damping ratio zeta_sp [-].
    n_alpha : float, optional
        Steady normal load factor per angle of attack n/alpha [g/rad]. When
        omitted the CAP criterion is skipped.
    aircraft_class : str
        Aircraft class (see :func:`normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    cap_form : {"8785C", "1797"}
        ``"8785C"``: Figures 1-3, CAP band plus omega_nsp floor.
        ``"1797"``: MIL-HDBK-1797 CAP form, CAP band only.

    Returns
    -------
    tuple of Criterion
        ``"zeta"`` (Table IV), ``"cap"`` when ``n_alpha`` is given, and
        ``"omega_n"`` when the figure has a floor for this category and class
        (Figures 1 and 3; Figure 2 has none).

    Notes
    -----
    CAP = omega_nsp**2 / (n/alpha) [(rad/s)^2/(g/rad)], the control
    anticipation parameter: the sloping boundaries of Figures 1-3 are lines
    of constant CAP (MIL-F-8785C 3.2.2.1.1).
    """
    cls = normalize_class(aircraft_class)
    cat = normalize_category(category)
    form = _cap_form(cap_form)
    w = _finite("omega_n", omega_n)
    z = _finite("zeta", zeta)
    if w <= 0:
        raise DataError(f"omega_n must be positive [rad/s], got {w}", key="omega_n")
    sp = data()["short_period"]
    out: list[Criterion] = []
    v, note = _status_note(sp["damping"])
    out.append(_criterion("short_period", "zeta", z, _sp_damping_bands(cat),
                          sp["damping"]["paragraph"], verified=v, note=note))
    if n_alpha is not None:
        na = _finite("n_alpha", n_alpha)
        if na <= 0:
            raise DataError(f"n_alpha must be positive [g/rad], got {na}", key="n_alpha")
        bands, meta, para = _sp_cap_bands(cat, form)
        v, note = _status_note(meta)
        out.append(_criterion("short_period", "cap", w * w / na, bands, para,
                              verified=v, note=note))
    if form == "8785C":
        floor = _sp_floor(cls, cat)
        if floor is not None:
            bands, row = floor
            v, note = _status_note(row)
            out.append(_criterion("short_period", "omega_n", w, bands,
                                  sp["frequency"]["paragraph"], verified=v, note=note))
    return tuple(out)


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
        Aircraft class (see :func:`normalize_class`).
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
    w = _finite("omega_n", omega_n)
    z = _finite("zeta", zeta)
    if w <= 0:
        raise DataError(f"omega_n must be positive [rad/s], got {w}", key="omega_n")
    if phi_beta is not None:
        _finite("phi_beta", phi_beta)
    dr = data()["dutch_roll"]
    lim = limits("dutch_roll", aircraft_class=cls, category=cat, omega_n=w,
                 phi_beta=phi_beta, flight_phase=flight_phase)
    v, note = _status_note(dr)
    para = dr["paragraph"]
    zw_note = note
    if cls == "III":
        zw_note = (zw_note + "; " if zw_note else "") + "Class III: minimum capped at 0.7*omega_n"
    return (
        _criterion("dutch_roll", "zeta", z, lim["zeta"], para, verified=v, note=note),
        _criterion("dutch_roll", "zeta_omega_n", z * w, lim["zeta_omega_n"], para,
                   verified=v, note=zw_note),
        _criterion("dutch_roll", "omega_n", w, lim["omega_n"], para, verified=v, note=note),
    )


def roll_mode(tau_s: float, *, aircraft_class: str, category: str) -> tuple[Criterion, ...]:
    """Roll-mode time constant, MIL-F-8785C 3.3.1.2 (Table VII).

    Parameters
    ----------
    tau_s : float
        Roll-mode time constant tau_R = -1/lambda_roll [s]; zero, negative or
        non-finite for a roll mode that does not converge.
    aircraft_class : str
        Aircraft class (see :func:`normalize_class`).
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
    v, note = _status_note(rm)
    t = float(tau_s)
    if not (math.isfinite(t) and t > 0):
        return (Criterion("roll_mode", "tau", t if not math.isnan(t) else None, 4, None,
                          rm["paragraph"], bands, v, "roll mode does not converge"),)
    return (_criterion("roll_mode", "tau", t, bands, rm["paragraph"], verified=v, note=note),)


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
    v, note = _status_note(sp)
    t = math.inf if t_double_s is None else float(t_double_s)
    if math.isnan(t) or t <= 0:
        raise DataError(f"t_double_s must be positive [s] (None for a stable spiral), got "
                        f"{t_double_s}", key="t_double_s")
    return (_criterion("spiral", "t_double", t, bands, sp["paragraph"], verified=v,
                       note=note),)


# ---------------------------------------------------------------------------
# Whole-condition evaluation
# ---------------------------------------------------------------------------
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
             cap_form: str = "8785C") -> QualityReport:
    """Check every mode given against MIL-F-8785C.

    Parameters
    ----------
    aircraft_class : str
        Aircraft class (see :func:`normalize_class`).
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
        means "not given" here (unlike :func:`spiral`).
    flight_phase : str, optional
        Flight phase code (``"CO"``, ``"GA"``...) for Table VI's special row.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion (see :func:`short_period`).

    Returns
    -------
    QualityReport
        A mode whose inputs are all None is not checked and not listed.
    """
    cat = normalize_category(category)
    shown = _display_class(aircraft_class)
    crits: list[Criterion] = []
    notes: list[str] = []
    if sp_omega_n is not None and sp_zeta is not None:
        crits += short_period(sp_omega_n, sp_zeta, n_alpha, aircraft_class=aircraft_class,
                              category=cat, cap_form=cap_form)
        if n_alpha is None:
            notes.append("short period: no n/alpha, CAP (3.2.2.1.1) not checked")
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
    return QualityReport(aircraft_class=shown, category=cat, modes=tuple(crits),
                         notes=tuple(notes))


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
                   cap_form: str = "8785C") -> QualityReport:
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
        Aircraft class (see :func:`normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    n_alpha : float, optional
        Normal load factor per angle of attack [g/rad].
    flight_phase : str, optional
        Flight phase code for Table VI's Category A Class IV row.
    cap_form : {"8785C", "1797"}
        Short-period frequency criterion.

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
    return QualityReport(report.aircraft_class, report.category, report.modes,
                         report.specification, report.notes + tuple(notes))
