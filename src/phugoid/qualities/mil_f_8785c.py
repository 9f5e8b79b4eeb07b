"""MIL-F-8785C limits: the data file, class and category names, and the Level bands.

The limits live in ``phugoid/data/mil_f_8785c.toml`` with their paragraph,
table and verification status; nothing numeric about the specification is
written in the code. This module reads that file and answers "which band
must a quantity lie in for Level 1, 2, 3" (:func:`limits`); the checks that
grade a mode against those bands are in :mod:`phugoid.qualities.longitudinal`
and :mod:`phugoid.qualities.lateral`.

Conventions
-----------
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
"""
from __future__ import annotations

import math
import tomllib
from functools import lru_cache
from pathlib import Path
from typing import Any

from phugoid.errors import DataError

__all__ = [
    "SPECIFICATION",
    "MODES",
    "DATA_FILE",
    "data",
    "normalize_class",
    "normalize_category",
    "normalize_cap_form",
    "display_class",
    "limits",
]

SPECIFICATION = "MIL-F-8785C"
DATA_FILE = Path(__file__).resolve().parent.parent / "data" / "mil_f_8785c.toml"

#: Mode names used in results, in report order.
MODES = ("short_period", "phugoid", "dutch_roll", "roll_mode", "spiral")

#: Level bands of one criterion: ``((level, low, high), ...)``, ``-inf``/``inf`` for no bound.
Bands = tuple[tuple[int, float, float], ...]

_CLASS_ALIASES = {
    "1": "I", "I": "I",
    "2": "II-L", "II": "II-L", "II-L": "II-L", "IIL": "II-L",
    "II-C": "II-C", "IIC": "II-C", "2C": "II-C", "2-C": "II-C", "2L": "II-L", "2-L": "II-L",
    "3": "III", "III": "III",
    "4": "IV", "IV": "IV",
}
_DISPLAY = {"1": "I", "2": "II", "3": "III", "4": "IV", "2L": "II-L", "2-L": "II-L",
            "2C": "II-C", "2-C": "II-C", "IIL": "II-L", "IIC": "II-C"}


# ---------------------------------------------------------------------------
# The data file and the names it is indexed by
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


def display_class(aircraft_class: str) -> str:
    """The class as shown in results: roman numerals, ``"II"`` kept as ``"II"``."""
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


def normalize_cap_form(cap_form: str) -> str:
    """``"8785C"`` (Figures 1-3) or ``"1797"`` (MIL-HDBK-1797 CAP form) from a spelling of either."""
    key = str(cap_form).strip().upper().replace("MIL-HDBK-", "").replace("MIL-F-", "")
    if key in ("8785C", "8785"):
        return "8785C"
    if key in ("1797", "1797A"):
        return "1797"
    raise DataError(f"cap_form '{cap_form}' is not '8785C' or '1797'", key="cap_form")


def status_note(section: dict[str, Any]) -> tuple[bool, str]:
    """(verified, note) of a data-file section: the note says how unverified limits were sourced."""
    verified = bool(section.get("verified", False))
    note = "" if verified else f"{section.get('status', 'unverified')}: {section.get('how', '')}"
    return verified, note


# ---------------------------------------------------------------------------
# Level bands, table by table
# ---------------------------------------------------------------------------
def _nest_min(mins: list[float]) -> list[float]:
    """Make per-Level minimums nested: a Level-k minimum is at least every worse Level's."""
    out = list(mins)
    for k in range(len(out) - 2, -1, -1):
        out[k] = max(out[k], out[k + 1])
    return out


def _classes_match(row: dict[str, Any], cls: str) -> bool:
    return cls in row["classes"]


def _category_match(row: dict[str, Any], cat: str) -> bool:
    return row["category"] in (cat, "*")


def _nan_to(x: float, default: float) -> float:
    x = float(x)
    return default if math.isnan(x) else x


def short_period_damping_bands(cat: str) -> Bands:
    """Table IV: short-period damping-ratio bands of category ``cat`` [-]."""
    t = data()["short_period"]["damping"][cat]
    return tuple((k, float(t[f"level{k}"][0]), float(t[f"level{k}"][1])) for k in (1, 2, 3))


def short_period_cap_bands(cat: str, cap_form: str) -> tuple[Bands, dict[str, Any], str]:
    """CAP bands [(rad/s)^2/(g/rad)], their data-file section and paragraph.

    ``cap_form`` ``"8785C"``: Figures 1-3 (3.2.2.1.1); ``"1797"``: MIL-HDBK-1797.
    """
    sp = data()["short_period"]
    if cap_form == "8785C":
        t = sp["frequency"]["cap"][cat]
        meta, paragraph = t, sp["frequency"]["paragraph"]
    else:
        t = sp["cap_1797"][cat]
        meta, paragraph = sp["cap_1797"], sp["cap_1797"]["paragraph"]
    bands = tuple((k, float(t[f"level{k}"][0]), float(t[f"level{k}"][1])) for k in (1, 2, 3))
    return bands, meta, paragraph


def short_period_floor(cls: str, cat: str) -> tuple[Bands, dict[str, Any]] | None:
    """Figures 1 and 3: omega_nsp floor bands [rad/s] and their row, or None (Figure 2)."""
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


def _dutch_roll_bands(cls: str, cat: str, omega_n: float | None, phi_beta: float | None,
                      flight_phase: str | None) -> dict[str, Bands]:
    """Table VI with its text: the |phi/beta| increment and the Class III zeta cap."""
    rows = _dr_rows(cls, cat, flight_phase)
    dr = data()["dutch_roll"]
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
    cap_form = normalize_cap_form(cap_form)
    d = data()
    if mode == "short_period":
        out: dict[str, Bands] = {"zeta": short_period_damping_bands(cat)}
        out["cap"] = short_period_cap_bands(cat, cap_form)[0]
        if cap_form == "8785C":
            floor = short_period_floor(cls, cat)
            if floor is not None:
                out["omega_n"] = floor[0]
        return out
    if mode == "phugoid":
        p = d["phugoid"]
        return {"zeta": ((1, float(p["level1_zeta_min"]), math.inf),
                         (2, float(p["level2_zeta_min"]), math.inf)),
                "t_double": ((3, float(p["level3_t_double_min_s"]), math.inf),)}
    if mode == "dutch_roll":
        return _dutch_roll_bands(cls, cat, omega_n, phi_beta, flight_phase)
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
