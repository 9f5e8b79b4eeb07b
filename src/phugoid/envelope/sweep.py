"""Flight-envelope sweeps: the modes over a grid of Mach and altitude (:func:`sweep`).

:func:`sweep` builds the linear models of an aircraft at every point of a
grid of Mach number, altitude and, optionally, weight and c.g. position,
chunk by chunk of points, and names the modes of each point with the rules of
:func:`phugoid.linear.modes.find_modes`.  The steps, each in its own module:

1. the tabulated derivatives, interpolated between the conditions or held
   (:mod:`phugoid.envelope.tabulated`, which says where the derivatives come
   from for each ``method``; built once per aircraft object);
2. the state matrices, by the derivative build-up in level flight
   (:mod:`phugoid.envelope.buildup`; kernels :mod:`phugoid.core.envelope`
   and, with ``builder="linear"``, :mod:`phugoid.core.derivatives`) or, for
   the longitudinal axis with ``trim=True``, from the trimmed nonlinear model
   (:mod:`phugoid.envelope.trimmed`);
3. eigenvalues and mode names (:mod:`phugoid.core.modal`), chunk by chunk
   as the matrices are built;
4. the result, :class:`~phugoid.envelope.result.SweepResult`
   (:mod:`phugoid.envelope.result`).

Which path runs (``backend="auto"``)
------------------------------------
* when the C kernel was built at install (:mod:`phugoid.core.modal.compiled`, a C compiler
  present; ``backend="compiled"`` names it): every batch, one point included, goes through it
  after the build-up: the algorithm of :mod:`phugoid.core.modal.poly` matrix by matrix
  (characteristic polynomial, Bairstow, the same trust test, LAPACK for what it cannot vouch
  for) and the naming rules as integer codes; loading it costs about a millisecond.  Otherwise:
* one point: the build-up and the eigenvalues and names in Python floats
  (:func:`phugoid.core.modal.modes_one`: characteristic polynomial, Bairstow
  and the naming rules on 16 floats; LAPACK when the polynomial route
  cannot vouch for the roots);
* fewer than :data:`phugoid.core.modal.POLY_MIN_POINTS` points: the build-up
  vectorised, the eigenvalues matrix by matrix in Python floats;
* more: the build-up and the eigenvalues vectorised over chunks of ``chunk``
  points (:func:`phugoid.core.modal.modes_of`, which takes each chunk's
  matrix entries as built, with their zeros known).

No path compiles code at run time or imports numba (``backend="numba"`` does); the
working memory is a few arrays of ``chunk`` points per quantity, beside the
result (state matrices, eigenvalues, codes and the per-point fields).

Nothing here prints.  A progress callback ``progress(done, total)`` is called
after every chunk of points; :class:`~phugoid.envelope.progress.StderrProgress`
draws a bar on stderr for sweeps that take more than a second.
"""
from __future__ import annotations

import math
import time

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.core import modal
from phugoid.core.modal import compiled
from phugoid.envelope.buildup import BUILDERS, derivative_buildup
from phugoid.envelope.result import SweepResult
from phugoid.envelope.tabulated import TableData, table_data
from phugoid.envelope.trimmed import trimmed_longitudinal
from phugoid.errors import DataError, ModelError
from phugoid.io.aircraft_toml import load_aircraft
from phugoid.units import FT

__all__ = ["sweep"]


def _as_1d(name, x, *, positive=False, allow_none=False):
    if x is None:
        if allow_none:
            return None
        raise DataError(f"'{name}' is required")
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        a = a.reshape(1)
    if a.ndim != 1 or a.size == 0:
        raise DataError(f"'{name}' must be a number or a 1-D sequence of numbers")
    if a.size <= 16:                                  # a few values: checked in Python floats
        v = a.tolist()
        lo, hi = min(v), max(v)
        finite = all(map(math.isfinite, v))
    else:
        lo, hi = a.min(), a.max()
        finite = bool(np.isfinite(lo) and np.isfinite(hi))
    if not finite:
        raise DataError(f"'{name}' must be finite")
    if positive and lo <= 0:
        raise DataError(f"'{name}' must be positive")
    return a


_BACKENDS = ("auto", "poly", "numpy", "numba", "compiled")
_NO_WEIGHT = np.array([np.nan])
_NO_SHIFT = np.array([0.0])
_NO_WEIGHT.flags.writeable = False
_NO_SHIFT.flags.writeable = False


