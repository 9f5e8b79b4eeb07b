"""Nondimensional stability-axis derivatives to dimensional derivatives.

All functions broadcast over numpy arrays (one element per flight condition).
Returned derivatives are *absolute* (force per unit velocity [N s/m], moment
per unit rate [N m s/rad], ...), SI, stability axes.  Divide by m, I_y ... for
the per-unit-mass symbols of Nelson and Napolitano.

Notes
-----
Definitions follow Roskam, *Airplane Flight Dynamics and Automatic Flight
Controls*, Part I (1995), Table 5.1 and section 10.2, as used in Napolitano,
*Aircraft Dynamics* (2012), ch. 4 and in the 747 stability study's script:
u-derivatives are C_X_u = U1 dC_X/du, rates are normalised with c/(2 U1) and
b/(2 U1).  With alpha = w/U1 (stability axes, small perturbations),
X_w = X_alpha / U1, Z_w_dot = Z_alpha_dot / U1 and so on.
"""
from __future__ import annotations

import numpy as np

LON_CONTROLS = ("de", "ih", "df", "dT")
LAT_CONTROLS = ("da", "dr")
#: per control suffix: the nondimensional keys that make it present, and the dimensional keys it gives
_LON_CTRL = {s: ((f"CL_{s}", f"CD_{s}", f"Cm_{s}", f"CTx_{s}"), (f"X_{s}", f"Z_{s}", f"M_{s}"))
             for s in LON_CONTROLS}
_LAT_CTRL = {s: ((f"CY_{s}", f"Cl_{s}", f"Cn_{s}"), (f"Y_{s}", f"L_{s}", f"N_{s}")) for s in LAT_CONTROLS}
#: the nondimensional keys :func:`longitudinal` and :func:`lateral` read (controls included)
LON_READS = ("CD_u", "CTx_u", "CD_alpha", "CD_alphadot", "CD_q", "CL_u", "CL_alpha", "CL_q", "CL_alphadot", "Cm_u",
             "CmT_u", "Cm_alpha", "CmT_alpha", "Cm_q", "Cm_alphadot") + tuple(k for g, _ in _LON_CTRL.values() for k in g)
LAT_READS = ("CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r") + tuple(
    k for g, _ in _LAT_CTRL.values() for k in g)


def _g(d, k):
    return np.asarray(d.get(k, 0.0), dtype=float)


_NUMBER_TYPES = frozenset((float, int))


class ZeroDefault(dict):
    """A dict of one condition's derivatives in which an absent key reads as 0.0.

    The ``*_scalar`` functions take and return these: by contract every value is a Python float.
    """

    __slots__ = ()

    def __missing__(self, key):
        return 0.0


def _is_number(*xs) -> bool:
    """True when every x is a Python float or int (not a numpy scalar or array)."""
    return _NUMBER_TYPES.issuperset(map(type, xs))


def _present(d, table):
    """The control suffixes of ``table`` (``_LON_CTRL`` or ``_LAT_CTRL``) with a derivative in ``d``."""
    return tuple(s for s, (given, _) in table.items() if any(k in d for k in given))


def _lon(get, qS, c, V, CL1, CD1, CTx1, Cm1, CmT1, zero, controls, out):
    """The formulas of :func:`longitudinal` into ``out``, in floats or arrays (``get(key)``: 0 where absent)."""
    qSc, V2 = qS * c, 2 * V
    out.update({
        "Xu": (-qS * (get("CD_u") + 2 * CD1) + qS * (get("CTx_u") + 2 * CTx1)) / V,
        "Xw": -qS * (get("CD_alpha") - CL1) / V,
        "Xq": -qSc * get("CD_q") / V2,
        "Xw_dot": -qSc * get("CD_alphadot") / (V2 * V) + zero,
        "Zu": -qS * (get("CL_u") + 2 * CL1) / V,
        "Zw": -qS * (get("CL_alpha") + CD1) / V,
        "Zq": -qSc * get("CL_q") / V2,
        "Zw_dot": -qSc * get("CL_alphadot") / (V2 * V),
        "Mu": qSc * (get("Cm_u") + 2 * Cm1 + get("CmT_u") + 2 * CmT1) / V,
        "Mw": qSc * (get("Cm_alpha") + get("CmT_alpha")) / V,
        "Mq": qSc * c * get("Cm_q") / V2,
        "Mw_dot": qSc * c * get("Cm_alphadot") / (V2 * V),
    })
    for s in controls:
        (CLs, CDs, Cms, CTxs), (X, Z, M) = _LON_CTRL[s]
        out[X] = qS * (-get(CDs) + get(CTxs))
        out[Z] = -qS * get(CLs)
        out[M] = qSc * get(Cms)
    return out


