"""The tabulated data an envelope sweep draws on: which conditions, on which Mach-altitude grid.

:func:`table_data` collects the nondimensional derivatives of an aircraft's
conditions, with the trim coefficients, mass, g and inertias tabulated beside
them, into a :class:`TableData` laid out on the Mach-altitude grid the
conditions form.  :func:`phugoid.envelope.sweep.sweep` then interpolates it
(:func:`phugoid.core.envelope.axis_weights`) or holds it.

Where the nondimensional derivatives come from
-----------------------------------------------
``method="interpolate"``
    The aircraft's conditions tabulate the derivatives on a full grid of
    Mach numbers and altitudes (e.g. the XV-5A: M 0.6 and 0.8 at sea level
    and 20,000 ft; one altitude with several Mach numbers also counts).
    Every derivative, the trim drag coefficient, the zero-lift angle of
    attack, mass, g and the inertias are interpolated bilinearly in Mach and
    altitude.  Outside the tabulated range they are held at the nearest
    edge (``extrapolate="hold"``, the default) or extended linearly
    (``extrapolate="linear"``); such points are flagged in
    :attr:`phugoid.envelope.result.SweepResult.extrapolated`.
``method="hold"``
    The derivatives of one condition are held fixed over the whole grid
    (the usual "frozen derivatives" sweep); every point other than the
    condition itself is flagged as extrapolated.
``method="auto"``
    ``"hold"`` when ``condition`` is given, else ``"interpolate"`` when the
    conditions form a grid, else an error asking for a condition.

The table depends only on the aircraft and the choice of conditions, so it is
built once per :class:`~phugoid.aircraft.Aircraft` object and choice (kept
beside the object, dropped with it; aircraft objects are frozen), and its
arrays are read-only.
"""
from __future__ import annotations

import functools
import math
import weakref
from dataclasses import dataclass

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.errors import DataError, ModelError
from phugoid.units import FT

__all__ = ["TableData", "table_data", "METHODS", "EXTRA_KEYS"]

METHODS = ("auto", "interpolate", "hold")

#: Values tabulated besides the nondimensional derivatives (see :attr:`TableData.values`).
EXTRA_KEYS = ("_CD", "_Cm", "_CmT", "_alpha0", "_alpha_zl", "_mass", "_g", "_Ix", "_Iy", "_Iz", "_Ixz")


@dataclass(frozen=True)
class TableData:
    """The tabulated data a sweep draws on.

    Attributes
    ----------
    method : str
        ``"interpolate"`` or ``"hold"``.
    conditions : tuple of str
        Names of the conditions used, Mach-major in node order.
    mach_nodes : ndarray
        Tabulated Mach numbers [-].
    altitude_nodes : ndarray
        Tabulated altitudes [m].
    keys : tuple of str
        Nondimensional derivatives interpolated.
    values : mapping
        Key -> array (n_mach, n_altitude); the derivatives plus ``_CD``,
        ``_Cm``, ``_CmT`` (trim coefficients), ``_alpha0`` and ``_alpha_zl``
        [rad], ``_mass`` [kg], ``_g`` [m/s^2] and the body-axis ``_Ix``,
        ``_Iy``, ``_Iz``, ``_Ixz`` [kg m^2].
    axes : tuple of str
        Axes every condition has data for.
    notes : tuple of str
        What was filled in or assumed.
    """

    method: str
    conditions: tuple
    mach_nodes: np.ndarray
    altitude_nodes: np.ndarray
    keys: tuple
    values: dict
    axes: tuple
    notes: tuple = ()

    @functools.cached_property
    def _derived(self) -> dict:
        """A store, kept on this object, of layouts that depend only on this table (e.g. the sweep's
        split of the values into constants and interpolated arrays, per set of axes).  Not a field."""
        return {}


#: id(aircraft) -> {choice of conditions: TableData}; an entry goes when its aircraft is collected.
_TABLES: dict = {}


def _tables_of(aircraft) -> dict:
    key = id(aircraft)
    store = _TABLES.get(key)
    if store is None:
        store = _TABLES[key] = {}
        weakref.finalize(aircraft, _TABLES.pop, key, None)
    return store


def _group(values, rtol=1e-6):
    """Sorted distinct values (within rtol) and the node index of each input value."""
    vals = np.asarray(values, dtype=float)
    order = np.argsort(vals, kind="stable")
    nodes: list[float] = []
    index = np.empty(vals.size, dtype=int)
    for k in order:
        v = vals[k]
        if nodes and abs(v - nodes[-1]) <= rtol * max(1.0, abs(v)):
            index[k] = len(nodes) - 1
        else:
            nodes.append(v)
            index[k] = len(nodes) - 1
    return np.array(nodes), index


def _check_sweepable(aircraft: Aircraft, cond):
    src = aircraft.path or aircraft.name
    if cond.form != "nondimensional":
        raise ModelError(f"{src}: condition '{cond.name}' gives {cond.form} data; an envelope sweep needs "
                         f"nondimensional derivatives (form a), which scale with dynamic pressure")
    for k, what in (("mach", "Mach number"), ("altitude", "altitude")):
        if not math.isfinite(getattr(cond, k)):
            raise ModelError(f"{src}: condition '{cond.name}' has no {what}; a sweep needs both "
                             f"'mach' and 'altitude'")


