"""Right-hand side of the nonlinear aircraft model as scalar kernels (numba-compilable).

:func:`rhs` is a plain function of a parameter vector ``P`` (float64, layout
given by the index constants below), a table vector ``tab`` (float64: the
atmosphere table and the aerodynamic tables, at offsets stored in ``P``), the
state ``x``, the inputs ``u`` and the earth-axis wind ``w``; it writes the
state derivative into ``out`` (and the forces into ``aux``) and returns a
status (0, or :data:`BAD_ALTITUDE` when the altitude leaves the atmosphere
table).  It computes what :class:`phugoid.nonlinear.model.NonlinearModel`
computes, operation for operation but for cos(alpha), sin(alpha) taken from
the velocity components rather than from alpha and for products with
reciprocals in place of some divisions, so that the compiled and the Python
right-hand sides agree to rounding (a few units in the last place):

* atmosphere: linear interpolation in the model's uniform table of
  density and speed-of-sound ratios (``NonlinearModel.air``, built from
  :func:`phugoid.core.atmosphere.atmosphere`), scaled to the reference
  condition;
* aerodynamic coefficients: the build-up of
  :class:`phugoid.nonlinear.aero.AeroModel` (derivatives about a reference,
  Mach dependence of the u-derivatives, control slopes, the thrust
  pitching-moment terms), with the optional tables C_L(alpha), C_D(C_L)
  (linear interpolation held at the ends, as :func:`numpy.interp`) and
  C_m(alpha, elevator) (bilinear, clipped);
* thrust T = throttle T_1 (V / V_ref)^n_V (rho / rho_ref)^n_rho
  (:class:`phugoid.nonlinear.thrust.ThrustModel`);
* equations of motion of :mod:`phugoid.core.eom`: the body-axis
  longitudinal equations (Stengel (2012), "6th-order longitudinal equations
  of motion"), the hybrid equations (Stengel (2012), "Hybrid longitudinal
  equations of motion") and the 12-state rigid body with I_xz (Stengel
  (2014b), "Rigid-body equations"; Euler's equations as Stevens & Lewis,
  *Aircraft Control and Simulation*, 2nd ed., section 1.5), with the
  alpha_dot terms solved exactly and a steady uniform wind through the
  air-relative velocity.

Forms (``form`` argument): :data:`BODY`, :data:`BODY6`, :data:`HYBRID`,
:data:`HYBRID6`, :data:`FULL`, the states of
:data:`phugoid.nonlinear.model.FORMS`.  The 4-state forms take the altitude
``h`` [m] of the air, or the reference air when ``use_ref`` is true.

One function for the five forms, in three steps (the air-relative state of
the form; the forces, once; the form's equations of motion), rather than a
function per step: a call between compiled functions costs about as much as
a dozen multiplications, and this is the inner loop of every simulation,
trim and linearisation.  The loops over many states or time steps that call
it are in :mod:`phugoid.core.flight_loops`.
"""
from __future__ import annotations

import math
import zlib

__all__ = ["NPAR", "NAUX", "BODY", "BODY6", "HYBRID", "HYBRID6", "FULL", "BAD_ALTITUDE", "rhs", "interp1",
           "interp2"]

# forms
BODY, BODY6, HYBRID, HYBRID6, FULL = 0, 1, 2, 3, 4
#: status of a right-hand side whose altitude is outside the atmosphere table
BAD_ALTITUDE = 1

# parameter vector layout (indices into P)
(S, CBAR, SPAN, MASS, GRAV, IX, IY, IZ, IXZ, CSA, SSA, ALPHA_REF, MACH_REF, RHO_REF, A_REF,
 CL_REF, CD_REF, CM_REF, CL_AL, CL_U, CL_Q, CL_AD, CD_AL, CD_U, CD_Q, CD_AD, CM_AL, CM_U, CM_Q, CM_AD,
 DCMT_U, DCMT_AL, CL_E, CL_S, CL_F, CD_E, CD_S, CD_F, CM_E, CM_S, CM_F,
 LATERAL, CY_B, CY_P, CY_R, CR_B, CR_P, CR_R, CN_B, CN_P, CN_R, CY_A, CY_RU, CR_A, CR_RU, CN_A, CN_RU,
 T_PER, T_VREF, T_RHOREF, T_NV, T_NRHO, T_INC, T_CI, T_SI, T_ARM,
 ATM_ON, ATM_H0, ATM_DH, ATM_N, ATM_RHO, ATM_A,
 TCL_ON, TCL_X, TCL_Y, TCL_N, TCD_ON, TCD_X, TCD_Y, TCD_N,
 TCM_ON, TCM_X, TCM_NX, TCM_Y, TCM_NY, TCM_Z,
 INV_MASS, INV_IY, INV_GM, INV_MACH_REF, INV_T_VREF, INV_T_RHOREF, INV_ATM_DH, U_LON) = range(94)
