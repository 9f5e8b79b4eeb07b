"""State matrices over a sweep grid by the derivative build-up, in level flight at every point.

The domain wrapper of the numeric kernels, broadcast over chunks of grid
points: the bilinear interpolation weights and the closed-form level-flight
state matrices of :mod:`phugoid.core.envelope`
(:func:`~phugoid.core.envelope.level_longitudinal_entries`, the default,
whose entries go on to the eigenvalue kernels of :mod:`phugoid.core.modal`
chunk by chunk), or the dimensional derivatives of :mod:`phugoid.core.derivatives`
(Roskam Part I Tables 5.1 and 5.3) and the general solve of
:mod:`phugoid.core.linear` (Etkin & Reid eqs. 4.9,18 and 4.9,19;
``builder="linear"``, the cross-check); density and speed of sound from
:func:`phugoid.core.atmosphere.density_and_speed_of_sound` (one point:
``density_and_speed_of_sound_one``).

At each point
-------------
Level flight is assumed (gamma = 0): speed from Mach and the aircraft's
standard atmosphere, C_L1 = W/(qbar S), trim angle of attack
alpha0 = alpha_0L + C_L1/C_L_alpha (alpha_0L = alpha0 - C_L1/C_L_alpha of the
tabulated conditions, interpolated), body-axis inertias rotated to stability
axes through alpha0, thrust equal to drag (C_Tx1 = C_D1, the trim drag
coefficient interpolated or held as tabulated).  A weight grid changes the
mass and C_L1 (inertias are held); a c.g. shift ``dxcg`` (fraction of the
MAC, positive aft) changes only C_m_alpha, by C_L_alpha dxcg (the tail arms
in C_m_q and C_m_alphadot are held).  The nonlinear trim is not used here
(see :mod:`phugoid.envelope.trimmed`).

How the work is laid out
------------------------
Once per table and set of axes (kept on the :class:`TableData`, see
:mod:`phugoid.envelope.tabulated`), the values the axes need are split into
those constant over the table (Python floats: every value with
``method="hold"``; zero derivatives dropped) and those that vary, stacked into
one array.  Per call, the varying ones are interpolated along Mach once per
distinct Mach number; per chunk of points, along altitude, then the matrices
are written entry by entry (a few numpy operations on the chunk per entry).
"""
from __future__ import annotations

import bisect
import math

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.core import derivatives as CD
from phugoid.core import envelope as CE
from phugoid.core import linear as CLin
from phugoid.core.atmosphere import density_and_speed_of_sound, density_and_speed_of_sound_one
from phugoid.core.modal.poly import sparse_entries
from phugoid.envelope.tabulated import EXTRA_KEYS, TableData
from phugoid.errors import ModelError

__all__ = ["derivative_buildup", "USED_KEYS", "BUILDERS"]

#: Nondimensional derivatives that enter each axis' state matrix.
USED_KEYS = {
    "longitudinal": ("CD_u", "CTx_u", "CD_alpha", "CD_q", "CD_alphadot", "CL_u", "CL_alpha", "CL_q", "CL_alphadot", "Cm_u",
                     "CmT_u", "Cm_alpha", "CmT_alpha", "Cm_q", "Cm_alphadot"),
    "lateral": ("CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r"),
}
BUILDERS = ("closed", "linear")


class _Layout:
    """The values a set of axes needs from a table: derivatives present, constants, interpolated stack."""

    __slots__ = ("keys", "nonzero", "const", "names", "stack", "cells")

    def __init__(self, data: TableData, axes):
        self.keys = tuple(k for k in data.keys if any(k in USED_KEYS[ax] for ax in axes))
        self.const = {}
        names, tables = [], []
        for k in self.keys + EXTRA_KEYS:
            t = data.values[k]
            if np.all(t == t.flat[0]):
                self.const[k] = float(t.flat[0])
            else:
                names.append(k)
                tables.append(t)
        self.nonzero = tuple(k for k in self.keys if self.const.get(k, 1.0) != 0.0)
        self.names = tuple(names)
        self.stack = np.stack(tables) if tables else None        # (K, n_mach_nodes, n_altitude_nodes)
        self.cells = {}                                          # (i, j) -> the corners of each value

    def corners(self, i, j):
        """[(f[i, j], f[i+1, j], f[i, j+1], f[i+1, j+1]) for each interpolated value] as floats."""
        c = self.cells.get((i, j))
        if c is None:
            st = self.stack
            i1, j1 = min(i + 1, st.shape[1] - 1), min(j + 1, st.shape[2] - 1)
            c = self.cells[(i, j)] = list(zip(st[:, i, j].tolist(), st[:, i1, j].tolist(), st[:, i, j1].tolist(),
                                              st[:, i1, j1].tolist()))
        return c


