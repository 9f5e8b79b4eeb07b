"""A resumable store of grid results: one xarray ``Dataset`` on disk (NetCDF 4), a status per point.

:class:`GridStore` holds the results of a many-point computation over a grid
(dimensions such as ``mach`` x ``altitude`` x ``weight``) in memory, with a
``status`` per point (:data:`PENDING`, :data:`DONE`, :data:`FAILED`) and the
one-line ``error`` of each failed point.  :meth:`GridStore.save` writes it
atomically (a temporary file beside the target, then ``os.replace``), so a run
killed while writing loses nothing that was saved before; :meth:`GridStore.open`
reads it back and :meth:`GridStore.check` refuses a store written for another
aircraft, grid or set of options (one-line :class:`~phugoid.errors.DataError`),
so a rerun computes only the points still pending.

The file is NetCDF 4 written by xarray with the ``h5netcdf`` engine (or
``netCDF4`` where only that is installed): variable-length strings and
``int8`` variables need NetCDF 4, which scipy's NetCDF 3 writer cannot hold.
What identifies a store is in its attributes: ``phugoid_store`` (format
version) and ``phugoid_spec`` (JSON: aircraft, options), with the coordinates.
Nothing here prints.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field

import numpy as np

from phugoid.errors import DataError, one_line

__all__ = ["GridStore", "PENDING", "DONE", "FAILED", "STORE_FORMAT", "netcdf_engine"]

PENDING, DONE, FAILED = 0, 1, 2
#: Format version written to the ``phugoid_store`` attribute.
STORE_FORMAT = "phugoid-grid-store-1"
_STATUS_ATTRS = {"long_name": "point status: 0 pending, 1 done, 2 failed (see error)",
                 "flag_values": "0 1 2", "flag_meanings": "pending done failed"}


def netcdf_engine() -> str:
    """The xarray NetCDF 4 engine installed: ``h5netcdf`` (preferred) or ``netCDF4``."""
    for engine, module in (("h5netcdf", "h5netcdf"), ("netcdf4", "netCDF4")):
        try:
            __import__(module)
        except ImportError:
            continue
        return engine
    raise DataError("the sweep store is NetCDF 4: pip install h5netcdf (or pip install 'phugoid[scale]')")


def _xarray():
    try:
        import xarray as xr
    except ImportError:
        raise DataError("the sweep store needs xarray: pip install 'phugoid[scale]'") from None
    return xr


@dataclass
class GridStore:
    """Results over a grid, with a status per point, saved to and read from one NetCDF file.

    Parameters
    ----------
    dims : tuple of str
        Grid dimensions, outermost first (points are numbered in this C order).
    coords : dict
        Dimension -> 1-D coordinate values [SI].
    schema : dict
        Variable -> (numpy dtype, attrs); each variable has the grid's shape.
    spec : dict
        JSON-ready identity of the computation (aircraft, options): a store with another spec is
        refused by :meth:`check`.
    coord_attrs : dict
        Dimension -> attrs (units, long_name).
    attrs : dict
        Further dataset attributes (notes; not part of the identity).
    path : str, optional
        Where :meth:`save` writes.
    """

    dims: tuple
    coords: dict
    schema: dict
    spec: dict
    coord_attrs: dict = field(default_factory=dict)
    attrs: dict = field(default_factory=dict)
    path: str | None = None
    data: dict = field(default_factory=dict)
    status: np.ndarray | None = None
    error: np.ndarray | None = None

    def __post_init__(self):
        self.dims = tuple(self.dims)
        self.coords = {d: np.asarray(self.coords[d], dtype=float) for d in self.dims}
        if self.status is None:
            self.status = np.full(self.shape, PENDING, dtype=np.int8)
        if self.error is None:
            self.error = np.full(self.shape, "", dtype=object)
        for name, (dtype, _) in self.schema.items():
            if name not in self.data:
                dt = np.dtype(dtype)
                fill = np.nan if dt.kind == "f" else 0
                self.data[name] = np.full(self.shape, fill, dtype=dt)

    @property
    def shape(self) -> tuple:
        return tuple(self.coords[d].size for d in self.dims)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape))

    def count(self, status: int) -> int:
        """Number of points with this status."""
        return int(np.count_nonzero(self.status == status))

    def pending(self, *, retry_failed: bool = False) -> np.ndarray:
        """Flat indices of the points still to compute (the failed ones too with ``retry_failed``)."""
        s = self.status.reshape(-1)
        todo = (s == PENDING) | (s == FAILED) if retry_failed else (s == PENDING)
        return np.flatnonzero(todo)

    def put(self, index, values: dict | None, *, errors=None) -> None:
        """Record the points ``index`` (flat indices): their ``values`` (variable -> array over
        ``index``) and status DONE, or, where ``errors`` (a sequence of str, '' for none) has a
        message, status FAILED with that message (their values left as they are)."""
        index = np.asarray(index, dtype=np.intp)
        err = np.asarray(["" if e is None else one_line(e) for e in (errors or [""] * index.size)], dtype=object)
        ok = err == ""
        for name, arr in (values or {}).items():
            flat = self.data[name].reshape(-1)
            flat[index[ok]] = np.asarray(arr)[ok]
        self.status.reshape(-1)[index] = np.where(ok, DONE, FAILED)
        self.error.reshape(-1)[index] = err

    # -- identity ---------------------------------------------------------
    def check(self, other: "GridStore") -> None:
        """Raise a one-line DataError unless ``other`` (this run's plan) is the same computation."""
        where = self.path or "the store"
        if self.dims != other.dims:
            raise DataError(f"{where}: written for a grid over {' x '.join(self.dims)}, this run is over "
                            f"{' x '.join(other.dims)}; give --force to start over, or another --out")
        for d in self.dims:
            a, b = self.coords[d], other.coords[d]
            if a.shape != b.shape or not np.array_equal(a, b):
                raise DataError(f"{where}: written for another {d} grid ({_describe(a)}; this run: {_describe(b)}); "
                                f"give --force to start over, or another --out")
        for key in sorted(set(self.spec) | set(other.spec)):
            a, b = self.spec.get(key), other.spec.get(key)
            if a != b:
                raise DataError(f"{where}: written for {key} {json.dumps(a)} (this run: {json.dumps(b)}); "
                                f"give --force to start over, or another --out")
        missing = sorted(set(other.schema) - set(self.data))
        if missing:
            raise DataError(f"{where}: has no variable '{missing[0]}'; give --force to start over, or another --out")

    # -- xarray and files -------------------------------------------------
    def to_dataset(self):
        """The store as an ``xarray.Dataset`` (every variable over the grid, plus status and error)."""
        xr = _xarray()
        coords = {d: (d, self.coords[d], dict(self.coord_attrs.get(d, {}))) for d in self.dims}
        data = {name: (self.dims, self.data[name], dict(attrs)) for name, (_, attrs) in self.schema.items()}
        data["status"] = (self.dims, self.status, dict(_STATUS_ATTRS))
        data["error"] = (self.dims, self.error.astype(str), {"long_name": "why the point failed ('' if it did not)"})
        attrs = {**{k: v for k, v in self.attrs.items() if v is not None}, "phugoid_store": STORE_FORMAT,
                 "phugoid_spec": json.dumps(self.spec, sort_keys=True)}
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def to_dataframe(self):
        """One row per grid point: the coordinates, every variable, status and error (pandas)."""
        return self.to_dataset().to_dataframe().reset_index()

    def save(self, path: str | None = None) -> str:
        """Write the store atomically to ``path`` (default :attr:`path`): NetCDF 4, then os.replace."""
        path = str(path or self.path)
        engine = netcdf_engine()
        ds = self.to_dataset()
        folder, name = os.path.split(os.path.abspath(path))
        tmp = os.path.join(folder, f".{name}.{os.getpid()}.tmp")
        try:
            ds.to_netcdf(tmp, engine=engine)
            os.replace(tmp, path)
        except OSError as exc:
            raise DataError(f"cannot write the sweep store: {one_line(exc)}", source=path) from None
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
        self.path = path
        return path

    @classmethod
    def open(cls, path: str, schema: dict | None = None) -> "GridStore":
        """Read a store written by :meth:`save` (a one-line DataError for anything else)."""
        xr = _xarray()
        engine = netcdf_engine()
        try:
            with xr.open_dataset(path, engine=engine) as ds:
                ds = ds.load()
        except (OSError, ValueError) as exc:
            raise DataError(f"not a phugoid sweep store (cannot read it as NetCDF 4: {one_line(exc)}); give "
                            f"--force to overwrite it, or another --out", source=path) from None
        if ds.attrs.get("phugoid_store") != STORE_FORMAT or "status" not in ds:
            raise DataError("not a phugoid sweep store (no 'phugoid_store' attribute); give --force to overwrite "
                            "it, or another --out", source=path)
        dims = tuple(ds["status"].dims)
        names = [n for n in ds.data_vars if n not in ("status", "error")]
        sch = {n: (ds[n].dtype, dict(ds[n].attrs)) for n in names}
        if schema:
            sch = {n: schema.get(n, sch[n]) for n in names}
        attrs = {k: v for k, v in ds.attrs.items() if k not in ("phugoid_store", "phugoid_spec")}
        return cls(dims=dims, coords={d: ds[d].values for d in dims}, schema=sch,
                   spec=json.loads(ds.attrs.get("phugoid_spec", "{}")),
                   coord_attrs={d: dict(ds[d].attrs) for d in dims}, attrs=attrs, path=str(path),
                   data={n: ds[n].values.astype(np.dtype(sch[n][0])) for n in names},
                   status=ds["status"].values.astype(np.int8), error=ds["error"].values.astype(object))


def _describe(a: np.ndarray) -> str:
    if a.size == 0:
        return "no values"
    if a.size == 1:
        return f"1 value, {a[0]:g}"
    return f"{a.size} values from {a[0]:g} to {a[-1]:g}"
