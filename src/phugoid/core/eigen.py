"""Mode metrics from eigenvalues, vectorised over any array shape.

Notes
-----
For lambda = sigma + j omega_d (XV-5A report, GE R64FPD151, Tables 3.7-3.13;
docs/equations.md "Mode metrics"): omega_n = |lambda|, zeta = -sigma/omega_n,
P = 2 pi/omega_d, T_1/2 = ln 2/(-sigma) for sigma < 0, T_2 = ln 2/sigma for
sigma > 0, C_1/2 = T_1/2/P (cycles to half amplitude), and for a real root
the time constant tau = -1/lambda.
"""
from __future__ import annotations

import numpy as np

LN2 = float(np.log(2.0))


def natural_frequency(lam):
    """omega_n = |lambda| [rad/s]."""
    return np.abs(lam)


def damping_ratio(lam):
    """zeta = -Re(lambda)/|lambda| (nan at lambda = 0)."""
    lam = np.asarray(lam)
    w = np.abs(lam)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(w > 0, -lam.real / w, np.nan)


def period(lam):
    """Damped period 2 pi/|Im(lambda)| [s]; nan for a real root."""
    wd = np.abs(np.asarray(lam).imag)
    with np.errstate(divide="ignore"):
        return np.where(wd > 0, 2 * np.pi / np.where(wd > 0, wd, 1.0), np.nan)


def time_to_half(lam):
    """T_1/2 = ln 2/(-Re lambda) [s] for a decaying root, nan otherwise."""
    s = np.asarray(lam).real
    with np.errstate(divide="ignore"):
        return np.where(s < 0, LN2 / np.where(s < 0, -s, 1.0), np.nan)


def time_to_double(lam):
    """T_2 = ln 2/Re(lambda) [s] for a growing root, nan otherwise."""
    s = np.asarray(lam).real
    with np.errstate(divide="ignore"):
        return np.where(s > 0, LN2 / np.where(s > 0, s, 1.0), np.nan)


def cycles_to_half(lam):
    """C_1/2 = T_1/2/P [cycles]; nan for real or growing roots."""
    return time_to_half(lam) / period(lam)


def time_constant(lam):
    """tau = -1/lambda [s] for a real root (negative when the root is unstable)."""
    lam = np.asarray(lam)
    with np.errstate(divide="ignore"):
        return np.where((lam.imag == 0) & (lam.real != 0), -1.0 / np.where(lam.real != 0, lam.real, 1.0), np.nan)
