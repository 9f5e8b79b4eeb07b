"""First-order variance-based sensitivity (Sobol) indices from a given Monte Carlo sample.

:func:`first_order_indices` estimates S1_i = Var(E[Y | X_i]) / Var(Y) for
every parameter X_i from one sample (X, Y), without the extra model runs of
Saltelli's scheme: the samples are put into M equal-count classes of each
X_i (by rank), and the variance of the class means of Y is the estimate of
Var(E[Y | X_i]) (the "given data" estimator of Plischke, Borgonovo & Smith,
*Global sensitivity measures from given data*, European Journal of
Operational Research 226 (2013) 536-550, sec. 3).

Bias correction
---------------
The between-class mean square of a one-way analysis of variance exceeds the
variance of the class means by the within-class variance over the class size
(the expected mean squares: E[MSB] = sigma_w^2 + (N/M) Var(E[Y|class])), so
the between-class variance SSB/N is corrected by (M - 1)/N times the
within-class mean square SSW/(N - M):

    S1_i = (SSB/N - (M - 1)/N SSW/(N - M)) / (SST/N),

which removes the upward bias of about (M - 1)/N that the raw estimate has
for a parameter with no effect.  M = round(sqrt(N)), 4 to 128.

Confidence intervals by batch means (:func:`first_order_indices`): no
resampling, so they cost about one more estimate and are reproducible.

For small input spreads the indices of a linear response are
(dY/dX_i sigma_i)^2 / Var(Y); :func:`linearised_variance` gives that
first-order (delta-method) variance from gradients, the check of
``tests/test_uncertainty.py``.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["first_order_indices", "linearised_variance", "class_count"]


def class_count(n: int) -> int:
    """Classes per parameter for ``n`` samples: round(sqrt(n)), at least 4 and at most 128."""
    return int(min(128, max(4, round(math.sqrt(max(n, 1))))))


def _s1(labels, y, M):
    """Bias-corrected S1 of every row of ``labels`` (P, N) (class of each sample) for response y (N,)."""
    P, N = labels.shape
    flat = (labels + (np.arange(P) * M)[:, None]).ravel()
    yy = np.broadcast_to(y, (P, N)).ravel()
    cnt = np.bincount(flat, minlength=P * M).reshape(P, M)
    s1 = np.bincount(flat, weights=yy, minlength=P * M).reshape(P, M)
    s2 = np.bincount(flat, weights=yy * yy, minlength=P * M).reshape(P, M)
    mean = y.mean()
    sst = float(((y - mean) ** 2).sum())
    if not sst > 0:
        return np.zeros(P)
    with np.errstate(invalid="ignore", divide="ignore"):
        cm = np.where(cnt > 0, s1 / np.where(cnt > 0, cnt, 1), 0.0)
    ssb = (cnt * (cm - mean) ** 2).sum(axis=1)
    ssw = (s2 - cnt * cm * cm).sum(axis=1)
    ssw = np.maximum(ssw, 0.0)
    return (ssb / N - (M - 1) / N * ssw / max(N - M, 1)) / (sst / N)


def _labels(X, M):
    """Class of each sample by rank, M equal-count classes per row of X (P, N)."""
    P, N = X.shape
    ranks = np.empty((P, N), dtype=np.intp)
    np.put_along_axis(ranks, np.argsort(X, axis=1, kind="stable"), np.arange(N)[None, :], axis=1)
    return ranks * M // N


def first_order_indices(X, y, *, classes: int | None = None, batches: int = 10, level: float = 0.95):
    """First-order Sobol indices of each parameter from given data, with batch-means intervals.

    Parameters
    ----------
    X : ndarray (P, N)
        Parameter samples [their units].
    y : ndarray (N,)
        Response; samples where it is not finite are left out.
    classes : int, optional
        Classes per parameter (default :func:`class_count` of the finite samples).
    batches : int
        Disjoint batches of consecutive samples for the interval (below 2: no interval).
    level : float
        Confidence level [-].

    Returns
    -------
    s1, low, high : ndarray (P,)
        The estimate and its interval [-]; nan for all when fewer than 8 finite samples.
    n : int
        Number of samples used.

    Notes
    -----
    The interval is the method of batch means: the samples are independent, so the estimates
    S1_b of B disjoint batches of N/B samples scatter with about sqrt(B) times the standard error
    of the estimate from all N; the interval is S1 +- t_(B-1) sd(S1_b)/sqrt(B) (Student t).  The
    bias correction keeps the batch estimates unbiased to first order, which the method needs.
    """
    from scipy.special import stdtrit

    X = np.asarray(X, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(y)
    N = int(ok.sum())
    P = X.shape[0]
    nan = np.full(P, np.nan)
    if N < 8:
        return nan, nan.copy(), nan.copy(), N
    Xo, yo = X[:, ok], y[ok]
    M = classes or class_count(N)
    s1 = _s1(_labels(Xo, M), yo, M)
    B = int(batches)
    if B < 2 or N // B < 8:
        return s1, nan, nan.copy(), N
    per = N // B
    Mb = classes or class_count(per)
    sb = np.array([_s1(_labels(Xo[:, k * per:(k + 1) * per], Mb), yo[k * per:(k + 1) * per], Mb) for k in range(B)])
    half = float(stdtrit(B - 1, 0.5 + level / 2.0)) * sb.std(axis=0, ddof=1) / np.sqrt(B)
    return s1, s1 - half, s1 + half, N


def linearised_variance(grad, cov):
    """First-order (delta-method) variance g^T C g and each parameter's share (g_i^2 C_ii) / (g^T C g).

    Parameters
    ----------
    grad : ndarray (P,)
        dY/dX_i at the nominal point [unit of Y per unit of X_i].
    cov : ndarray (P, P) or (P,)
        Covariance of the parameters (a vector: their variances, independent).

    Returns
    -------
    var : float
        [unit of Y squared].
    share : ndarray (P,)
        The first-order indices a linear model gives for independent parameters [-].
    """
    g = np.asarray(grad, dtype=float)
    C = np.asarray(cov, dtype=float)
    if C.ndim == 1:
        part = g * g * C
        var = float(part.sum())
    else:
        var = float(g @ C @ g)
        part = g * g * np.diag(C)
    return var, (part / var if var > 0 else np.zeros_like(part))