def _layout(data: TableData, axes) -> _Layout:
    key = ("layout", tuple(axes))
    lay = data._derived.get(key)
    if lay is None:
        lay = data._derived[key] = _Layout(data, axes)
    return lay


def derivative_buildup(aircraft: Aircraft, data: TableData, axes, mach, altitude, weight, dxcg, *,
                       extrapolate: str = "hold", builder: str = "closed", progress=None,
                       chunk: int = 4096, on_chunk=None):
    """State matrices and level-flight trim at every point of a Mach x altitude x weight x c.g. grid.

    Parameters
    ----------
    aircraft : Aircraft
        Geometry and standard atmosphere.
    data : TableData
        The tabulated derivatives (:func:`phugoid.envelope.tabulated.table_data`).
    axes : tuple of str
        ``"longitudinal"`` and/or ``"lateral"``.
    mach : ndarray, shape (nM,)
        Mach numbers [-].
    altitude : ndarray, shape (nH,)
        Geometric altitudes [m].
    weight : ndarray, shape (nW,)
        Weights [N]; ``nan`` means as tabulated.
    dxcg : ndarray, shape (nX,)
        c.g. shifts [fraction of MAC, positive aft].
    extrapolate : {"hold", "linear"}
        Outside the tabulated Mach-altitude range.
    builder : {"closed", "linear"}
        :func:`phugoid.core.envelope.level_longitudinal_from_coefficients`
        (and its lateral twin) or :func:`phugoid.core.derivatives.longitudinal`
        then :func:`phugoid.core.linear.longitudinal_matrices` (the same
        equations, equal to rounding).
    progress : callable, optional
        ``progress(done, total)`` [points], called with 0 first and after
        every chunk but the last.
    chunk : int
        Points per vectorised pass.
    on_chunk : callable, optional
        ``on_chunk(axis, sl, entries, n, V)`` after each chunk's matrices are
        written: the slice of points, the 16 matrix entries
        (:func:`phugoid.core.envelope.level_longitudinal_entries` layout;
        floats for a single point), their number and the airspeeds [m/s].

    Returns
    -------
    A : dict
        Axis -> state matrices, shape (N, 4, 4), N = nM nH nW nX in the order
        of ``numpy.meshgrid(..., indexing="ij")``: (u, w, q, theta) and
        (v, p, r, phi), stability axes [SI].
    fields : dict
        ``V`` [m/s], ``qbar`` [Pa], ``rho`` [kg/m^3], ``CL1`` [-], ``alpha0``
        [rad], ``mass`` [kg], ``n_alpha`` [g/rad], each shape (N,), and
        ``extrapolated`` (N,) bool.
    """
    M1, H1, Wg, Xg = mach, altitude, weight, dxcg
    nM, nH, nW, nX = M1.size, H1.size, Wg.size, Xg.size
    nWX = nW * nX
    total = nM * nH * nWX
    lay = _layout(data, axes)
    A_out = {ax: np.zeros((total, 4, 4)) for ax in axes}
    if total == 1:
        h = float(H1[0])
        rho, a = density_and_speed_of_sound_one(h, model=aircraft.atmosphere)   # validates the altitude
        return A_out, _single_point(aircraft, data, lay, axes, float(M1[0]), h, rho, a, float(Wg[0]),
                                    float(Xg[0]), extrapolate, builder, A_out, progress, on_chunk)
    rho_h, a_h = density_and_speed_of_sound(H1, model=aircraft.atmosphere)  # validates the altitude range
    i_m, t_m, out_m = CE.axis_weights(data.mach_nodes, M1, extrapolate=extrapolate)
    j_h, s_h, out_h = CE.axis_weights(data.altitude_nodes, H1, extrapolate=extrapolate)
    if lay.stack is not None:                 # along Mach once per distinct Mach: (K, nM, n_altitude_nodes)
        st = lay.stack
        T1 = st[:, i_m, :] if st.shape[1] == 1 else (
            (1.0 - t_m)[:, None] * st[:, i_m, :] + t_m[:, None] * st[:, i_m + 1, :])
        if st.shape[2] > 1:                   # node weights (n_altitude_nodes, nH): 1 - s at j, s at j + 1
            W_h = np.zeros((st.shape[2], H1.size))
            cols = np.arange(H1.size)
            W_h[j_h, cols] = 1.0 - s_h
            W_h[j_h + 1, cols] = s_h          # axis_weights: j <= n - 2
    # per (Mach, altitude) point, then spread over weight and c.g.
    V2 = np.multiply.outer(M1, a_h).reshape(-1)
    rho2 = rho_h if nM == 1 else np.repeat(rho_h[None, :], nM, axis=0).reshape(-1)
    q2 = 0.5 * rho2 * V2 * V2
    ex2 = np.logical_or.outer(out_m, out_h).reshape(-1)
    out = dict(zip(("CL1", "alpha0", "mass", "n_alpha"), np.empty((4, total))))
    if nWX == 1:
        out.update(V=V2, qbar=q2, rho=rho2, extrapolated=ex2)
    else:
        for k, v in (("V", V2), ("qbar", q2), ("rho", rho2), ("extrapolated", ex2)):
            out[k] = np.repeat(v, nWX)
    if progress is not None:
        progress(0, total)
    step = int(chunk)
    for s0 in range(0, total, step):
        s1 = min(total, s0 + step)
        sl = slice(s0, s1)
        cf = dict(lay.const)
        if lay.stack is not None:
            # along altitude, on the (Mach, altitude) rows this chunk touches: (1 - s) f_j + s f_j+1
            # (exact at the nodes), then spread over weight and c.g. and cut to the chunk
            p0, p1 = s0 // nWX, (s1 - 1) // nWX + 1
            m0, m1 = p0 // nH, (p1 - 1) // nH + 1
            rows = T1[:, m0:m1]
            if st.shape[2] > 1:
                # (1 - s) f_j + s f_j+1 summed node by node with each node's weight over the altitudes
                # (zero away from its segments): the same floats as the gather, without it
                vals = rows[:, :, 0, None] * W_h[0]
                for jn in range(1, st.shape[2]):
                    vals += rows[:, :, jn, None] * W_h[jn]
            else:
                vals = np.repeat(rows, nH, axis=2)
            vals = vals.reshape(vals.shape[0], -1)[:, p0 - m0 * nH:p1 - m0 * nH]
            if nWX > 1:
                vals = np.repeat(vals, nWX, axis=1)[:, s0 - p0 * nWX:s1 - p0 * nWX]
            cf.update(zip(lay.names, vals))
        dx = Xg[np.arange(s0, s1) % nX] if nX > 1 else float(Xg[0])
        if nW > 1 or np.isfinite(Wg[0]):
            Wp = Wg[(np.arange(s0, s1) // nX) % nW] if nW > 1 else Wg[0]
            mass = np.where(np.isfinite(Wp), Wp / cf["_g"], cf["_mass"])
        else:
            mass = cf["_mass"]
        fields = _fill(aircraft, lay, axes, cf, out["V"][sl], out["qbar"][sl], mass, dx, builder, s1 - s0,
                       {ax: A[sl] for ax, A in A_out.items()}, on_chunk, sl)
        for k, v in zip(("CL1", "alpha0", "mass", "n_alpha"), fields):
            out[k][sl] = v
        if progress is not None and s1 < total:
            progress(s1, total)
    return A_out, out


def _nodes(data: TableData):
    """Per table axis: (node list, first, last, tolerance of :func:`phugoid.core.envelope.axis_weights`)."""
    key = ("nodes",)
    hit = data._derived.get(key)
    if hit is None:
        hit = []
        for nodes in (data.mach_nodes, data.altitude_nodes):
            xs = nodes.tolist()
            hit.append((xs, xs[0], xs[-1], CE.NODE_RTOL * max(1.0, abs(xs[0]), abs(xs[-1]))))
        hit = data._derived[key] = tuple(hit)
    return hit


def _weight1(axis, x, extrapolate):
    """:func:`phugoid.core.envelope.axis_weights` of one float (the same arithmetic)."""
    xs, lo, hi, tol = axis
    n = len(xs)
    if n == 1:
        return 0, 0.0, abs(x - lo) > tol
    i = bisect.bisect_right(xs, x) - 1
    i = 0 if i < 0 else n - 2 if i > n - 2 else i
    t = (x - xs[i]) / (xs[i + 1] - xs[i])
    if extrapolate == "hold":
        t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
    return i, t, x < lo - tol or x > hi + tol


def _single_point(aircraft, data, lay, axes, M, H, rho, a, W, dx, extrapolate, builder, A_out, progress, on_chunk):
    """One grid point in Python floats (no array overhead; the arithmetic of the array path)."""
    if progress is not None:
        progress(0, 1)
    mach_axis, alt_axis = _nodes(data)
    i, t, out_m = _weight1(mach_axis, M, extrapolate)
    j, s, out_h = _weight1(alt_axis, H, extrapolate)
    cf = dict(lay.const)
    if lay.stack is not None:                 # the array path's arithmetic: along Mach, then along altitude
        t0, s0 = 1.0 - t, 1.0 - s
        cf.update(zip(lay.names, [(t0 * a + t * b) * s0 + (t0 * c + t * d) * s for a, b, c, d in lay.corners(i, j)]))
    V = M * a
    q = 0.5 * rho * V * V
    mass = W / cf["_g"] if math.isfinite(W) else cf["_mass"]
    CL1, alpha0, mass, n_alpha = _fill(aircraft, lay, axes, cf, V, q, mass, dx, builder, 1, A_out, on_chunk,
                                       slice(0, 1))
    keys = ("V", "qbar", "rho", "CL1", "alpha0", "mass", "n_alpha")
    fields = dict(zip(keys, np.array([[V], [q], [rho], [CL1], [alpha0], [mass], [n_alpha]], dtype=float)))
    fields["extrapolated"] = np.array([out_m or out_h])
    return fields


def _fill(aircraft, lay, axes, cf, V, q, mass, dx, builder, n, A_out, on_chunk, sl):
    """Write the state matrices of n points into ``A_out`` and return (CL1, alpha0, mass, n_alpha).

    ``cf`` holds the derivatives and tabulated values (floats or arrays of n); V, q, mass and
    the c.g. shift ``dx`` are floats or arrays of n.  ``on_chunk`` (if given) gets each axis'
    entries (see :func:`derivative_buildup`).
    """
    geo = aircraft.geometry
    nd_keys = lay.nonzero
    if (dx != 0.0) if isinstance(dx, float) else np.any(dx != 0):
        if "CL_alpha" not in lay.keys:
            raise ModelError("a c.g. shift needs C_L_alpha")
        cf["Cm_alpha"] = cf.get("Cm_alpha", 0.0) + cf["CL_alpha"] * dx
        nd_keys = nd_keys + ("Cm_alpha",)
    g = cf["_g"]
    qS = q * geo.S
    CL1 = (mass * g) / qS
    if "CL_alpha" in lay.keys:
        cla = cf.get("CL_alpha", 0.0)
        alpha0 = cf["_alpha_zl"] + CL1 / cla
        n_alpha = qS * cla / (mass * g)
    else:
        alpha0 = cf["_alpha0"]
        n_alpha = np.nan
    nd = {k: cf[k] for k in nd_keys if k in cf}
    if builder == "linear":                   # the general path, on arrays
        arr = lambda x: np.broadcast_to(np.asarray(x, dtype=float), (n,))  # noqa: E731
        full = {k: arr(cf.get(k, 0.0)) for k in lay.keys}
        Va, qa, ma, ga = arr(V), arr(q), arr(mass), arr(g)
    for ax in axes:
        if ax == "longitudinal" and builder == "closed":
            ents = CE.level_longitudinal_entries(nd, qS=qS, V=V, c=geo.c, mass=mass, Iy=cf["_Iy"], g=g, CL1=CL1,
                                                 CD1=cf["_CD"], Cm1=cf["_Cm"], CmT1=cf["_CmT"])
        elif ax == "longitudinal":
            kw = dict(CL1=arr(CL1), CD1=arr(cf["_CD"]), Cm1=arr(cf["_Cm"]), CmT1=arr(cf["_CmT"]))
            dd = CD.longitudinal(full, qbar=qa, S=geo.S, c=geo.c, V=Va, CTx1=kw["CD1"], **kw)
            A = CLin.longitudinal_matrices(dd, mass=ma, Iy=arr(cf["_Iy"]), U0=Va, W0=0.0, theta0=0.0, g=ga)[0]
            ents = None
        else:
            Ix, Iz, Ixz = CE.rotate_inertia(cf["_Ix"], cf["_Iz"], cf["_Ixz"], alpha0)
            if builder == "closed":
                ents = CE.level_lateral_entries(nd, qS=qS, V=V, b=geo.b, mass=mass, Ix=Ix, Iz=Iz, Ixz=Ixz, g=g)
            else:
                dl = CD.lateral(full, qbar=qa, S=geo.S, b=geo.b, V=Va)
                A = CLin.lateral_matrices(dl, mass=ma, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=Va, W0=0.0, theta0=0.0,
                                          g=ga)[0][..., :4, :4]
                ents = None
        if ents is None:
            A_out[ax][...] = A
            ents = (A_out[ax].reshape(16).tolist() if n == 1 else
                    sparse_entries(np.ascontiguousarray(A_out[ax].reshape(n, 16).T)))
        elif n == 1:
            ents = [0.0 if e is None else e if e.__class__ is float else
                    float(e[0]) if isinstance(e, np.ndarray) and e.ndim else float(e) for e in ents]
            A_out[ax][0] = [ents[0:4], ents[4:8], ents[8:12], ents[12:16]]
        else:
            ents = [e if e is None or e.__class__ is float or (isinstance(e, np.ndarray) and e.ndim)
                    else float(e) for e in ents]          # numpy scalars as floats (constant entries)
            CE.fill_matrices(ents, A_out[ax])
        if on_chunk is not None:
            on_chunk(ax, sl, ents, n, V)
    return CL1, alpha0, mass, n_alpha
