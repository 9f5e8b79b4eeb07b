"""Textbook forms of the stability derivatives, converted to phugoid's dimensional ones.

Plain numerics (floats or numpy arrays that broadcast), SI units, radians.  phugoid's
canonical dimensional derivatives are the absolute w- and v-based ones of Etkin & Reid
(``Xu``, ``Zw``, ``Mw_dot``, ``Lv``, ``Nr`` ..., :mod:`phugoid.core.linear`); each function
here is one exact conversion from a form in which a textbook prints them:

* :func:`w_based` -- Nelson's alpha- and beta-based derivatives (Z_alpha = u0 Z_w ...);
* :func:`unprimed` / :func:`primed` -- primed lateral derivatives (L'_p, N'_r ...);
* :func:`cook_to_dimensional` -- Cook's nondimensional ("dressed") derivatives;
* :func:`rotate_derivatives` -- derivatives from body to stability axes (or back).
"""
from __future__ import annotations

import numpy as np

#: alpha/beta-based key -> the w/v-based key it is U0 times (Nelson, *Flight Stability and
#: Automatic Control*, 2nd ed., 1998, ch. 4 and 5, his tables of dimensional derivatives:
#: Z_alpha = u0 Z_w, M_alpha = u0 M_w, M_alphadot = u0 M_wdot; Y_beta = u0 Y_v, L_beta = u0 L_v,
#: N_beta = u0 N_v)
ALPHA_BETA = {"X_alpha": "Xw", "Z_alpha": "Zw", "M_alpha": "Mw",
              "X_alphadot": "Xw_dot", "Z_alphadot": "Zw_dot", "M_alphadot": "Mw_dot",
              "Y_beta": "Yv", "L_beta": "Lv", "N_beta": "Nv",
              "L_beta_prime": "Lv_prime", "N_beta_prime": "Nv_prime"}

#: the variables (v, p, r and the lateral controls) of the lateral moment derivatives
LATERAL_VARIABLES = ("v", "p", "r", "_da", "_dr")


def w_based(d, *, U0):
    """w- and v-based derivatives from alpha- and beta-based ones.

    Parameters
    ----------
    d : mapping
        Derivatives keyed as in :data:`ALPHA_BETA` (``Z_alpha`` [N/rad or (m/s^2)/rad],
        ``M_alphadot`` [N m/(rad/s)] ...); other keys are ignored.
    U0 : float or array
        Steady speed along the x axis of the derivatives' axes [m/s] (stability axes: V).

    Returns
    -------
    dict
        ``Zw = Z_alpha/U0``, ``Mw_dot = M_alphadot/U0`` ... for each key of ``d`` in
        :data:`ALPHA_BETA`.

    Notes
    -----
    Nelson (1998) ch. 4 and 5 (his tables of dimensional derivatives): with alpha = w/u0 and beta = v/u0 (small
    perturbations), Z_alpha = u0 Z_w, M_alpha = u0 M_w, M_alphadot = u0 M_wdot,
    Y_beta = u0 Y_v, L_beta = u0 L_v, N_beta = u0 N_v (also for the primed L'_beta, N'_beta).
    beta = v/V holds in any axes; alpha = w/u0 only in stability axes (in body axes the
    perturbation in alpha is (U0 w - W0 u)/V^2).
    """
    return {ALPHA_BETA[k]: v / U0 for k, v in d.items() if k in ALPHA_BETA}


def primed(L, N, *, Ix, Iz, Ixz):
    """Primed lateral derivatives L', N' from absolute L, N derivatives (same variable).

    Parameters
    ----------
    L, N : float or array
        dL/dx and dN/dx for one variable x (v, p, r or a control) [N m per unit of x].
    Ix, Iz, Ixz : float or array
        Inertias in the axes of the derivatives [kg m^2].

    Returns
    -------
    (L', N') : the rows of p_dot and r_dot, [1/s^2 per unit of x].

    Notes
    -----
    Etkin & Reid, *Dynamics of Flight*, 3rd ed., eq. 4.9,19 solved for (p_dot, r_dot), the
    definition of the primed derivatives also used by Nelson (1998, ch. 5) and Stevens & Lewis,
    *Aircraft Control and Simulation*:
    L' = (L/Ix + (Ixz/Ix) N/Iz)/(1 - Ixz^2/(Ix Iz)), N' = (N/Iz + (Ixz/Iz) L/Ix)/(1 - Ixz^2/(Ix Iz)).
    """
    k = 1.0 - Ixz * Ixz / (Ix * Iz)
    Lm, Nm = L / Ix, N / Iz
    return (Lm + (Ixz / Ix) * Nm) / k, (Nm + (Ixz / Iz) * Lm) / k