def sweep(aircraft, *, mach, altitude, weight=None, dxcg=None, axes=None, method: str = "auto",
          condition: str | None = None, conditions=None, extrapolate: str = "hold",
          backend: str = "auto", builder: str = "closed", progress=None, chunk: int = 4096,
          trim: bool = False) -> SweepResult:
    """Modes of an aircraft over a grid of Mach number and altitude.

    Parameters
    ----------
    aircraft : Aircraft or str
        The aircraft (or a built-in name or file path).
    mach : array_like, shape (nM,)
        Mach numbers [-].
    altitude : array_like, shape (nH,)
        Geometric altitudes [m].
    weight : array_like, shape (nW,), optional
        Weights [N]; default: as tabulated.
    dxcg : array_like, shape (nX,), optional
        c.g. shifts from the tabulated position [fraction of MAC, positive
        aft]; C_m_alpha changes by C_L_alpha dxcg.
    axes : sequence of str, optional
        ``"longitudinal"`` and/or ``"lateral"``; default every axis the data has.
    method : {"auto", "interpolate", "hold"}
        Where the derivatives come from (:mod:`phugoid.envelope.tabulated`).
    condition : str, optional
        The condition held with ``method="hold"``.
    conditions : sequence of str, optional
        The conditions interpolated (default all).
    extrapolate : {"hold", "linear"}
        Outside the tabulated Mach-altitude range.
    backend : {"auto", "poly", "numpy", "numba", "compiled"}
        Eigenvalue and naming backend: ``"auto"`` as in the module
        docstring; ``"compiled"`` the C kernel built at install; ``"poly"`` the vectorised kernels whatever the size;
        ``"numpy"`` LAPACK values and vectors; ``"numba"`` the compiled kernel
        (:func:`phugoid.core.modal.modes4`).  The same names and, to about
        1e-13 of the largest root, the same eigenvalues.
    builder : {"closed", "linear"}
        State matrices from :func:`phugoid.core.envelope.level_longitudinal_matrices`
        (closed-form elimination of the mass matrix, the default) or from
        :func:`phugoid.core.linear.longitudinal_matrices` (general solve);
        the same equations, equal to rounding.
    progress : callable, optional
        ``progress(done, total)`` [points], called before the first and
        after every chunk, e.g. :class:`phugoid.envelope.progress.StderrProgress`.
    chunk : int
        Points per vectorised pass (bounds the working memory).
    trim : bool
        Trim the nonlinear model (:func:`phugoid.nonlinear.model.nonlinear_model`,
        built from ``condition``) in level flight at every point with
        :func:`phugoid.nonlinear.grid.trim_batch` and take the longitudinal matrices from
        :func:`phugoid.nonlinear.linearize.linearize_batch` (central differences, hybrid
        states, transformed exactly to (u, w, q, theta); :mod:`phugoid.envelope.trimmed`),
        instead of the derivative build-up with C_L1 = W/(qbar S).  Needs ``method="hold"``
        (one condition defines the model); weight and c.g. grids are refused.
        A point that does not trim raises :class:`~phugoid.errors.TrimError`.

    Returns
    -------
    SweepResult

    Notes
    -----
    Dimensional derivatives as :func:`phugoid.core.derivatives.longitudinal`
    and :func:`~phugoid.core.derivatives.lateral` (Roskam Part I Tables 5.1
    and 5.3), state matrices from Etkin & Reid eqs. 4.9,18 and 4.9,19 (see
    ``builder``), all broadcast over the chunk; eigenvalues and mode names by
    :mod:`phugoid.core.modal` (see the module docstring for the path taken),
    whose rules follow :func:`phugoid.linear.modes.find_modes`.  Level flight,
    C_L1 = W/(qbar S); see :mod:`phugoid.envelope.buildup` for what is held.
    """
    t_start = time.perf_counter()
    if not isinstance(aircraft, Aircraft):
        aircraft = load_aircraft(aircraft)
    if extrapolate not in ("hold", "linear"):
        raise DataError(f"extrapolate must be 'hold' or 'linear', got {extrapolate!r}")
    if builder not in BUILDERS:
        raise DataError(f"builder must be 'closed' or 'linear', got {builder!r}")
    M1 = _as_1d("mach", mach, positive=True)
    H1 = _as_1d("altitude", altitude)
    W1 = _as_1d("weight", weight, positive=True, allow_none=True)
    X1 = _as_1d("dxcg", dxcg, allow_none=True)
    data = table_data(aircraft, method=method, condition=condition, conditions=conditions)
    if axes is None:
        axes = data.axes
    else:
        axes = tuple(axes)
        for a in axes:
            if a not in ("longitudinal", "lateral"):
                raise DataError(f"unknown axis {a!r}; expected 'longitudinal' or 'lateral'")
            if a not in data.axes:
                raise ModelError(f"{aircraft.path or aircraft.name}: no {a} data in the conditions used "
                                 f"({', '.join(data.conditions)})")
    if int(chunk) < 1:
        raise DataError("chunk must be a positive number of points")
    if backend not in _BACKENDS:
        raise DataError(f"unknown eigenvalue backend {backend!r}; expected one of {', '.join(_BACKENDS)}")
    if trim and (data.method != "hold" or W1 is not None or X1 is not None):
        raise ModelError("trim=True trims the nonlinear model of one condition: use method='hold' with "
                         "condition=..., and no weight or c.g. grid")
    Wg = W1 if W1 is not None else _NO_WEIGHT
    Xg = X1 if X1 is not None else _NO_SHIFT
    shape = (M1.size, H1.size, Wg.size, Xg.size)
    total = M1.size * H1.size * Wg.size * Xg.size
    roots = {ax: np.empty((total, 4), dtype=complex) for ax in axes}
    codes = {ax: np.empty((total, 4), dtype=np.int8) for ax in axes}
    # the vectorised kernels take each chunk's matrix entries as they are built; other backends, and
    # the trimmed longitudinal matrices, go through modal.modes4 afterwards
    if backend == "auto" and compiled.available():
        backend = "compiled"                      # the C loop: no import or JIT cost, any batch size
    later = set(axes) if backend not in ("auto", "poly") else ({"longitudinal"} & set(axes) if trim else set())
    small = backend == "auto" and total < modal.POLY_MIN_POINTS

    def on_chunk(ax, sl, ents, n, V):
        if ax in later:
            return
        if n == 1 and small:
            lam, code = modal.modes_one(ents, V, ax)
        elif small:
            lam, code = modal.modes4(modal.poly.matrices(ents, n), V, axis=ax)
        else:
            x, y, c = modal.modes_of(ents, n, V, ax)
            lam = np.empty((n, 4), dtype=complex)
            lam.real, lam.imag, code = x.T, y.T, c.T
        roots[ax][sl] = lam
        codes[ax][sl] = code

    A_out, out = derivative_buildup(aircraft, data, axes, M1, H1, Wg, Xg, extrapolate=extrapolate,
                                    builder=builder, progress=progress, chunk=chunk, on_chunk=on_chunk)
    if trim and "longitudinal" in axes:
        h = np.broadcast_to(H1[None, :, None, None], shape).reshape(-1)
        A_out["longitudinal"], out["alpha0"] = trimmed_longitudinal(aircraft, data.conditions[0], out["V"], h)
    for ax in axes:
        if ax in later:
            roots[ax], codes[ax] = modal.modes4(A_out[ax], out["V"], axis=ax, backend=backend)
        codes[ax] = codes[ax].reshape(shape + (4,))
        roots[ax] = roots[ax].reshape(shape + (4,))
        A_out[ax] = A_out[ax].reshape(shape + (4, 4))
    if progress is not None:
        progress(total, total)
    notes = _notes(data, extrapolate, aircraft.atmosphere, W1 is not None, X1 is not None, trim)
    return SweepResult(
        aircraft=aircraft.name, mach=M1, altitude=H1, weight=Wg, dxcg=Xg,
        **{k: v if v.shape == shape else v.reshape(shape) for k, v in out.items()},
        axes=tuple(axes), A=A_out, roots=roots, codes=codes, data=data, extrapolate=extrapolate,
        aircraft_class=aircraft.aircraft_class, category=aircraft.category, units=aircraft.units,
        title=aircraft.title, notes=notes, elapsed_s=time.perf_counter() - t_start)