# INV_*: reciprocals (1/m, 1/I_y, 1/(I_x I_z - I_xz^2), 1/M_ref, 1/V_ref, 1/rho_ref of the thrust law,
# 1/dh of the atmosphere table), so that the inner loop multiplies rather than divides.
#: slots of the control maps at U_LON and U_FULL (index of each in the input vector, -1 if absent):
#: elevator, stabilizer, flap, throttle, aileron, rudder
N_SLOTS = 6
U_FULL = U_LON + N_SLOTS
NPAR = U_FULL + N_SLOTS
#: size of ``aux``: T, D, L [N], M [N m], D_ad, L_ad [N s/rad], M_ad [N m s/rad], qbar S [N]
NAUX = 8


# ---------------------------------------------------------------------------
# tables and atmosphere
# ---------------------------------------------------------------------------

def interp1(tab, ox, oy, n, v):
    """Linear interpolation of the table x = tab[ox:ox+n], y = tab[oy:oy+n] at v, held outside.

    The expression of :func:`numpy.interp`: slope (v - x_j) + y_j on the interval
    x_j <= v < x_{j+1}, y_0 below and y_{n-1} at or above the range, nan for nan.
    """
    if v <= tab[ox]:
        return tab[oy]
    if v >= tab[ox + n - 1]:
        return tab[oy + n - 1]
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tab[ox + mid] <= v:
            lo = mid
        else:
            hi = mid
    slope = (tab[oy + lo + 1] - tab[oy + lo]) / (tab[ox + lo + 1] - tab[ox + lo])
    return slope * (v - tab[ox + lo]) + tab[oy + lo]


def _locate(tab, o, n, v):
    """(i, t): cell and fraction of v clipped to the grid tab[o:o+n] (Table2D._locate)."""
    if v < tab[o]:
        v = tab[o]
    elif v > tab[o + n - 1]:
        v = tab[o + n - 1]
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tab[o + mid] <= v:
            lo = mid
        else:
            hi = mid
    return lo, (v - tab[o + lo]) / (tab[o + lo + 1] - tab[o + lo])


def interp2(tab, ox, nx, oy, ny, oz, a, b):
    """Bilinear interpolation of z (nx, ny) at (a, b), clipped to the grid (Table2D)."""
    i, tx = _locate(tab, ox, nx, a)
    j, ty = _locate(tab, oy, ny, b)
    k = oz + i * ny + j
    z00, z01, z10, z11 = tab[k], tab[k + 1], tab[k + ny], tab[k + ny + 1]
    return (1 - tx) * (1 - ty) * z00 + tx * (1 - ty) * z10 + (1 - tx) * ty * z01 + tx * ty * z11


