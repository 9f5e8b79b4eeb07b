"""Chunked, parallel, resumable envelope sweeps: :func:`sweep_grid`, the engine of ``phugoid sweep``.

The grid (Mach or true airspeed x altitude, and weight for a phugoid
aircraft) is cut into chunks of a fixed number of points that depends only on
the grid, never on the number of workers; each chunk is one task of
:func:`phugoid.envelope.executor.run_tasks`, on whatever executor is given (in
this process, a process pool, a Dask cluster), and the results go into a
:class:`~phugoid.envelope.store.GridStore` (an xarray ``Dataset`` saved to
NetCDF), a batch of chunks at a time.  With ``store=PATH``, a rerun reads the
points already done and computes only the rest.

* A phugoid aircraft: each chunk is whole Mach rows (:data:`CHUNK_POINTS`
  points or more), one :func:`phugoid.envelope.sweep.sweep` call, so the
  chunk is vectorised as a serial sweep is; the derivative build-up is
  elementwise, so a point gets the same numbers whichever chunk it is in.
  A chunk in which some point fails (``trim=True`` and a point does not
  trim) is redone point by point, and only the failing points are failed.
* A JSBSim aircraft (``jsbsim:NAME``): :data:`JSBSIM_CHUNK_POINTS` points a
  task, each trimmed and linearised by JSBSim (:mod:`phugoid.envelope.jsbsim_grid`).

Variables stored at each point: :mod:`phugoid.envelope.grid_fields`.  No random
numbers are drawn, so the chunks need no seeds.  Nothing here prints;
``progress(done, total)`` [points] is called as chunks finish.
"""
from __future__ import annotations

import copyreg
import hashlib
import io
import json
import os
import pickle
import types
from dataclasses import dataclass

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.core.atmosphere import speed_of_sound
from phugoid.envelope import grid_fields
from phugoid.envelope.executor import TaskFailure, run_tasks
from phugoid.envelope.jsbsim_grid import JSBSimChunk, jsbsim_chunk
from phugoid.envelope.store import FAILED, GridStore
from phugoid.envelope.sweep import sweep
from phugoid.envelope.tabulated import table_data
from phugoid.errors import DataError, PhugoidError, one_line
from phugoid.interop.jsbsim_session import is_jsbsim_ref, resolve
from phugoid.io.aircraft_toml import load_aircraft

__all__ = ["GridRun", "sweep_grid", "CHUNK_POINTS", "JSBSIM_CHUNK_POINTS"]

#: Grid points per task for a phugoid aircraft (whole Mach rows: at least one row).
CHUNK_POINTS = 256
#: Grid points per task for a JSBSim aircraft (20-30 ms a point).
JSBSIM_CHUNK_POINTS = 2
_COORD_ATTRS = {"mach": {"units": "1", "long_name": "Mach number"},
                "speed": {"units": "m/s", "long_name": "true airspeed"},
                "altitude": {"units": "m", "long_name": "geometric altitude"},
                "weight": {"units": "N", "long_name": "weight"}}


@dataclass(frozen=True)
class GridRun:
    """What :func:`sweep_grid` did: the store and the counts of points [-]."""

    store: GridStore
    resumed: int
    computed: int
    failed: int

    @property
    def dataset(self):
        """The results as an ``xarray.Dataset``."""
        return self.store.to_dataset()

    @property
    def total(self) -> int:
        return self.store.size


def _mappingproxy(d):
    return types.MappingProxyType(d)


def _pickled(obj) -> bytes:
    """``obj`` pickled, with its read-only mappings (``MappingProxyType``) as plain dicts re-wrapped on
    loading, so an :class:`~phugoid.aircraft.Aircraft` built in memory reaches the workers."""
    buf = io.BytesIO()
    p = pickle.Pickler(buf, protocol=pickle.HIGHEST_PROTOCOL)
    p.dispatch_table = copyreg.dispatch_table.copy()
    p.dispatch_table[types.MappingProxyType] = lambda m: (_mappingproxy, (dict(m),))
    p.dump(obj)
    return buf.getvalue()


@dataclass(frozen=True)
class _SweepChunk:
    """One task of a phugoid aircraft: the pickled aircraft, its Mach rows and the sweep options."""

    aircraft: bytes
    start: int
    mach: np.ndarray
    altitude: np.ndarray
    weight: np.ndarray | None
    options: dict
    levels: tuple | None


