"""Control-surface hinge degrees of freedom added to linear airframe models.

Plain functions on numpy arrays, SI units and radians; everything broadcasts
over leading dimensions (one per flight condition).

A free surface of hinge inertia ``I_s`` [kg m^2] obeys (XV-5A report, GE
R64FPD151, appendix 6.4; derivation in ``docs/controls-free.md``)::

    delta_ddot + c . x_dot = K_s C_h(x, x_dot, delta, delta_dot) + HM / I_s,
    K_s = q0 (S c)_s / I_s                                        [1/s^2]

where ``c . x_dot`` is the airframe's angular acceleration about the hinge
line (q_dot for the elevator, r_dot for the rudder, 0 for an aileron or tab
hinged along the span) and HM an applied hinge moment [N m] (stick force
through the gearing).  With the airframe written as ``x_dot = A x + b delta
+ B u`` (no delta_dot or delta_ddot terms in the airframe equations), the
hinge equation is

    delta_ddot = (h + e A) x + (H_delta + e b) delta + H_deltadot delta_dot
                 + e B u + HM / I_s,       e = d - c,

with ``h`` the hinge-moment row on the airframe states, ``d`` the row on their
derivatives (alpha_dot, beta_dot, q_dot ... terms).  The augmented state is
(x, delta, delta_dot).
"""
from __future__ import annotations

import numpy as np


def hinge_constant(qbar, area, chord, inertia):
    """K_s = q0 S_s c_s / I_s [1/s^2].

    Parameters
    ----------
    qbar : array_like
        Dynamic pressure q0 [Pa].
    area : array_like
        Surface area aft of the hinge line S_s [m^2].
    chord : array_like
        Mean chord of that area c_s [m].
    inertia : array_like
        Mass moment of inertia about the hinge line I_s [kg m^2].

    Notes
    -----
    XV-5A report appendix 6.4: K_e = q0 (S c)_e / I_e, K_r, K_t likewise.
    """
    return np.asarray(qbar, dtype=float) * np.asarray(area, dtype=float) * np.asarray(chord, dtype=float) \
        / np.asarray(inertia, dtype=float)


def _g(ch, key):
    return np.asarray(ch.get(key, 0.0), dtype=float)


def _row(*items):
    arrs = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in items])
    return np.stack(arrs, axis=-1)


def elevator_hinge_rows(ch, *, K, chord, U0, a):
    """Hinge-equation rows of a free elevator on stability-axis (u, w, q, theta).

    Parameters
    ----------
    ch : mapping
        Hinge-moment derivatives [per rad]: ``Ch_delta``, ``Ch_deltadot`` (per
        delta_dot c_s/2U0), ``Ch_alpha``, ``Ch_alphadot`` (per alpha_dot c_s/2U0),
        ``Ch_q`` (per q c_s/2U0), ``Ch_qdot`` (per q_dot c_s/2U0 [per rad/s]),
        ``Ch_mach`` (dC_h/dM); missing keys are 0.
    K : array_like
        Hinge constant q0 (S c)_s / I_s [1/s^2].
    chord : array_like
        Surface chord c_s [m] used to normalise the rates.
    U0 : array_like
        Trim airspeed [m/s].
    a : array_like
        Speed of sound [m/s] (for ``Ch_mach``: dC_h/du = (dC_h/dM)/a).

    Returns
    -------
    h, d, c : ndarray (..., 4)
        Rows on x, on x_dot (aerodynamic) and the hinge-axis angular
        acceleration on x_dot (theta_ddot = q_dot).
    H_delta [1/s^2], H_deltadot [1/s] : ndarray

    Notes
    -----
    XV-5A report appendix 6.4, elevator equation: delta_e_ddot + theta_ddot =
    H_u u + H_alphadot w_dot/U0 + H_alpha w/U0 + H_q q + H_qdot q_dot +
    H_deltadot delta_e_dot + H_delta delta_e, with H_x = K_e C_h_x for static
    terms and H_x = K_e c_e/(2 U0) C_h_x for rate terms.
    """
    K, U0 = np.asarray(K, dtype=float), np.asarray(U0, dtype=float)
    k = np.asarray(chord, dtype=float) / (2 * U0)
    z = np.zeros_like(K * k)
    h = K[..., None] * _row(_g(ch, "Ch_mach") / np.asarray(a, dtype=float) + z, _g(ch, "Ch_alpha") / U0 + z,
                            _g(ch, "Ch_q") * k + z, z)
    d = K[..., None] * _row(z, _g(ch, "Ch_alphadot") * k / U0 + z, _g(ch, "Ch_qdot") * k + z, z)
    c = _row(z, z, z + 1.0, z)
    return h, d, c, K * _g(ch, "Ch_delta"), K * k * _g(ch, "Ch_deltadot")


