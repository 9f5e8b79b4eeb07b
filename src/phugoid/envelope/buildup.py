"""State matrices over a sweep grid by the derivative build-up, in level flight at every point.

The domain wrapper of three numeric kernels, broadcast over chunks of grid
points: the bilinear interpolation weights of :mod:`phugoid.core.envelope`,
the dimensional derivatives of :mod:`phugoid.core.derivatives` (Roskam Part I
Tables 5.1 and 5.3) and the state matrices of :mod:`phugoid.core.envelope`
(closed form) or :mod:`phugoid.core.linear` (Etkin & Reid eqs. 4.9,18 and
4.9,19).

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
"""
from __future__ import annotations

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.core import derivatives as CD
from phugoid.core import envelope as CE
from phugoid.core import linear as CLin
from phugoid.core.atmosphere import atmosphere
from phugoid.envelope.tabulated import EXTRA_KEYS, TableData
from phugoid.errors import ModelError

__all__ = ["derivative_buildup", "USED_KEYS", "BUILDERS"]

#: Nondimensional derivatives that enter each axis' state matrix.
USED_KEYS = {
    "longitudinal": ("CD_u", "CTx_u", "CD_alpha", "CD_q", "CL_u", "CL_alpha", "CL_q", "CL_alphadot", "Cm_u",
                     "CmT_u", "Cm_alpha", "CmT_alpha", "Cm_q", "Cm_alphadot"),
    "lateral": ("CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r"),
}
BUILDERS = ("closed", "linear")


def derivative_buildup(aircraft: Aircraft, data: TableData, axes, mach, altitude, weight, dxcg, *,
                       extrapolate: str = "hold", builder: str = "closed", progress=None,
                       chunk: int = 4096):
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
        :func:`phugoid.core.envelope.level_longitudinal_matrices` (and its
        lateral twin) or :func:`phugoid.core.linear.longitudinal_matrices`.
    progress : callable, optional
        ``progress(done, total)`` [points], called with 0 first and after
        every chunk but the last.
    chunk : int
        Points per vectorised pass.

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
    atm = atmosphere(H1, model=aircraft.atmosphere)  # validates the altitude range
    shape = (M1.size, H1.size, Wg.size, Xg.size)
    total = int(np.prod(shape))
    iM, iH, iW, iX = (a.ravel() for a in np.meshgrid(np.arange(M1.size), np.arange(H1.size),
                                                      np.arange(Wg.size), np.arange(Xg.size), indexing="ij"))
    # separable interpolation: along Mach once per distinct Mach, along altitude per chunk
    keys = [k for k in data.keys if any(k in USED_KEYS[ax] for ax in axes)]
    names = keys + list(EXTRA_KEYS)
    table = np.stack([data.values[k] for k in names])                      # (K, nm, nh)
    i_m, t_m, out_m = CE.axis_weights(data.mach_nodes, M1, extrapolate=extrapolate)
    i_m1 = np.minimum(i_m + 1, table.shape[1] - 1)
    T1 = (1 - t_m)[None, :, None] * table[:, i_m, :] + t_m[None, :, None] * table[:, i_m1, :]  # (K, nM, nh)
    j_h, s_h, out_h = CE.axis_weights(data.altitude_nodes, H1, extrapolate=extrapolate)
    j_h1 = np.minimum(j_h + 1, table.shape[2] - 1)
    col = {k: n for n, k in enumerate(names)}
    out = {k: np.empty(total) for k in ("V", "qbar", "rho", "CL1", "alpha0", "mass", "n_alpha")}
    out["extrapolated"] = (out_m[iM] | out_h[iH])
    A_out = {ax: np.empty((total, 4, 4)) for ax in axes}
    geo = aircraft.geometry
    a_h, rho_h = np.asarray(atm.a, dtype=float).reshape(-1), np.asarray(atm.rho, dtype=float).reshape(-1)
    if progress is not None:
        progress(0, total)
    step = int(chunk)
    for s0 in range(0, total, step):
        sl = slice(s0, min(total, s0 + step))
        im, ih = iM[sl], iH[sl]
        M = M1[im]
        V = M * a_h[ih]
        rho = rho_h[ih]
        q = 0.5 * rho * V * V
        sw = s_h[ih]
        vals = (1 - sw) * T1[:, im, j_h[ih]] + sw * T1[:, im, j_h1[ih]]        # (K, n)
        val = {k: vals[col[k]] for k in names}
        nd = {k: val[k] for k in keys}
        dx = Xg[iX[sl]]
        if np.any(dx != 0):
            if "CL_alpha" not in nd:
                raise ModelError("a c.g. shift needs C_L_alpha")
            nd["Cm_alpha"] = nd.get("Cm_alpha", 0.0) + nd["CL_alpha"] * dx
        g = val["_g"]
        Wp = Wg[iW[sl]]
        mass = np.where(np.isfinite(Wp), Wp / g, val["_mass"])
        CL1 = CE.level_flight_CL(mass * g, q, geo.S)
        if "CL_alpha" in nd:
            alpha0 = val["_alpha_zl"] + CL1 / nd["CL_alpha"]
            n_alpha = q * geo.S * nd["CL_alpha"] / (mass * g)
        else:
            alpha0 = val["_alpha0"]
            n_alpha = np.full(M.shape, np.nan)
        if "longitudinal" in axes:
            dd = CD.longitudinal(nd, qbar=q, S=geo.S, c=geo.c, V=V, CL1=CL1, CD1=val["_CD"],
                                 CTx1=val["_CD"], Cm1=val["_Cm"], CmT1=val["_CmT"])
            if builder == "closed":
                A_out["longitudinal"][sl] = CE.level_longitudinal_matrices(dd, mass=mass, Iy=val["_Iy"], U0=V, g=g)
            else:
                A_out["longitudinal"][sl] = CLin.longitudinal_matrices(dd, mass=mass, Iy=val["_Iy"], U0=V,
                                                                       W0=0.0, theta0=0.0, g=g)[0]
        if "lateral" in axes:
            Ix, Iz, Ixz = CE.rotate_inertia(val["_Ix"], val["_Iz"], val["_Ixz"], alpha0)
            dl = CD.lateral(nd, qbar=q, S=geo.S, b=geo.b, V=V)
            if builder == "closed":
                A_out["lateral"][sl] = CE.level_lateral_matrices(dl, mass=mass, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=V, g=g)
            else:
                A_out["lateral"][sl] = CLin.lateral_matrices(dl, mass=mass, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=V, W0=0.0,
                                                             theta0=0.0, g=g)[0][..., :4, :4]
        for k, v in (("V", V), ("qbar", q), ("rho", rho), ("CL1", CL1), ("alpha0", alpha0),
                     ("mass", mass), ("n_alpha", n_alpha)):
            out[k][sl] = v
        if progress is not None and sl.stop < total:
            progress(sl.stop, total)
    return A_out, out