def unprimed(Lp, Np, *, Ix, Iz, Ixz):
    """Absolute L, N derivatives from primed ones (the inverse of :func:`primed`).

    Parameters
    ----------
    Lp, Np : float or array
        L'_x, N'_x for one variable x [1/s^2 per unit of x].
    Ix, Iz, Ixz : float or array
        Inertias in the axes of the derivatives [kg m^2].

    Returns
    -------
    (L, N) [N m per unit of x]

    Notes
    -----
    The primed derivatives are p_dot and r_dot per unit of x (:func:`primed`), so from
    I_x p_dot - I_xz r_dot = L and I_z r_dot - I_xz p_dot = N (Etkin & Reid eq. 4.9,19):
    L = I_x L' - I_xz N', N = I_z N' - I_xz L'.
    """
    return Ix * Lp - Ixz * Np, Iz * Np - Ixz * Lp


def cook_factors(*, rho, V, S, c, b):
    """Normalising factor of each of Cook's nondimensional derivatives [SI].

    Parameters
    ----------
    rho [kg/m^3], V [m/s], S [m^2], c [m], b [m] : float or array

    Returns
    -------
    dict
        Key (``Xu``, ``Mq``, ``Zw_dot``, ``M_de``, ``Lp`` ...) -> the factor it is multiplied
        by to give the absolute dimensional derivative.

    Notes
    -----
    Cook, *Flight Dynamics Principles*, ch. 4, the tables of the normalising factors of the
    longitudinal and lateral derivatives (Cook's "dressed" dimensional derivative over its
    factor): Xu = (dX/du)/(rho V S/2), Xq = (dX/dq)/(rho V S c/2), Xw_dot = (dX/dw_dot)/(rho S c/2),
    Mu = (dM/du)/(rho V S c/2), Mq = (dM/dq)/(rho V S c^2/2), Mw_dot = (dM/dw_dot)/(rho S c^2/2),
    X_eta = (dX/deta)/(rho V^2 S/2), M_eta = (dM/deta)/(rho V^2 S c/2); Yv = (dY/dv)/(rho V S/2),
    Yp = (dY/dp)/(rho V S b/2), Lv = (dL/dv)/(rho V S b/2), Lp = (dL/dp)/(rho V S b^2/2),
    L_xi = (dL/dxi)/(rho V^2 S b/2).  So Cook's Mq is C_m_q/2 and Lv is C_l_beta
    (tests/test_format_forms.py).
    """
    h = 0.5 * rho * S
    out = {}
    for f, length in (("X", 1.0), ("Z", 1.0), ("M", c)):
        out[f"{f}u"] = out[f"{f}w"] = h * V * length
        out[f"{f}q"] = h * V * length * c
        out[f"{f}u_dot"] = out[f"{f}w_dot"] = h * length * c
        for s in ("de", "ih", "df", "dT"):
            out[f"{f}_{s}"] = h * V * V * length
    for f, length in (("Y", 1.0), ("L", b), ("N", b)):
        out[f"{f}v"] = h * V * length
        out[f"{f}p"] = out[f"{f}r"] = h * V * length * b
        for s in ("da", "dr"):
            out[f"{f}_{s}"] = h * V * V * length
    return out


def cook_to_dimensional(d, *, rho, V, S, c, b):
    """Absolute dimensional derivatives from Cook's nondimensional ones, in the same axes.

    Parameters
    ----------
    d : mapping
        Cook's nondimensional derivatives (keys of :func:`cook_factors`; rates per q c/V and
        p b/V, controls per rad).
    rho [kg/m^3], V [m/s], S [m^2], c [m], b [m] : float or array

    Returns
    -------
    dict
        The same keys, absolute SI (``Xu`` [N s/m], ``Mq`` [N m s/rad] ...).

    Notes
    -----
    Each value times its factor of :func:`cook_factors` (Cook ch. 4).  The factors do not
    depend on the axes, so body-axis data give body-axis derivatives.
    """
    f = cook_factors(rho=rho, V=V, S=S, c=c, b=b)
    return {k: v * f[k] for k, v in d.items()}


