"""The compiled 4x4 mode kernel (the extension module ``_cmodes``, source ``_cmodes.c``).

``pip install`` builds ``_cmodes`` when a C compiler is present (an optional extension in
``pyproject.toml``: without a compiler the install goes on and this module reports the kernel
unavailable).  The loop takes each matrix through the algorithm of :mod:`phugoid.core.modal.poly`
written for one matrix: the characteristic polynomial by sums of principal minors and, from the
same expansions on |A|, its rounding bounds; the approximate factorisation, two fixed-point
sweeps and two Bairstow steps; the roots of both quadratic factors and the rounding and
truncation tests of :func:`phugoid.core.modal.poly.factor_roots`; more Bairstow steps
(:func:`~phugoid.core.modal.poly.refine_factor`) for a matrix that fails them; and a matrix that
still fails is flagged for LAPACK.  Then the naming rules of :mod:`phugoid.core.modal.naming`
as integer codes, with the adjugate eigenvectors where a rule needs one (as the numba kernel of
:mod:`phugoid.core.modal.fused` writes them).  It needs no JIT: loading it costs about a
millisecond, not numba's half-second import, so ``backend="auto"`` takes it for any batch.
Its second entry point, ``modes_one`` (:func:`one_matrix_kernel`), names one matrix's modes with
their eigenvectors and metrics for :func:`phugoid.linear.modes.find_modes`.

Set the environment variable ``PHUGOID_NO_COMPILED=1`` to ignore the built kernel (the tests use
it to check the numpy paths).
"""
from __future__ import annotations

import numpy as np

from phugoid.core import extension

_cmodes = extension.load(__package__ + "._cmodes")

__all__ = ["available", "modes_compiled", "one_matrix_kernel"]

_KERNEL = None
_TRIED = False


def _load():
    global _KERNEL, _TRIED
    if not _TRIED:
        _TRIED = True
        if _cmodes is not None and not extension.switched_off():
            _KERNEL = _cmodes.modes4
    return _KERNEL


def one_matrix_kernel():
    """The compiled ``modes_one(A, axis, neutral_tol, oscillatory_tol)`` (the named modes of one 4x4
    state matrix, :func:`phugoid.linear.modes.find_modes`' fast path), or None where the kernel is
    not built or switched off."""
    return None if _load() is None else _cmodes.modes_one


def available() -> bool:
    """Whether the compiled kernel is built and loadable (and not switched off)."""
    return _load() is not None


def modes_compiled(A, V, axis: str):
    """Eigenvalues, mode codes and success flags of N 4x4 matrices by the compiled loop.

    Parameters
    ----------
    A : ndarray, shape (N, 4, 4), float64, C-contiguous
        State matrices [SI].
    V : ndarray, shape (N,), float64, contiguous
        Airspeeds [m/s].
    axis : {"longitudinal", "lateral"}

    Returns
    -------
    lam : ndarray of complex, shape (N, 4)
        Eigenvalues [1/s] where ``ok`` (zeros elsewhere).
    codes : ndarray of int8, shape (N, 4)
    ok : ndarray of bool, shape (N,)
        False where the characteristic polynomial was not finite or Bairstow did not converge:
        the caller takes those matrices to LAPACK.
    """
    kernel = _KERNEL if _KERNEL is not None else _load()
    if kernel is None:
        raise ImportError("the compiled mode kernel (phugoid.core.modal._cmodes) is not built")
    N = A.shape[0]
    lam = np.zeros((N, 4), dtype=complex)
    codes = np.empty((N, 4), dtype=np.int8)
    ok = np.empty(N, dtype=np.bool_)
    kernel(A, V, 0 if axis == "longitudinal" else 1, lam, codes, ok)
    return lam, codes, ok