def lateral_hinge_rows(ch, *, K, chord, U0, axis, gearing=1.0):
    """Hinge-equation rows of a free rudder, aileron or aileron tab on (v, p, r, phi).

    Parameters
    ----------
    ch : mapping
        Hinge-moment derivatives of the free surface [per rad]: ``Ch_delta``,
        ``Ch_deltadot`` (its own deflection and rate), ``Ch_beta``,
        ``Ch_betadot``, ``Ch_p``, ``Ch_pdot``, ``Ch_r``, ``Ch_rdot`` (rates
        per x c_s/2U0) and, for a tab driving the aileron, ``Ch_delta_a``,
        ``Ch_deltadot_a`` (per aileron deflection and rate).
    K : array_like
        Hinge constant q0 (S c)_s / I_s of the free surface [1/s^2].
    chord : array_like
        Chord c_s of the free surface [m].
    U0 : array_like
        Trim airspeed [m/s].
    axis : {"yaw", "none"}
        Airframe rotation about the hinge line: ``"yaw"`` (rudder: r_dot),
        ``"none"`` (aileron or tab hinged along the span).
    gearing : array_like
        d(delta_a)/d(delta_free): 1 when the aileron itself floats, the tab
        gearing (XV-5A: -2.0) when the aileron follows its free tab.

    Returns
    -------
    h, d, c : ndarray (..., 4)
    H_delta [1/s^2], H_deltadot [1/s] : ndarray
        Written for the *aileron* (or rudder) deflection as the state.

    Notes
    -----
    XV-5A report appendix 6.4: rudder, delta_r_ddot + psi_ddot = H_delta
    delta_r + H_deltadot delta_r_dot + H_beta beta + H_betadot beta_dot + H_r r
    + H_rdot r_dot + H_p p + H_pdot p_dot.  Aileron following its tab,
    delta_a = G delta_t: the tab equation delta_t_ddot = K_t C_h_t times G gives
    delta_a_ddot = K_t[(C_h_delta_t + G C_h_delta_a) delta_a + (C_h_deltadot_t +
    G C_h_deltadot_a) k delta_a_dot + G (C_h_beta beta + ...)].
    """
    K, U0 = np.asarray(K, dtype=float), np.asarray(U0, dtype=float)
    G = np.asarray(gearing, dtype=float)
    k = np.asarray(chord, dtype=float) / (2 * U0)
    z = np.zeros_like(K * k * G)
    KG = (K * G)[..., None]
    h = KG * _row(_g(ch, "Ch_beta") / U0 + z, _g(ch, "Ch_p") * k + z, _g(ch, "Ch_r") * k + z, z)
    d = KG * _row(_g(ch, "Ch_betadot") * k / U0 + z, _g(ch, "Ch_pdot") * k + z, _g(ch, "Ch_rdot") * k + z, z)
    if axis == "yaw":
        c = _row(z, z, z + 1.0, z)
    elif axis == "none":
        c = _row(z, z, z, z)
    else:
        raise ValueError(f"axis must be 'yaw' or 'none', got {axis!r}")
    H_delta = K * (_g(ch, "Ch_delta") + G * _g(ch, "Ch_delta_a")) + z
    H_deltadot = K * k * (_g(ch, "Ch_deltadot") + G * _g(ch, "Ch_deltadot_a")) + z
    return h, d, c, H_delta, H_deltadot


