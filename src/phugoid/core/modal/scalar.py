"""Eigenvalues, eigenvectors and mode codes of one 4x4 matrix in Python floats (a few matrices at a time).

For one or a few matrices the fixed cost of numpy calls (about half a
microsecond each, a few hundred of them in the vectorised kernels) outweighs
the arithmetic, so :func:`phugoid.core.modal.fused.modes4` takes such stacks
matrix by matrix through these functions: the algorithms of
:mod:`phugoid.core.modal.poly` (characteristic polynomial and its rounding
bounds by the same compiled expansion, :mod:`phugoid.core.modal.expand`; the
same start, fixed-point sweeps and Bairstow steps; roots from the two real
quadratic factors and the same acceptance tests) and of
:mod:`phugoid.core.modal.adjugate` (eigenvector from the largest column of
adj(A - lambda I)), transcribed to scalar arithmetic,
then the naming rules of :func:`phugoid.core.modal.naming.classify_one`.
A matrix the polynomial route does not vouch for goes to LAPACK, as in the
vectorised path.  Where both trust the polynomial route the eigenvalues are
bit for bit those of the vectorised kernels (the same real operations in the
same order); the eigenvectors agree to rounding (complex products may round
apart), and the names are the same (``tests/test_speed_sweep.py``).

Notes
-----
Sources as in :mod:`phugoid.core.modal.poly` and
:mod:`phugoid.core.modal.adjugate`.
"""
from __future__ import annotations

import math

from phugoid.core.modal import adjugate as _adj
from phugoid.core.modal import poly as _poly
from phugoid.core.modal.expand import charpoly_function, cofactor_function, pattern_of_floats

__all__ = ["eig_one", "adjugate_vector_one"]

_EPS = _poly._EPS
_GAMMA = _poly._GAMMA
_ACCEPT = _poly.ACCEPT_RTOL
_CONV = _poly._CONVERGED_RTOL
_STEP_RTOL = _poly._STEP_RTOL
_FIRST = _poly._FIRST_STEPS
_FP = _poly._FP_SWEEPS
_MAX = _poly._MAX_STEPS


def _charpoly(a):
    """(a3, a2, a1, a0) and their bounds, as :func:`phugoid.core.modal.poly.charpoly_bound` (bit for bit)."""
    out = charpoly_function(pattern_of_floats(a))(*a)
    return out[:4], out[4:]


def _refine(a3, a2, a1, a0, u, v):
    """:func:`phugoid.core.modal.poly.refine_factor` for one quartic."""
    done = _FIRST
    while done < _MAX:
        k = 1 if done < 8 else 4
        u, v, step = _poly._bairstow_steps(a3, a2, a1, a0, u, v, k)
        done += k
        if step <= _STEP_RTOL * (abs(u) + abs(v)) or not (math.isfinite(u) and math.isfinite(v)):
            break
    return u, v


def _quadratic(P, Q):
    """Roots (x0, y0), (x1, y1) of s^2 + P s + Q and its discriminant, as the vectorised path orders them."""
    disc = P * P - 4.0 * Q
    sq = math.sqrt(abs(disc))
    if disc >= 0.0:
        t = -0.5 * (P + math.copysign(sq, P))
        return t, 0.0, (Q / t if t != 0.0 else 0.0), 0.0, disc
    half = -0.5 * P
    return half, 0.5 * sq, half, -0.5 * sq, disc