def longitudinal(d, *, qbar, S, c, V, CL1, CD1, CTx1=None, Cm1=0.0, CmT1=0.0):
    """Absolute dimensional longitudinal derivatives from nondimensional ones.

    Parameters
    ----------
    d : mapping
        Nondimensional derivatives (``CL_alpha``, ``Cm_q`` ... per rad; Roskam
        u-derivative definition; rates per c/2V).
    qbar : array [Pa]
    S : float [m^2]
    c : float [m]
    V : array [m/s]
    CL1, CD1, CTx1, Cm1, CmT1 : array
        Steady-state coefficients; ``CTx1`` defaults to ``CD1`` (level flight).

    Returns
    -------
    dict
        ``Xu, Xw, Xq, Xw_dot, Zu, Zw, Zq, Zw_dot, Mu, Mw, Mq, Mw_dot`` and
        ``X_s, Z_s, M_s`` for each control suffix ``s`` present, SI absolute:
        arrays, or Python floats when every argument and value of ``d`` is a
        Python number (one condition: plain float arithmetic, no numpy call).

    Notes
    -----
    Roskam Part I Table 5.1 (with thrust terms X_Tu, M_Tu, M_Talpha):
    X_u = -qS (C_D_u + 2 C_D1)/U1 + qS (C_Tx_u + 2 C_Tx1)/U1,
    X_alpha = -qS (C_D_alpha - C_L1),  X_alphadot = -qS c C_D_alphadot/(2 U1),
    Z_u = -qS (C_L_u + 2 C_L1)/U1,
    Z_alpha = -qS (C_L_alpha + C_D1),  Z_alphadot = -qS c C_L_alphadot/(2 U1),
    Z_q = -qS c C_L_q/(2 U1),  M_u = qSc (C_m_u + 2 C_m1 + C_mT_u + 2 C_mT1)/U1,
    M_alpha = qSc (C_m_alpha + C_mT_alpha),  M_alphadot = qSc^2 C_m_alphadot/(2 U1),
    M_q = qSc^2 C_m_q/(2 U1).
    """
    if CTx1 is None:
        CTx1 = CD1
    controls = _present(d, _LON_CTRL)
    if _is_number(qbar, S, c, V, CL1, CD1, CTx1, Cm1, CmT1) and _is_number(*d.values()):
        return _lon(ZeroDefault(d).__getitem__, qbar * S, c, V, CL1, CD1, CTx1, Cm1, CmT1, 0.0, controls, {})
    qS = np.asarray(qbar, dtype=float) * S
    return _lon(lambda k: _g(d, k), qS, c, np.asarray(V, dtype=float), CL1, CD1, CTx1, Cm1, CmT1,
                np.zeros_like(qS), controls, {})


def longitudinal_scalar(d: ZeroDefault, *, qbar, S, c, V, CL1, CD1, CTx1, Cm1, CmT1, controls) -> ZeroDefault:
    """:func:`longitudinal` for one condition in Python floats, without its checks.

    Parameters
    ----------
    d : ZeroDefault
        Nondimensional derivatives (Python floats; absent ones read as 0).
    qbar [Pa], S [m^2], c [m], V [m/s], CL1, CD1, CTx1, Cm1, CmT1 [-] : float
    controls : sequence of str
        The suffixes of ``LON_CONTROLS`` to give ``X_s, Z_s, M_s`` for (those present in ``d``).

    Returns
    -------
    ZeroDefault
        The same keys and values as :func:`longitudinal`.
    """
    return _lon(d.__getitem__, qbar * S, c, V, CL1, CD1, CTx1, Cm1, CmT1, 0.0, controls, ZeroDefault())


def _lat(get, qS, b, V, controls, out):
    """The formulas of :func:`lateral` into ``out``, in floats or arrays."""
    qSb, V2 = qS * b, 2 * V
    qSbb = qSb * b
    out.update({
        "Yv": qS * get("CY_beta") / V,
        "Yp": qSb * get("CY_p") / V2,
        "Yr": qSb * get("CY_r") / V2,
        "Lv": qSb * get("Cl_beta") / V,
        "Lp": qSbb * get("Cl_p") / V2,
        "Lr": qSbb * get("Cl_r") / V2,
        "Nv": qSb * get("Cn_beta") / V,
        "Np": qSbb * get("Cn_p") / V2,
        "Nr": qSbb * get("Cn_r") / V2,
    })
    for s in controls:
        (CYs, Cls, Cns), (Y, L, N) = _LAT_CTRL[s]
        out[Y] = qS * get(CYs)
        out[L] = qSb * get(Cls)
        out[N] = qSb * get(Cns)
    return out


def lateral(d, *, qbar, S, b, V):
    """Absolute dimensional lateral-directional derivatives (stability axes, SI).

    Returns a dict of arrays, or of Python floats when every argument and value of
    ``d`` is a Python number.

    Notes
    -----
    Roskam Part I Table 5.3 / Nelson Table 4.5 (times m or I):
    Y_v = qS C_Y_beta/U1, Y_p = qS b C_Y_p/(2 U1), Y_r = qS b C_Y_r/(2 U1),
    L_v = qSb C_l_beta/U1, L_p = qSb^2 C_l_p/(2 U1), L_r = qSb^2 C_l_r/(2 U1),
    and N likewise with C_n; controls Y_d = qS C_Y_d, L_d = qSb C_l_d, N_d = qSb C_n_d.
    """
    controls = _present(d, _LAT_CTRL)
    if _is_number(qbar, S, b, V) and _is_number(*d.values()):
        return _lat(ZeroDefault(d).__getitem__, qbar * S, b, V, controls, {})
    return _lat(lambda k: _g(d, k), np.asarray(qbar, dtype=float) * S, b, np.asarray(V, dtype=float), controls, {})


def lateral_scalar(d: ZeroDefault, *, qbar, S, b, V, controls) -> ZeroDefault:
    """:func:`lateral` for one condition in Python floats, without its checks (see
    :func:`longitudinal_scalar`; ``controls`` from ``LAT_CONTROLS``)."""
    return _lat(d.__getitem__, qbar * S, b, V, controls, ZeroDefault())