def rhs(P, tab, form, x, u, w, wind, use_ref, h, out, aux):
    """State derivative of ``form`` into ``out``; returns 0 or :data:`BAD_ALTITUDE`.

    Parameters
    ----------
    P, tab : ndarray
        Parameter and table vectors (module docstring).
    form : int
        :data:`BODY`, :data:`BODY6`, :data:`HYBRID`, :data:`HYBRID6` or :data:`FULL`.
    x : ndarray (n,)
        State [SI, rad].
    u : ndarray (m,)
        Inputs in the order of ``NonlinearModel.inputs_for(form)`` [rad; throttle -].
    w : ndarray (2,) or (3,)
        Earth-axis wind [m/s] (x forward/north, [y east,] z down); used when ``wind``.
    wind : bool
        Whether a wind is given (the equations then use the air-relative velocity).
    use_ref : bool
        4-state forms: the air of the reference condition (else that at ``h`` [m]).
    h : float
        Altitude of the 4-state forms [m].
    out : ndarray (n,)
        The derivative.
    aux : ndarray (:data:`NAUX`,)
        The forces (T, D, L, M, D_ad, L_ad, M_ad) at alpha_dot = 0 and qbar S.

    Notes
    -----
    Step 1, air-relative state: hybrid, V_a and the angle eps of the
    air-relative velocity from the wind along and normal to the path;
    body and 12 states, (u_a, w_a[, v_a]) = body velocity minus the body
    components of the wind (H^T w, :func:`phugoid.core.eom.body_to_earth`),
    alpha = atan2(w_a, u_a), beta = asin(v_a / V_a).  Step 2, forces
    (``NonlinearModel.longitudinal_forces``).  Step 3, the equations of
    :func:`phugoid.core.eom.hybrid_longitudinal`,
    :func:`~phugoid.core.eom.body_longitudinal`, :func:`~phugoid.core.eom.rigid_body`
    (with :func:`~phugoid.core.eom.rotational_accelerations`, the alpha_dot
    terms solved as :func:`phugoid.core.eom._alpha_dot`).
    """
    full = form == FULL
    hyb = form == HYBRID or form == HYBRID6
    six = form == BODY6 or form == HYBRID6
    base = U_FULL if full else U_LON
    i0, i1, i2, i3 = int(P[base]), int(P[base + 1]), int(P[base + 2]), int(P[base + 3])
    de = u[i0] if i0 >= 0 else 0.0
    ds = u[i1] if i1 >= 0 else 0.0
    df = u[i2] if i2 >= 0 else 0.0
    thr = u[i3] if i3 >= 0 else 0.0
    # -- 1. the air-relative state -------------------------------------------------------
    ub = vb = wb = p = q = r = th = 0.0
    ua = va = wa = V = gam = sg = cg = eps = iVp = 0.0
    sf = cf = st = ct = ss = cs = 0.0
    vd = Lp = Np = Ix = Iz = Ixz = 0.0
    if full:
        ub, vb, wb = x[0], x[1], x[2]
        p, q, r = x[6], x[7], x[8]
        sf, cf = math.sin(x[9]), math.cos(x[9])
        th = x[10]
        st, ct = math.sin(th), math.cos(th)
        ss, cs = math.sin(x[11]), math.cos(x[11])
        ua, va, wa = ub, vb, wb
        if wind:
            ua = ub - (ct * cs * w[0] + ct * ss * w[1] + -st * w[2])
            va = vb - ((-cf * ss + sf * st * cs) * w[0] + (cf * cs + sf * st * ss) * w[1] + sf * ct * w[2])
            wa = wb - ((sf * ss + cf * st * cs) * w[0] + (-sf * cs + cf * st * ss) * w[1] + cf * ct * w[2])
        Va = math.sqrt(ua * ua + va * va + wa * wa)
        alpha = math.atan2(wa, ua)
        iVp = 1.0 / math.sqrt(ua * ua + wa * wa)     # 1 / speed in the plane of symmetry
        ca, sa = ua * iVp, wa * iVp
        alt = -x[5]
    elif hyb:
        V, gam, q, alpha = x[0], x[1], x[2], x[3]
        sg, cg = math.sin(gam), math.cos(gam)
        Va = V
        ca = sa = 0.0
        if wind:
            Wt = w[0] * cg - w[1] * sg
            Wn = w[0] * sg + w[1] * cg
            Va = math.sqrt((V - Wt) ** 2 + Wn * Wn)
            eps = math.atan2(Wn, V - Wt)
        alt = x[5] if six else h
    else:
        ub, wb, q, th = x[0], x[1], x[2], x[3]
        st, ct = math.sin(th), math.cos(th)
        ua, wa = ub, wb
        if wind:
            ua = ub - (w[0] * ct - w[1] * st)
            wa = wb - (w[0] * st + w[1] * ct)
        Va = math.sqrt(ua * ua + wa * wa)
        alpha = math.atan2(wa, ua)
        iVp = 1.0 / Va
        ca, sa = ua * iVp, wa * iVp
        alt = -x[5] if six else h
    # -- air: NonlinearModel.air, the model's table ---------------------------------------
    if P[ATM_ON] == 0.0 or (use_ref and not (full or six)):
        rho = P[RHO_REF]
        a = P[A_REF]
    else:
        n = int(P[ATM_N])
        kk = (alt - P[ATM_H0]) * P[INV_ATM_DH]
        if not (0.0 <= kk <= n - 1):        # also refuses nan
            return BAD_ALTITUDE
        i = int(kk)
        if i >= n - 1:
            i = n - 2
        f = kk - i
        o = int(P[ATM_RHO]) + i
        oa = int(P[ATM_A]) + i
        rho = (tab[o] + f * (tab[o + 1] - tab[o])) * P[RHO_REF]
        a = (tab[oa] + f * (tab[oa + 1] - tab[oa])) * P[A_REF]
    # -- 2. forces: AeroModel.longitudinal (module docstring of phugoid.nonlinear.aero), ThrustModel.thrust
    al = alpha - eps
    c = P[CBAR]
    qS = 0.5 * rho * Va * Va * P[S]
    hiVa = 0.5 / Va
    q_hat = q * c * hiVa
    da = al - P[ALPHA_REF]
    dM = (Va / a) * P[INV_MACH_REF] - 1.0
    if P[TCL_ON] != 0.0:
        CL = interp1(tab, int(P[TCL_X]), int(P[TCL_Y]), int(P[TCL_N]), al)
    else:
        CL = P[CL_REF] + P[CL_AL] * da
    CL = CL + P[CL_U] * dM + P[CL_Q] * q_hat
    CL = CL + P[CL_E] * de + P[CL_S] * ds + P[CL_F] * df
    if P[TCD_ON] != 0.0:
        CD = interp1(tab, int(P[TCD_X]), int(P[TCD_Y]), int(P[TCD_N]), CL)
    else:
        CD = P[CD_REF] + P[CD_AL] * da
    CD = CD + P[CD_U] * dM + P[CD_Q] * q_hat
    CD = CD + P[CD_E] * de + P[CD_S] * ds + P[CD_F] * df
    if P[TCM_ON] != 0.0:
        Cm = interp2(tab, int(P[TCM_X]), int(P[TCM_NX]), int(P[TCM_Y]), int(P[TCM_NY]), int(P[TCM_Z]), al, de)
        Cm = Cm + P[CM_U] * dM + P[CM_Q] * q_hat + P[DCMT_U] * dM + P[DCMT_AL] * da
        Cm = Cm + P[CM_S] * ds + P[CM_F] * df
    else:
        Cm = P[CM_REF] + P[CM_AL] * da
        Cm = Cm + P[CM_U] * dM + P[CM_Q] * q_hat + P[DCMT_U] * dM + P[DCMT_AL] * da
        Cm = Cm + P[CM_E] * de + P[CM_S] * ds + P[CM_F] * df
    T = thr * P[T_PER]
    if P[T_NV] != 0.0:
        T = T * (Va * P[INV_T_VREF]) ** P[T_NV]
    if P[T_NRHO] != 0.0:
        T = T * (rho * P[INV_T_RHOREF]) ** P[T_NRHO]
    M = qS * c * Cm
    if P[T_ARM] != 0.0:
        M = M + T * P[T_ARM]
    k = qS * c * hiVa
    D, L, Dad, Lad, Mad = qS * CD, qS * CL, k * P[CD_AD], k * P[CL_AD], k * c * P[CM_AD]
    aux[0], aux[1], aux[2], aux[3], aux[4], aux[5], aux[6], aux[7] = T, D, L, M, Dad, Lad, Mad, qS
    # -- 3. equations of motion --------------------------------------------------------------
    im = P[INV_MASS]
    iIy = P[INV_IY]
    g = P[GRAV]
    Iy = P[IY]
    if hyb:
        ai = alpha + P[T_INC]
        se = 0.0
        ce = 1.0
        if not wind:
            Ft = T * math.cos(ai) - D
            Fn = T * math.sin(ai) + L
        else:
            se = math.sin(eps)
            ce = math.cos(eps)
            Ft = T * math.cos(ai) - D * ce - L * se
            Fn = T * math.sin(ai) + L * ce - D * se
        iV = 1.0 / V
        Vd = Ft * im - g * sg
        gd = (Fn * im - g * cg) * iV
        qd = M * iIy
        ad = q - gd
        if Lad != 0.0 or Dad != 0.0 or Mad != 0.0:
            if not wind:
                ad = ad / (1.0 + Lad * im * iV)
                gd = q - ad
                Vd = Vd - Dad * ad * im
                qd = qd + Mad * ad * iIy
            else:
                aV = -(Dad * ce + Lad * se) * im
                ag = (Lad * ce - Dad * se) * im * iV
                ada = (q - (V * gd * ce - Vd * se) / Va) / (1.0 + (V * ag * ce - aV * se) / Va)
                Vd = Vd + aV * ada
                gd = gd + ag * ada
                qd = qd + Mad * ada * iIy
                ad = q - gd
        out[0] = Vd
        out[1] = gd
        out[2] = qd
        out[3] = ad
        if six:
            out[4] = V * cg
            out[5] = V * sg
        return 0
    X = T * P[T_CI] - D * ca + L * sa          # body axes (NonlinearModel._body_forces_lon)
    Z = -T * P[T_SI] - D * sa - L * ca
    Xad = -Dad * ca + Lad * sa
    Zad = -Dad * sa - Lad * ca
    Y = Lb = Nb = 0.0
    if full and P[LATERAL] != 0.0:
        beta = math.asin(va * (2.0 * hiVa))
        csa = P[CSA]
        ssa = P[SSA]
        kb = P[SPAN] * hiVa
        p_hat = (p * csa + r * ssa) * kb
        r_hat = (-p * ssa + r * csa) * kb
        i4, i5 = int(P[U_FULL + 4]), int(P[U_FULL + 5])
        dail = u[i4] if i4 >= 0 else 0.0
        drud = u[i5] if i5 >= 0 else 0.0
        CY = P[CY_B] * beta + P[CY_P] * p_hat + P[CY_R] * r_hat + P[CY_A] * dail + P[CY_RU] * drud
        Cl = P[CR_B] * beta + P[CR_P] * p_hat + P[CR_R] * r_hat + P[CR_A] * dail + P[CR_RU] * drud
        Cn = P[CN_B] * beta + P[CN_P] * p_hat + P[CN_R] * r_hat + P[CN_A] * dail + P[CN_RU] * drud
        qSb = 0.5 * rho * Va * Va * P[S]
        Y = qSb * CY
        Ls = qSb * P[SPAN] * Cl
        Ns = qSb * P[SPAN] * Cn
        Lb = Ls * csa - Ns * ssa
        Nb = Ls * ssa + Ns * csa
    if full:
        ud = X * im - g * st + r * vb - q * wb
        vd = Y * im + g * sf * ct - r * ub + p * wb
        wd = Z * im + g * cf * ct + q * ub - p * vb
        Ix = P[IX]
        Iz = P[IZ]
        Ixz = P[IXZ]
        Lp = Lb + q * (Ixz * p + (Iy - Iz) * r)
        Np = Nb + q * ((Ix - Iy) * p - Ixz * r)
        qd = (M - (Ix - Iz) * p * r - Ixz * (p * p - r * r)) * iIy
        ua0 = X * im - g * st + r * va - q * wa
        wa0 = Z * im + g * cf * ct + q * ua - p * va
    else:
        ud = X * im - g * st - q * wb
        wd = Z * im + g * ct + q * ub
        qd = M * iIy
        ua0 = X * im - g * st - q * wa
        wa0 = Z * im + g * ct + q * ua
    if Xad != 0.0 or Zad != 0.0 or Mad != 0.0:     # alpha_dot of the air-relative velocity, solved exactly
        if not wind:
            ua0, wa0 = ud, wd
        iV2 = iVp * iVp
        ad = ((ua * wa0 - wa * ua0) * iV2) / (1.0 - (ua * Zad - wa * Xad) * im * iV2)
        ud = ud + Xad * ad * im
        wd = wd + Zad * ad * im
        qd = qd + Mad * ad * iIy
    if not full:
        out[0] = ud
        out[1] = wd
        out[2] = qd
        out[3] = q
        if six:
            out[4] = ct * ub + st * wb
            out[5] = -st * ub + ct * wb
        return 0
    out[0] = ud
    out[1] = vd
    out[2] = wd
    out[3] = ct * cs * ub + (-cf * ss + sf * st * cs) * vb + (sf * ss + cf * st * cs) * wb
    out[4] = ct * ss * ub + (cf * cs + sf * st * ss) * vb + (-sf * cs + cf * st * ss) * wb
    out[5] = -st * ub + sf * ct * vb + cf * ct * wb
    out[6] = (Iz * Lp + Ixz * Np) * P[INV_GM]
    out[7] = qd
    out[8] = (Ixz * Lp + Ix * Np) * P[INV_GM]
    qr = q * sf + r * cf
    ict = 1.0 / ct
    out[9] = p + qr * (st * ict)
    out[10] = q * cf - r * sf
    out[11] = qr * ict
    return 0


#: the functions :func:`rhs` calls, for :func:`phugoid.core.modal.eigenvalues.numba_compile`
HELPERS = ("interp1", "_locate", "interp2", "rhs")


def _identity() -> float:
    """A checksum of this module's kernels and layout: the code of each function and every constant."""
    parts = []
    for fn in (interp1, _locate, interp2, rhs):
        c = fn.__code__
        parts.append(c.co_code + repr((c.co_consts, c.co_names, c.co_varnames)).encode())
    layout = sorted((k, v) for k, v in globals().items() if k.isupper() and isinstance(v, int))
    parts.append(repr(layout).encode())
    return float(zlib.crc32(b"".join(parts)))


#: identity of this version of :func:`rhs`, checked by the compiled loops of :mod:`phugoid.core.flight_loops`
RHS_ID = _identity()