def _roots(c, b, u, v):
    """:func:`phugoid.core.modal.poly.factor_roots` for one quartic: the roots, or None if not trusted."""
    a3, a2, a1, a0 = c
    b3, b2, b1, b0 = b
    p = a3 - u
    q = a2 - u * p - v
    fwd = abs(v) <= abs(q)
    if not fwd:
        q = a0 / v
    res2 = 0.0 if fwd else abs(a2 - (v + u * p + q))
    res1 = abs(a1 - (u * q + v * p))
    res0 = abs(a0 - v * q)
    x0, y0, x1, y1, d1 = _quadratic(u, v)
    x2, y2, x3, y3, d2 = _quadratic(p, q)
    dP, dQ = p - u, q - v                      # g(lambda) = +-(dP lambda + dQ) for either factor's roots
    e1, e2 = abs(d1), abs(d2)
    g = []
    for xr, yi in ((x0, y0), (x1, y1), (x2, y2), (x3, y3)):
        gr = dP * xr + dQ
        gi = dP * yi
        g2 = gr * gr
        g2 += gi * gi
        g.append(g2)
    dmin = min(min(g[0], g[1]) * e1, min(g[2], g[3]) * e2)
    s2 = max(x0 * x0 if d1 >= 0.0 else v, x2 * x2 if d2 >= 0.0 else q)
    s = math.sqrt(s2)
    Er = (((4.0 * _EPS * s + _GAMMA * b3) * s + _GAMMA * b2) * s + _GAMMA * b1) * s
    Er += _GAMMA * b0
    Et = (res2 * s + res1) * s
    Et += res0
    dmin *= s2
    if not (Er * Er <= (_ACCEPT * _ACCEPT) * dmin and Et * Et <= (_CONV * _CONV) * dmin):
        return None
    return [complex(x0, y0), complex(x1, y1), complex(x2, y2), complex(x3, y3)]


def eig_one(a):
    """Eigenvalues of one 4x4 matrix by the polynomial route, or None where LAPACK must decide.

    Parameters
    ----------
    a : sequence of 16 float
        The entries, row by row [1/s in consistent units].

    Returns
    -------
    list of 4 complex, or None
        Each factor's pair (positive imaginary part first) or its two real
        roots; ``None`` when, after the first Bairstow steps and after the
        further ones, the error estimate exceeds
        :data:`phugoid.core.modal.poly.ACCEPT_RTOL` of the largest root, or
        the iteration breaks down.
    """
    c, b = _charpoly(a)
    a3, a2, a1, a0 = c
    try:
        u = (a1 * a2 - a0 * a3) / (a2 * a2)
        v = a0 / a2
        for _ in range(_FP):
            p = a3 - u
            q = a2 - v - u * p
            v = a0 / q
            u = (a1 - v * p) / q
        u, v, _ = _poly._bairstow_steps(a3, a2, a1, a0, u, v, _FIRST)
        roots = _roots(c, b, u, v)
        if roots is None:
            u, v = _refine(a3, a2, a1, a0, u, v)
            roots = _roots(c, b, u, v)
    except (ZeroDivisionError, OverflowError, ValueError):
        return None
    return roots


def adjugate_vector_one(a, lam, rows=(0, 1, 2, 3)):
    """A right eigenvector of one matrix for ``lam``: the largest column of adj(A - lambda I).

    As :func:`phugoid.core.modal.adjugate.adjugate_vectors` for one matrix.

    Parameters
    ----------
    a : sequence of 16 float
        The entries, row by row.
    lam : complex
        An eigenvalue [1/s].
    rows : sequence of int
        The components wanted (others 0; see :func:`~phugoid.core.modal.adjugate.adjugate_vectors`).

    Returns
    -------
    list of 4 complex
    """
    fn = cofactor_function(pattern_of_floats(a), _adj._CELLS[tuple(rows)])
    M = list(a)
    for k in (0, 5, 10, 15):
        M[k] = M[k] - lam
    vals = fn(*M)
    k = len(rows)
    best, col = -1.0, 0
    for j in range(4):
        z = complex(vals[k * j])
        norm = z.real * z.real
        norm += z.imag * z.imag
        for z in vals[k * j + 1:k * j + k]:
            z = complex(z)
            norm += z.real * z.real
            norm += z.imag * z.imag
        if norm > best:
            best, col = norm, j
    out = [0j] * 4
    for i, z in zip(rows, vals[k * col:k * col + k]):
        out[i] = complex(z)
    return out