def _sweep_chunk(task: _SweepChunk) -> dict:
    """:func:`sweep` of the chunk's Mach rows and their stored variables (runs in a worker).

    A PhugoidError for the chunk (e.g. a point that does not trim) is narrowed down point by point.
    """
    ac = pickle.loads(task.aircraft)
    try:
        res = sweep(ac, mach=task.mach, altitude=task.altitude, weight=task.weight, **task.options)
    except PhugoidError as exc:
        if task.mach.size * task.altitude.size * (1 if task.weight is None else task.weight.size) == 1:
            return {"values": {}, "errors": [one_line(str(exc))]}
        return _one_by_one(ac, task)
    values = grid_fields.sweep_fields(res, levels=task.levels)
    return {"values": values, "errors": [""] * res.size}


def _one_by_one(ac, task: _SweepChunk) -> dict:
    ws = [None] if task.weight is None else list(task.weight)
    rows, errors = [], []
    for m in task.mach:
        for h in task.altitude:
            for w in ws:
                try:
                    res = sweep(ac, mach=[m], altitude=[h], weight=None if w is None else [w], **task.options)
                    rows.append({k: v[0] for k, v in grid_fields.sweep_fields(res, levels=task.levels).items()})
                    errors.append("")
                except PhugoidError as exc:
                    rows.append(None)
                    errors.append(one_line(str(exc)))
    names = next((list(r) for r in rows if r is not None), [])
    return {"values": {k: [np.nan if r is None else r[k] for r in rows] for k in names}, "errors": errors}


def _file_digest(path) -> str:
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError:
        return ""


def _levels(cls, cat, cap_form, levels, label):
    if levels is False:
        return None
    if cls is None or cat is None:
        if levels:
            raise DataError(f"{label}: MIL-F-8785C levels need an aircraft class and a category (in the aircraft "
                            f"file, or aircraft_class=... and category=...; on the command line --class, --category)")
        return None
    return (str(cls), str(cat), str(cap_form))


