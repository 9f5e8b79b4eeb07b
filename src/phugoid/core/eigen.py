"""Mode metrics from eigenvalues, vectorised over any array shape; and one eigen-solver wrapper.

Every metric takes a numpy array (any shape, vectorised) or a single Python ``complex``/``float``
(a fast path in plain Python arithmetic, for naming the modes of one model; same formulas, same
``nan`` conventions, returns a Python float).

Notes
-----
For lambda = sigma + j omega_d (XV-5A report, GE R64FPD151, Tables 3.7-3.13;
docs/equations.md "Mode metrics"): omega_n = |lambda|, zeta = -sigma/omega_n,
P = 2 pi/omega_d, T_1/2 = ln 2/(-sigma) for sigma < 0, T_2 = ln 2/sigma for
sigma > 0, C_1/2 = T_1/2/P (cycles to half amplitude), and for a real root
the time constant tau = -1/lambda.
"""
from __future__ import annotations

import cmath
import math

import numpy as np

LN2 = math.log(2.0)
NAN = float("nan")
TWO_PI = 2 * math.pi

try:  # numpy's own gufunc behind np.linalg.eig (private API: see eig below)
    from numpy.linalg import _umath_linalg as _UMATH_LINALG

    _GUFUNC_EIG = _UMATH_LINALG.eig
except (ImportError, AttributeError):  # pragma: no cover - depends on the numpy version
    _GUFUNC_EIG = None


def _scalar(lam) -> bool:
    t = type(lam)
    return t is complex or t is float or t is int


def eig(A):
    """Eigenvalues and right eigenvectors of a real square matrix, as complex arrays.

    Parameters
    ----------
    A : ndarray (n, n), float64, finite

    Returns
    -------
    w : ndarray (n,) complex
        Eigenvalues [1/s for a state matrix].
    v : ndarray (n, n) complex
        Right eigenvectors (columns), unit 2-norm: LAPACK ``dgeev``'s, as :func:`numpy.linalg.eig`.

    Notes
    -----
    Calls the gufunc that :func:`numpy.linalg.eig` wraps (``numpy.linalg._umath_linalg.eig``,
    signature ``d->DD``: LAPACK ``dgeev``) without the wrapper's checks and error-state
    context (about 7 us instead of 23 us for a 4x4).  The results are the same numbers; the
    wrapper is used instead whenever the gufunc is missing, raises, or returns a non-finite
    result (LAPACK's non-convergence, which numpy may also report first as a RuntimeWarning), so
    that its ``LinAlgError`` is what the caller sees.  Unlike :func:`numpy.linalg.eig`, real
    eigenvalues stay complex.  ``tests/test_speed_single.py`` checks both routes against
    :func:`numpy.linalg.eig`.
    """
    return eig_lists(A)[2:]


def eig_lists(A):
    """:func:`eig` with the results also as Python lists: ``(vals, vecs, w, v)``.

    ``vals[i]`` (complex) is an eigenvalue, ``vecs[i]`` (list of complex) its right eigenvector
    (column ``i`` of ``v``); ``w`` and ``v`` are the arrays of :func:`eig`.
    """
    if _GUFUNC_EIG is not None:
        try:
            w, v = _GUFUNC_EIG(A, signature="d->DD")
        except Exception:  # noqa: BLE001 - any failure: numpy's public function decides
            pass
        else:
            vals = w.tolist()
            if cmath.isfinite(sum(vals)):  # LAPACK's non-convergence leaves NaN
                return vals, v.T.tolist(), w, v
    w, v = np.linalg.eig(np.asarray(A, dtype=float))
    w, v = w.astype(complex), v.astype(complex)
    return w.tolist(), v.T.tolist(), w, v


def scalar_metrics(lam: complex):
    """(omega_n, zeta, P, T_1/2, T_2, C_1/2, tau) of one eigenvalue, as Python floats.

    The formulas of the functions below (each ``nan`` where they give ``nan``), in one call for
    naming the modes of one model; ``tests/test_speed_single.py`` checks them against the array
    versions.

    Parameters
    ----------
    lam : complex
        Eigenvalue [1/s].

    Returns
    -------
    tuple of float
        omega_n [rad/s], zeta [-], P [s], T_1/2 [s], T_2 [s], C_1/2 [cycles], tau [s].
    """
    s, wd = lam.real, abs(lam.imag)
    w = abs(lam)
    period_ = TWO_PI / wd if wd > 0 else NAN
    t_half = LN2 / -s if s < 0 else NAN
    return (w, -s / w if w > 0 else NAN, period_, t_half, LN2 / s if s > 0 else NAN, t_half / period_,
            -1.0 / s if (lam.imag == 0 and s != 0) else NAN)


def natural_frequency(lam):
    """omega_n = |lambda| [rad/s]."""
    if _scalar(lam):
        return float(abs(lam))
    return np.abs(lam)


def damping_ratio(lam):
    """zeta = -Re(lambda)/|lambda| (nan at lambda = 0)."""
    if _scalar(lam):
        w = abs(lam)
        return -lam.real / w if w > 0 else NAN
    lam = np.asarray(lam)
    w = np.abs(lam)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(w > 0, -lam.real / w, np.nan)


def period(lam):
    """Damped period 2 pi/|Im(lambda)| [s]; nan for a real root."""
    if _scalar(lam):
        wd = abs(lam.imag)
        return TWO_PI / wd if wd > 0 else NAN
    wd = np.abs(np.asarray(lam).imag)
    with np.errstate(divide="ignore"):
        return np.where(wd > 0, 2 * np.pi / np.where(wd > 0, wd, 1.0), np.nan)


def time_to_half(lam):
    """T_1/2 = ln 2/(-Re lambda) [s] for a decaying root, nan otherwise."""
    if _scalar(lam):
        s = float(lam.real)
        return LN2 / -s if s < 0 else NAN
    s = np.asarray(lam).real
    with np.errstate(divide="ignore"):
        return np.where(s < 0, LN2 / np.where(s < 0, -s, 1.0), np.nan)


def time_to_double(lam):
    """T_2 = ln 2/Re(lambda) [s] for a growing root, nan otherwise."""
    if _scalar(lam):
        s = float(lam.real)
        return LN2 / s if s > 0 else NAN
    s = np.asarray(lam).real
    with np.errstate(divide="ignore"):
        return np.where(s > 0, LN2 / np.where(s > 0, s, 1.0), np.nan)


def cycles_to_half(lam):
    """C_1/2 = T_1/2/P [cycles]; nan for real or growing roots."""
    return time_to_half(lam) / period(lam)


def time_constant(lam):
    """tau = -1/lambda [s] for a real root (negative when the root is unstable)."""
    if _scalar(lam):
        s = float(lam.real)
        return -1.0 / s if (lam.imag == 0 and s != 0) else NAN
    lam = np.asarray(lam)
    with np.errstate(divide="ignore"):
        return np.where((lam.imag == 0) & (lam.real != 0), -1.0 / np.where(lam.real != 0, lam.real, 1.0), np.nan)
