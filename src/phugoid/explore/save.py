"""The explorer's "save as": the modified aircraft as a phugoid aircraft file (TOML).

The file is the original document (its other conditions, geometry, ``[controls]``, ``[report]``
and texts as they were) with the explored condition's table written anew from the modified
:class:`~phugoid.aircraft.FlightCondition`, in the file's own unit system (``units``): altitude,
V, Mach, qbar, rho, alpha and gamma [rad], mass, g, the inertias, the trim coefficients and the
derivatives (form a: per rad, Roskam's u-derivatives, rates per c/2V, as loaded; form b:
absolute, in the condition's derivative axes).  The top-level ``notes`` say what was changed.
Written with ``tomli_w`` (no comments), checked to load before it is written, never over an
existing file or the original.
"""
from __future__ import annotations

import math
import os
import tomllib
from pathlib import Path
from typing import Mapping

from phugoid import units as U
from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import DataError
from phugoid.io.aircraft_toml import parse_aircraft
from phugoid.io.outputs import OutputFiles, same_file
from phugoid.io.schema import DIM_LAT, DIM_LON

__all__ = ["aircraft_document", "save_aircraft"]

_CONDITION_TEXTS = ("title", "source", "notes", "category", "assumed")


def _original(aircraft: Aircraft) -> dict:
    try:
        return tomllib.loads(Path(aircraft.path).read_text(encoding="utf-8-sig"))
    except (OSError, ValueError) as exc:
        raise DataError(f"cannot read the original file again to save a copy: {exc}",
                        source=aircraft.path or aircraft.name) from None


def _si_to(value: float, dim: str, system: str) -> float:
    return float(value) / U.factor(dim, system) + 0.0     # (+ 0.0: no "-0.0" in the file)


def _dimensional(derivs: Mapping[str, float], system: str) -> dict:
    L, F = U.factor("length", system), U.factor("force", system)
    table = {**DIM_LON, **DIM_LAT}
    out = {}
    for k, v in derivs.items():
        (kind, per), _, _ = table[k]
        f = (F if kind == "force" else F * L) / {"velocity": L, "rate": 1.0, "accel": L, "control": 1.0}[per]
        out[k] = float(v) / f + 0.0
    return out


def condition_table(cond: FlightCondition, raw: Mapping, system: str) -> dict:
    """The ``[conditions.NAME]`` table of ``cond`` in unit system ``system`` (module notes).

    ``raw`` is the condition's table in the original file (its texts, category and ``assumed``
    table are kept; its matrices, form c, are kept as they were)."""
    if cond.form == "matrix":
        return dict(raw)
    out = {k: raw[k] for k in _CONDITION_TEXTS if k in raw}
    for key, dim in (("altitude", "length"), ("V", "speed"), ("mach", "none"), ("qbar", "pressure"),
                     ("rho", "density")):
        v = getattr(cond, key)
        if math.isfinite(v):
            out[key] = _si_to(v, dim, system)
    out["alpha"] = float(cond.alpha0) + 0.0
    out["gamma"] = float(cond.gamma0) + 0.0
    out["mass"] = _si_to(cond.mass, "mass", system)
    out["g"] = _si_to(cond.g, "accel", system)
    out["inertia_axes"] = cond.inertia_axes
    for k in ("Ix", "Iy", "Iz", "Ixz"):
        v = getattr(cond, k)
        if math.isfinite(v):
            out[k] = _si_to(v, "inertia", system)
    out["coefficients"] = {k: float(v) + 0.0 for k, v in cond.coefficients.items() if math.isfinite(v)}
    if cond.form == "nondimensional":
        out["nondimensional"] = {k: float(v) + 0.0 for k, v in cond.derivatives.items()}
    else:
        out["dimensional"] = {"axes": cond.derivative_axes, "per_unit": "absolute",
                              **_dimensional(cond.derivatives, system)}
    return out


def aircraft_document(aircraft: Aircraft, cond: FlightCondition, changes: Mapping[str, tuple]) -> dict:
    """The aircraft file as a dict, with ``cond`` in place of the condition of its name.

    Parameters
    ----------
    aircraft : Aircraft
        The aircraft as loaded from its file (``aircraft.path``).
    cond : FlightCondition
        The modified condition.
    changes : mapping of str to (float, float)
        Parameter -> (file value, new value) [SI], said in the file's ``notes``.
    """
    doc = _original(aircraft)
    system = doc.get("units", "SI")
    conds = dict(doc.get("conditions", {}))
    conds[cond.name] = condition_table(cond, conds.get(cond.name, {}), system)
    doc["conditions"] = conds
    said = "; ".join(f"{k} {a:.6g} -> {b:.6g}" for k, (a, b) in changes.items()) or "nothing changed"
    what = (f"Condition '{cond.name}' modified in phugoid explore ({said}; SI units, radians; trim "
            f"recomputed as phugoid.vary_condition does) from {os.path.basename(aircraft.path or aircraft.name)}.")
    doc["notes"] = (str(doc.get("notes", "")).rstrip() + "\n" + what).lstrip()
    return doc


def save_aircraft(aircraft: Aircraft, cond: FlightCondition, path, changes: Mapping[str, tuple]) -> Path:
    """Write the modified aircraft to ``path`` (a new file) and return it.

    Raises
    ------
    DataError
        ``path`` exists or is the original file, is a directory, its folder does not exist, the
        document does not load back (one line each), or ``tomli_w`` is not installed.
    """
    text = os.fspath(path).strip()
    if not text:
        raise DataError("save as: give a file name (e.g. my747.toml)")
    p = Path(text).expanduser()
    if aircraft.path and same_file(p, Path(aircraft.path)):
        raise DataError(f"save as '{text}' is the original aircraft file; refusing to overwrite it, "
                        f"choose another name")
    if os.path.lexists(p):
        raise DataError(f"save as '{text}' exists; refusing to replace it, choose another name")
    try:
        import tomli_w
    except ImportError:
        raise DataError("saving an aircraft file needs the 'tomli-w' package: pip install 'phugoid[explore]'") from None
    doc = aircraft_document(aircraft, cond, changes)
    parse_aircraft(doc, source=text)              # the file must load: refuse to write one that does not
    with OutputFiles(protect=(("original aircraft file", aircraft.path),)) as out:
        out.add(p, flag="save as").write_text(tomli_w.dumps(doc, multiline_strings=True), encoding="utf-8")
        out.commit()
    return p
