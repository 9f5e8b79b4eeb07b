"""A chunk of JSBSim grid points for :func:`phugoid.envelope.parallel_sweep.sweep_grid`: trim, linearise, grade.

:func:`jsbsim_chunk` is the task function a worker runs: each point of its chunk is trimmed by
JSBSim and linearised (:func:`phugoid.interop.jsbsim.from_jsbsim`, one ``FGFDMExec`` per point,
as :func:`phugoid.envelope.jsbsim_envelope.jsbsim_envelope` does, so a worker and the serial
envelope give the same numbers), its modes named (:func:`phugoid.linear.modes.find_modes`) and,
if asked, graded (:func:`phugoid.envelope.grid_fields.table_fields`).  A point that does not trim,
or any other :class:`~phugoid.errors.PhugoidError` at one point, is recorded with its one-line
message; the other points go on.  jsbsim is imported by the first point, in the worker.
"""
from __future__ import annotations

from dataclasses import dataclass

from phugoid.envelope.grid_fields import table_fields
from phugoid.errors import PhugoidError, one_line
from phugoid.interop.jsbsim import from_jsbsim
from phugoid.linear.forms import lateral_model, longitudinal_model, n_alpha
from phugoid.linear.modes import find_modes

__all__ = ["JSBSimChunk", "jsbsim_chunk"]


@dataclass(frozen=True)
class JSBSimChunk:
    """One task: the JSBSim aircraft, its options and the points of the chunk.

    ``points`` are ``(altitude [m], true airspeed [m/s])`` pairs; ``options`` go to
    :func:`~phugoid.interop.jsbsim.from_jsbsim` (gamma, flaps, gear_down, root, method,
    keep_states); ``levels`` is ``(aircraft_class, category, cap_form)`` or None.
    """

    aircraft: str
    points: tuple
    options: dict
    axes: tuple = ("longitudinal", "lateral")
    levels: tuple | None = None


def jsbsim_chunk(task: JSBSimChunk) -> dict:
    """Trim, linearise and grade every point of ``task`` (runs in a worker).

    Returns
    -------
    dict
        ``values``: variable -> list over the points (None where the point failed);
        ``errors``: one-line message per point ('' where it worked).
    """
    rows, errors = [], []
    for h, V in task.points:
        try:
            ac = from_jsbsim(task.aircraft, altitude=float(h), speed=float(V), **task.options)
            cond = ac.conditions[0]
            tables = {}
            if "longitudinal" in task.axes:
                tables["longitudinal"] = find_modes(longitudinal_model(ac, cond))
            if "lateral" in task.axes:
                tables["lateral"] = find_modes(lateral_model(ac, cond))
            na = n_alpha(ac, cond) if "longitudinal" in task.axes else None
            point = {"V": cond.V, "qbar": cond.qbar, "rho": cond.rho, "alpha0": cond.alpha0, "mass": cond.mass}
            rows.append(table_fields(point, tables, task.axes, n_alpha=na, levels=task.levels))
            errors.append("")
        except PhugoidError as exc:
            rows.append(None)
            errors.append(one_line(str(exc)) or type(exc).__name__)
    names = next((list(r) for r in rows if r is not None), [])
    values = {k: [None if r is None else r[k] for r in rows] for k in names}
    return {"values": values, "errors": errors}