def augment(A, B, col, h, d, c, H_delta, H_deltadot, *, inertia, gearing=1.0):
    """Add a free surface's (delta, delta_dot) to x_dot = A x + B u.

    Parameters
    ----------
    A : ndarray (..., n, n)
        Airframe state matrix [SI].
    B : ndarray (..., n, m)
        Control matrix; column ``col`` is the free surface's deflection.
    col : int
        Index of the free surface's column in B (it becomes a state).
    h, d, c : ndarray (..., k)
        Hinge rows on the first ``k <= n`` states (the airframe states);
        remaining states (earlier free surfaces) get zeros.
    H_delta [1/s^2], H_deltadot [1/s] : array_like
    inertia : array_like
        Hinge inertia of the free surface I_s [kg m^2], for the applied
        hinge-moment input.
    gearing : array_like
        d(delta)/d(delta_free) (tab gearing, 1 otherwise): an applied hinge
        moment HM on the free surface gives delta_ddot = G HM / I_s.

    Returns
    -------
    A_aug : ndarray (..., n+2, n+2)
        States (x, delta, delta_dot).
    B_aug : ndarray (..., n+2, m)
        Columns: the other inputs of B in order, then the applied hinge
        moment [N m] on the free surface.

    Notes
    -----
    Exact for airframe equations without delta_dot terms: delta_ddot = (h + e A) x
    + (H_delta + e b) delta + H_deltadot delta_dot + e B' u + G HM/I_s, e = d - c.
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    n = A.shape[-1]
    lead = np.broadcast_shapes(A.shape[:-2], B.shape[:-2], np.shape(h)[:-1], np.shape(H_delta))
    A = np.broadcast_to(A, lead + A.shape[-2:])
    B = np.broadcast_to(B, lead + B.shape[-2:])
    kk = np.shape(h)[-1]

    def pad(v):
        v = np.broadcast_to(np.asarray(v, dtype=float), lead + (kk,))
        out = np.zeros(lead + (n,))
        out[..., :kk] = v
        return out

    h, e = pad(h), pad(np.asarray(d, dtype=float) - np.asarray(c, dtype=float))
    b = B[..., :, col]
    others = [j for j in range(B.shape[-1]) if j != col]
    Bo = B[..., :, others]
    Aa = np.zeros(lead + (n + 2, n + 2))
    Aa[..., :n, :n] = A
    Aa[..., :n, n] = b
    Aa[..., n, n + 1] = 1.0
    Aa[..., n + 1, :n] = h + np.einsum("...i,...ij->...j", e, A)
    Aa[..., n + 1, n] = np.broadcast_to(H_delta, lead) + np.einsum("...i,...i->...", e, b)
    Aa[..., n + 1, n + 1] = np.broadcast_to(H_deltadot, lead)
    Ba = np.zeros(lead + (n + 2, len(others) + 1))
    Ba[..., :n, :len(others)] = Bo
    Ba[..., n + 1, :len(others)] = np.einsum("...i,...ij->...j", e, Bo)
    Ba[..., n + 1, len(others)] = np.broadcast_to(np.asarray(gearing, dtype=float)
                                                  / np.asarray(inertia, dtype=float), lead)
    return Aa, Ba


def participation(vecs):
    """Participation factors |l_ki r_ki|, normalised so each column sums to 1.

    Parameters
    ----------
    vecs : ndarray (n, n)
        Right eigenvectors as columns.

    Returns
    -------
    ndarray (n, n)
        Entry (k, i): share of state k in mode i; invariant to the units
        (diagonal scaling) of the states.

    Notes
    -----
    Perez-Arriaga, Verghese and Schweppe, "Selective modal analysis",
    IEEE Trans. PAS-101 (1982): p_ki = l_ik r_ki with L = R^-1.
    """
    try:
        L = np.linalg.inv(vecs)
    except np.linalg.LinAlgError:   # a defective matrix (repeated roots): the least-squares left vectors
        L = np.linalg.pinv(vecs)
    with np.errstate(all="ignore"):
        P = np.abs(L.T * vecs)
    P = np.where(np.isfinite(P), P, 0.0)
    s = P.sum(axis=0)
    return P / np.where(s > 0, s, 1.0)