def table_data(aircraft: Aircraft, *, method: str = "auto", condition: str | None = None,
               conditions=None) -> TableData:
    """Collect the tabulated derivatives a sweep interpolates or holds.

    Parameters
    ----------
    aircraft : Aircraft
    method : {"auto", "interpolate", "hold"}
        See the module docstring.
    condition : str, optional
        The condition to hold (``method="hold"``, or ``"auto"``).
    conditions : sequence of str, optional
        Conditions to interpolate between (default: all of them).

    Returns
    -------
    TableData
        Built once per aircraft object and choice of conditions (see the
        module docstring); read-only.

    Raises
    ------
    ModelError
        A condition without nondimensional data, Mach or altitude; conditions
        that do not form a Mach-altitude grid (``"interpolate"``); no
        condition to hold.
    """
    if method not in METHODS:
        raise DataError(f"unknown sweep method {method!r}; expected one of {', '.join(METHODS)}")
    key = (method, condition, None if conditions is None else tuple(conditions))
    store = _tables_of(aircraft)
    data = store.get(key)
    if data is None:
        data = store[key] = _table_data(aircraft, method, condition, conditions)
    return data


def _table_data(aircraft: Aircraft, method: str, condition, conditions) -> TableData:
    src = aircraft.path or aircraft.name
    if method == "auto":
        method = "hold" if condition is not None else "interpolate"
        auto = condition is None
    else:
        auto = False
    if method == "hold":
        if condition is None:
            if len(aircraft.conditions) != 1:
                raise ModelError(f"{src}: method 'hold' needs the condition whose derivatives are held "
                                 f"(one of {', '.join(aircraft.condition_names)})")
            condition = aircraft.conditions[0].name
        conds = [aircraft.condition(condition)]
    else:
        names = list(conditions) if conditions is not None else list(aircraft.condition_names)
        conds = [aircraft.condition(n) for n in names]
    for c in conds:
        _check_sweepable(aircraft, c)
    mach_nodes, im = _group([c.mach for c in conds])
    alt_nodes, ih = _group([c.altitude for c in conds])
    grid = {}
    for c, i, j in zip(conds, im, ih):
        if (i, j) in grid:
            raise ModelError(f"{src}: conditions '{grid[(i, j)].name}' and '{c.name}' are both at "
                             f"M {c.mach:g}, {c.altitude:g} m; cannot interpolate between them")
        grid[(i, j)] = c
    if len(grid) != mach_nodes.size * alt_nodes.size:
        have = ", ".join(f"{c.name} (M {c.mach:g}, {c.altitude / FT:.0f} ft)" for c in conds)
        hint = (" (method 'auto': give condition=... to hold one condition's derivatives)" if auto else "")
        raise ModelError(f"{src}: the conditions do not form a Mach-altitude grid, so the derivatives "
                         f"cannot be interpolated: {have}{hint}")
    axes = tuple(a for a in ("longitudinal", "lateral") if all(a in c.axes_available for c in conds))
    if not axes:
        raise ModelError(f"{src}: the conditions have no axis in common")
    keys = sorted(set().union(*(c.derivatives for c in conds)))
    notes = []
    shape = (mach_nodes.size, alt_nodes.size)
    values = {k: np.zeros(shape) for k in list(keys) + list(EXTRA_KEYS)}
    for (i, j), c in grid.items():
        for k in keys:
            if k in c.derivatives:
                values[k][i, j] = c.derivatives[k]
            else:
                notes.append(f"{c.name}: {k} not tabulated, taken as 0")
        co = c.coefficients
        values["_CD"][i, j] = co.get("CD", float("nan"))
        values["_Cm"][i, j] = co.get("Cm", 0.0)
        values["_CmT"][i, j] = co.get("CmT", 0.0)
        values["_alpha0"][i, j] = c.alpha0
        cla = c.derivatives.get("CL_alpha")
        values["_alpha_zl"][i, j] = c.alpha0 - co.get("CL", 0.0) / cla if cla else c.alpha0
        values["_mass"][i, j] = c.mass
        values["_g"][i, j] = c.g
        Ix, Iy, Iz, Ixz = c.body_inertias()
        values["_Ix"][i, j], values["_Iy"][i, j], values["_Iz"][i, j], values["_Ixz"][i, j] = Ix, Iy, Iz, Ixz
        if abs(c.gamma0) > 0:
            notes.append(f"{c.name}: tabulated at gamma = {math.degrees(c.gamma0):.3g} deg; the sweep "
                         f"assumes level flight")
    if "longitudinal" in axes and not np.all(np.isfinite(values["_CD"])):
        raise ModelError(f"{src}: a condition has no trim drag coefficient CD")
    order = sorted(grid, key=lambda ij: ij)
    for v in values.values():
        v.flags.writeable = False
    mach_nodes.flags.writeable = False
    alt_nodes.flags.writeable = False
    return TableData(method=method, conditions=tuple(grid[ij].name for ij in order),
                     mach_nodes=mach_nodes, altitude_nodes=alt_nodes, keys=tuple(keys),
                     values=values, axes=axes, notes=tuple(notes))