def _notes(data: TableData, extrapolate: str, atmosphere: str, weights: bool, shifts: bool, trim: bool) -> tuple:
    """The notes of a sweep: they depend only on the table and the options, so kept on the table."""
    key = ("notes", extrapolate, atmosphere, weights, shifts, trim)
    notes = data._derived.get(key)
    if notes is not None:
        return notes
    notes = [f"derivatives: {_describe(data, extrapolate)}",
             "level flight at every point: C_L1 = W/(qbar S), thrust = drag (C_Tx1 = C_D1), "
             "trim angle of attack alpha_0L + C_L1/C_L_alpha",
             f"speed from Mach and the {atmosphere} standard atmosphere"]
    if weights:
        notes.append("weight varied: mass and C_L1 change, inertias held")
    if shifts:
        notes.append("c.g. varied: C_m_alpha shifted by C_L_alpha dxcg; C_m_q and C_m_alphadot held")
    if trim:
        notes.append("longitudinal: nonlinear model trimmed in level flight at every point (trim_batch) and "
                     "linearised by central differences; lateral: derivative build-up at the derivative trim")
    notes = data._derived[key] = tuple(notes + list(data.notes))
    return notes


def _describe(data: TableData, extrapolate: str) -> str:
    key = ("describe", extrapolate)
    text = data._derived.get(key)
    if text is None:
        text = data._derived[key] = _description(data, extrapolate)
    return text


def _description(data: TableData, extrapolate: str) -> str:
    if data.method == "hold":
        return f"nondimensional derivatives of condition '{data.conditions[0]}' held fixed at every point"
    mach = ", ".join(f"{m:g}" for m in data.mach_nodes)
    alt = ", ".join(f"{h / FT:,.0f} ft" for h in data.altitude_nodes)
    edge = ("held at the nearest tabulated value" if extrapolate == "hold" else "extended linearly")
    return (f"interpolated bilinearly between conditions {', '.join(data.conditions)} "
            f"(Mach {mach}; altitude {alt}); outside that range {edge}")