def _plan_phugoid(ac: Aircraft, mach, altitude, weight, sweep_options, levels, chunk):
    """(store, tasks as (flat index range, task object)) of a phugoid aircraft."""
    M = np.atleast_1d(np.asarray(mach, dtype=float))
    H = np.atleast_1d(np.asarray(altitude, dtype=float))
    W = None if weight is None else np.atleast_1d(np.asarray(weight, dtype=float))
    data = table_data(ac, method=sweep_options["method"], condition=sweep_options.get("condition"),
                      conditions=sweep_options.get("conditions"))   # a one-line error before any work
    axes = tuple(sweep_options.get("axes") or data.axes)
    dims = ("mach", "altitude") + (("weight",) if W is not None else ())
    coords = {"mach": M, "altitude": H, **({"weight": W} if W is not None else {})}
    row = H.size * (1 if W is None else W.size)
    rows = max(1, int(chunk) // row)
    starts = list(range(0, M.size, rows))
    if len(starts) > 1 and (M.size - starts[-1]) * row < 16:      # no tiny last chunk (modal.POLY_MIN_POINTS)
        starts.pop()
    blob = _pickled(ac)
    opts = {k: v for k, v in sweep_options.items() if v is not None}
    opts["axes"] = axes
    tasks = []
    for k, s in enumerate(starts):
        e = starts[k + 1] if k + 1 < len(starts) else M.size
        tasks.append(((s * row, e * row), _SweepChunk(blob, s, M[s:e], H, W, opts, levels)))
    spec = {"kind": "phugoid", "aircraft": ac.name, "aircraft_file": str(ac.path or ""),
            "aircraft_sha256": _file_digest(ac.path) if ac.path else hashlib.sha256(blob).hexdigest(),
            "options": json.loads(json.dumps({k: v for k, v in opts.items()}, default=list)),
            "levels": list(levels) if levels else None}
    sch = grid_fields.schema(axes, levels=levels is not None, analytic=True)
    attrs = {"aircraft": ac.name, "title": ac.title or "", "aircraft_class": (levels or ("", ""))[0],
             "category": (levels or ("", ""))[1], "units_of_file": ac.units}
    return GridStore(dims, coords, sch, spec, {d: _COORD_ATTRS[d] for d in dims}, attrs), tasks, sch


def _plan_jsbsim(aircraft: str, mach, speed, altitude, options, levels, axes, chunk):
    H = np.atleast_1d(np.asarray(altitude, dtype=float))
    if (mach is None) == (speed is None):
        raise DataError(f"{aircraft}: give the Mach numbers or the true airspeeds of the grid, not "
                        f"{'both' if mach is not None else 'neither'}")
    first = "mach" if mach is not None else "speed"
    X = np.atleast_1d(np.asarray(mach if mach is not None else speed, dtype=float))
    ref = resolve(aircraft, options.get("root"))
    a = speed_of_sound(H) if mach is not None else None
    points = [(float(h), float(x * a[j]) if a is not None else float(x)) for x in X for j, h in enumerate(H)]
    axes = tuple(axes or ("longitudinal", "lateral"))
    n = max(1, int(chunk))
    tasks = [((s, min(s + n, len(points))), JSBSimChunk(aircraft, tuple(points[s:s + n]), dict(options), axes, levels))
             for s in range(0, len(points), n)]
    spec = {"kind": "jsbsim", "aircraft": ref.name, "aircraft_file": f"{ref.aircraft_dir}/{ref.name}.xml",
            "aircraft_sha256": _file_digest(os.path.join(ref.aircraft_dir, f"{ref.name}.xml")),
            "options": json.loads(json.dumps({**options, "axes": axes}, default=list)),
            "levels": list(levels) if levels else None}
    sch = grid_fields.schema(axes, levels=levels is not None, analytic=False)
    dims = (first, "altitude")
    attrs = {"aircraft": ref.name, "title": f"JSBSim {ref.name}", "aircraft_class": (levels or ("", ""))[0],
             "category": (levels or ("", ""))[1], "units_of_file": "imperial"}
    return GridStore(dims, {first: X, "altitude": H}, sch, spec, {d: _COORD_ATTRS[d] for d in dims}, attrs), tasks, sch


def sweep_grid(aircraft, *, altitude, mach=None, speed=None, weight=None, method: str = "auto",
               condition: str | None = None, conditions=None, extrapolate: str = "hold", axes=None,
               trim: bool = False, backend: str = "auto", levels: bool | None = None, aircraft_class=None,
               category=None, cap_form: str = "8785C", jsbsim: dict | None = None, executor=None,
               progress=None, store: str | None = None, force: bool = False, retry_failed: bool = False,
               retries: int = 2, chunk: int | None = None, batch: int | None = None) -> GridRun:
    """Modes (and MIL-F-8785C Levels) over a flight-envelope grid, in chunks on any executor, resumable.

    Parameters
    ----------
    aircraft : Aircraft or str
        A phugoid aircraft (object, built-in name or file) or a JSBSim aircraft (``jsbsim:NAME`` or
        a JSBSim folder/XML; see :func:`phugoid.interop.jsbsim.from_jsbsim`).
    altitude : array_like
        Altitudes [m].
    mach : array_like, optional
        Mach numbers [-] (required for a phugoid aircraft).
    speed : array_like, optional
        True airspeeds [m/s] instead of ``mach`` (JSBSim aircraft only).
    weight : array_like, optional
        Weights [N] (phugoid aircraft; default as tabulated).
    method, condition, conditions, extrapolate, axes, trim, backend
        As :func:`phugoid.envelope.sweep.sweep` (a phugoid aircraft); ``axes`` also for JSBSim.
    levels : bool, optional
        Grade each named mode at every point (default: when the class and category are known).
    aircraft_class, category : str, optional
        Override the aircraft file's (a JSBSim aircraft has none).
    cap_form : {"8785C", "1797"}
    jsbsim : dict, optional
        :func:`~phugoid.interop.jsbsim.from_jsbsim` options of a JSBSim aircraft (gamma [rad], flaps,
        gear_down, root, method, keep_states).
    executor : concurrent.futures.Executor, optional
        :func:`phugoid.envelope.executor.open_executor`; None: in this process.
    progress : callable, optional
        ``progress(done, total)`` [points, counting those already in the store].
    store : str, optional
        NetCDF file: read first if it exists (the points it has are not computed again) and saved
        after every batch of chunks.
    force : bool
        Ignore (and overwrite) an existing ``store``.
    retry_failed : bool
        Compute again the points the store records as failed.
    retries : int
        Resubmissions of a chunk lost with its worker (:func:`~phugoid.envelope.executor.run_tasks`).
    chunk : int, optional
        Points per task (default :data:`CHUNK_POINTS`, or :data:`JSBSIM_CHUNK_POINTS`); part of the
        plan, so the same for every executor.
    batch : int, optional
        Tasks between saves of the store (default 16, or all at once without a store).

    Returns
    -------
    GridRun

    Raises
    ------
    DataError
        A store written for another aircraft, grid or options (one line naming the file and what
        differs), or bad inputs, before any point is computed.
    """
    if isinstance(aircraft, str) and is_jsbsim_ref(aircraft):
        label = aircraft
        lv = _levels(aircraft_class, category, cap_form, levels, label)
        if weight is not None or trim:
            raise DataError(f"{aircraft}: weight grids and trim=True apply to phugoid aircraft; JSBSim trims "
                            "every point at the model's own weight")
        plan, tasks, sch = _plan_jsbsim(aircraft, mach, speed, altitude, dict(jsbsim or {}), lv, axes,
                                        chunk or JSBSIM_CHUNK_POINTS)
        fn = jsbsim_chunk
    else:
        ac = aircraft if isinstance(aircraft, Aircraft) else load_aircraft(aircraft)
        if speed is not None or mach is None:
            raise DataError(f"{ac.path or ac.name}: a phugoid aircraft is swept over Mach numbers (mach=...), "
                            "not true airspeeds")
        lv = _levels(aircraft_class or ac.aircraft_class, category or ac.category, cap_form, levels,
                     ac.path or ac.name)
        opts = dict(method=method, condition=condition, conditions=None if conditions is None else list(conditions),
                    extrapolate=extrapolate, axes=None if axes is None else list(axes), trim=bool(trim),
                    backend=backend)
        plan, tasks, sch = _plan_phugoid(ac, mach, altitude, weight, opts, lv, chunk or CHUNK_POINTS)
        fn = _sweep_chunk
    st = _open_store(plan, sch, store, force)
    todo = st.pending(retry_failed=retry_failed)
    resumed = st.size - todo.size
    want = np.zeros(st.size, dtype=bool)
    want[todo] = True
    run = [(rng, t) for rng, t in tasks if want[rng[0]:rng[1]].any()]
    total, done = st.size, st.size - todo.size
    if progress is not None:
        progress(done, total)
    step = int(batch) if batch else (16 if store else max(1, len(run)))
    computed = 0
    for b in range(0, len(run), step):
        part = run[b:b + step]
        results = run_tasks(fn, [t for _, t in part], executor=executor, retries=retries)
        for (lo, hi), r in zip((rng for rng, _ in part), results):
            idx = np.arange(lo, hi)
            sel = want[lo:hi]
            if isinstance(r, TaskFailure):
                st.put(idx[sel], None, errors=[r.message] * int(sel.sum()))
            else:
                vals = {k: _as(v, sch[k][0]) for k, v in r["values"].items() if k in sch}
                errs = list(r["errors"])
                if not vals:
                    errs = [e or "no result" for e in errs]
                st.put(idx[sel], {k: v[sel] for k, v in vals.items()}, errors=[e for e, s in zip(errs, sel) if s])
            computed += int(sel.sum())
            done += int(sel.sum())
        if store:
            st.save()
        if progress is not None:
            progress(done, total)
    if store and not run:
        st.save()
    return GridRun(store=st, resumed=resumed, computed=computed, failed=st.count(FAILED))


def _open_store(plan: GridStore, sch: dict, path, force: bool):
    """The store to fill for this plan: a new one, or the file's (checked to be the same computation)."""
    if not path:
        return plan
    plan.path = str(path)
    if force or not os.path.exists(path):
        return plan
    old = GridStore.open(path, schema=sch)
    old.check(plan)
    old.attrs.update(plan.attrs)
    return old


def _as(values, dtype) -> np.ndarray:
    """A chunk's values of one variable as ``dtype`` (None or nan of a failed point: nan, or 0 for integers)."""
    a = np.array([np.nan if v is None else v for v in values], dtype=float)
    dt = np.dtype(dtype)
    return a if dt.kind == "f" else np.where(np.isnan(a), 0, a).astype(dt)