def _pair(d, out, a, b, cs, sn):
    """(out[a], out[b]) = R (d[a], d[b]) with R = [[c, s], [-s, c]] (where either is in ``d``)."""
    if a in d or b in d:
        x, z = d.get(a, 0.0), d.get(b, 0.0)
        out[a], out[b] = cs * x + sn * z, -sn * x + cs * z


def rotate_derivatives(d, eps):
    """Dimensional derivatives in axes turned by ``eps`` about y (body to stability: eps = alpha0).

    Parameters
    ----------
    d : mapping
        Absolute dimensional derivatives (``Xu``, ``Xw``, ``Xq``, ``Xu_dot``, ``Xw_dot``,
        ``Zu`` ... ``Mw_dot``, ``X_de`` ..., ``Yv`` ... ``Nr``, ``L_da`` ...) [SI], or Cook's
        nondimensional ones (their normalising factors are the same in both axes).
    eps : float or array
        Angle of the new x axis below the old one [rad]: alpha0 from body to stability
        axes, -alpha0 back.

    Returns
    -------
    dict
        The derivatives in the new axes.  Acceleration derivatives rotate into one another:
        a body-axis X_wdot, Z_wdot, M_wdot gives stability-axis u_dot derivatives as well.

    Notes
    -----
    With R = [[cos e, sin e], [-sin e, cos e]], the (u, w) velocities, the (X, Z) forces,
    the (p, r) rates and the (L, N) moments all turn as x' = R x, so a force-velocity block
    D = [[Xu, Xw], [Zu, Zw]] becomes R D R^T (likewise [[Xu_dot, Xw_dot], [Zu_dot, Zw_dot]]
    and [[Lp, Lr], [Np, Nr]]), a force column (Xq, Zq), (X_de, Z_de), (Lv, Nv), (L_da, N_da)
    becomes R times it, a moment row (Mu, Mw), (Mu_dot, Mw_dot), (Yp, Yr) becomes it times R^T,
    and Mq, Yv, Y_da are unchanged: the transformation of the derivatives from body to wind
    axes in Cook's appendix (Flight Dynamics Principles), e.g. Xu' = Xu cos^2 e + (Xw + Zu)
    sin e cos e + Zw sin^2 e, and the tensor rule of Etkin & Reid ch. 4 (as for the inertias,
    :func:`phugoid.aircraft.rotate_inertia`).
    """
    cs, sn = np.cos(eps), np.sin(eps)
    if np.ndim(eps) == 0:
        cs, sn = float(cs), float(sn)
    out = dict(d)
    for (xu, xw), (zu, zw) in ((("Xu", "Xw"), ("Zu", "Zw")), (("Xu_dot", "Xw_dot"), ("Zu_dot", "Zw_dot")),
                               (("Lp", "Lr"), ("Np", "Nr"))):
        if any(k in d for k in (xu, xw, zu, zw)):
            full = {k: d.get(k, 0.0) for k in (xu, xw, zu, zw)}
            tmp = {}
            _pair(full, tmp, xu, zu, cs, sn)        # R D: the columns of the block
            _pair(full, tmp, xw, zw, cs, sn)
            _pair(tmp, out, xu, xw, cs, sn)         # (R D) R^T: its rows
            _pair(tmp, out, zu, zw, cs, sn)
    for a, b in (("Xq", "Zq"), ("Lv", "Nv"), ("Mu", "Mw"), ("Mu_dot", "Mw_dot"), ("Yp", "Yr"),
                 *((f"X_{s}", f"Z_{s}") for s in ("de", "ih", "df", "dT")),
                 *((f"L_{s}", f"N_{s}") for s in ("da", "dr"))):
        _pair(d, out, a, b, cs, sn)                 # a column R x, or a row x R^T (the same numbers)
    return out
