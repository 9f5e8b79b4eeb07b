"""Read a user input history from a CSV file of (time, value) rows.

The file has a time column and one or more value columns, comma separated,
with or without a header row.  With a header, the unit is read from the
column name's suffix as phugoid writes them (``t_s``, ``de_deg``,
``u_wind_mps``, ``u_wind_ftps``, ``de_rad``); lines starting with ``#`` are
comments.  Values are returned in SI units and radians.
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phugoid.errors import DataError
from phugoid.units import FT

__all__ = ["InputTable", "read_input_csv"]

#: Unit suffixes understood in column names, with the factor to SI.
UNIT_SUFFIXES = {
    "deg": ("rad", math.pi / 180.0), "rad": ("rad", 1.0),
    "degps": ("rad/s", math.pi / 180.0), "radps": ("rad/s", 1.0),
    "mps": ("m/s", 1.0), "ftps": ("m/s", FT), "m": ("m", 1.0), "ft": ("m", FT),
    "N": ("N", 1.0), "1": ("-", 1.0),
}


@dataclass(frozen=True)
class InputTable:
    """A (time, value) table read from a file.

    Attributes
    ----------
    t : ndarray
        Times [s], strictly increasing.
    values : ndarray
        Values [SI, rad].
    name : str
        Column name (without its unit suffix), e.g. ``"de"``.
    unit : str
        SI unit of ``values``.
    source : str
        The file it came from.
    """

    t: np.ndarray
    values: np.ndarray
    name: str
    unit: str
    source: str


def _split_unit(col: str):
    base, _, suffix = col.strip().rpartition("_")
    if base and suffix in UNIT_SUFFIXES:
        return base, suffix
    return col.strip(), None


def read_input_csv(path, *, column: str | None = None, unit: str | None = None) -> InputTable:
    """Read one input history from a CSV file.

    Parameters
    ----------
    path : str or path-like
        The file.
    column : str, optional
        Name (header) or 0-based index (as text) of the value column; the
        first column after time by default.
    unit : str, optional
        Unit of the values in the file (a suffix of :data:`UNIT_SUFFIXES`:
        ``"deg"``, ``"rad"``, ``"mps"``, ``"ftps"`` ...); read from the
        header suffix when omitted.  Time is always in seconds.

    Returns
    -------
    InputTable

    Raises
    ------
    DataError
        Missing file, no numeric rows, times not increasing, unknown unit.
    """
    p = Path(path)
    src = str(p)
    if not p.is_file():
        raise DataError("input file not found (expected a CSV file of time [s], value rows)", source=src)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise DataError("not a text (UTF-8) file", source=src) from None
    rows = [r for r in csv.reader(line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#"))]
    if not rows:
        raise DataError("no rows (expected time [s], value)", source=src)
    header = None
    try:
        [float(x) for x in rows[0]]
    except ValueError:
        header = [h.strip() for h in rows[0]]
        rows = rows[1:]
    if not rows:
        raise DataError("no data rows after the header", source=src)
    ncol = len(rows[0])
    if ncol < 2:
        raise DataError("need at least two columns: time [s] and a value", source=src)
    for k, r in enumerate(rows):
        if len(r) != ncol:
            raise DataError(f"row {k + 1 + (header is not None)} has {len(r)} columns, expected {ncol}",
                            source=src)
    try:
        data = np.array([[float(x) for x in r] for r in rows], dtype=float)
    except ValueError as exc:
        raise DataError(f"non-numeric value: {exc}", source=src) from None

    # which column
    if column is None:
        j = 1
    elif header is not None and column in header:
        j = header.index(column)
    elif header is not None and column in [_split_unit(h)[0] for h in header]:
        j = [_split_unit(h)[0] for h in header].index(column)
    else:
        try:
            j = int(column)
        except ValueError:
            have = ", ".join(header) if header else f"{ncol} unnamed columns"
            raise DataError(f"no column '{column}' (has: {have})", source=src) from None
        if not 0 < j < ncol:
            raise DataError(f"column index {j} out of range 1..{ncol - 1} (column 0 is time)", source=src)
    name, suffix = _split_unit(header[j]) if header else (f"column{j}", None)
    if unit is None:
        unit = suffix
    if unit is None:
        raise DataError(f"unit of column '{name}' unknown: name it with a suffix such as '{name}_deg' "
                        f"or give the unit ({', '.join(UNIT_SUFFIXES)})", source=src)
    if unit not in UNIT_SUFFIXES:
        raise DataError(f"unknown unit '{unit}' (expected one of {', '.join(UNIT_SUFFIXES)})", source=src)
    t = data[:, 0]
    v = data[:, j]
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
        raise DataError("times and values must be finite numbers", source=src)
    if t.size > 1 and np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 1
        raise DataError(f"times must increase strictly (row {k + 1 + (header is not None)}: {t[k]:g} s)", source=src)
    si_unit, factor = UNIT_SUFFIXES[unit]
    return InputTable(t=t, values=v * factor, name=name, unit=si_unit, source=src)
