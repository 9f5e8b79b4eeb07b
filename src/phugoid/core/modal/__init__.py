"""Batched modal analysis of 4x4 state matrices: eigenvalues and mode names for N conditions.

Plain functions on numpy arrays (one leading index per flight condition), used
by :mod:`phugoid.envelope.sweep` to analyse a whole flight envelope at once.
One concept in several modules:

:mod:`phugoid.core.modal.fused`
    :func:`modes4`: eigenvalues and codes of a stack (LAPACK, the vectorised
    kernels, the scalar path or one compiled loop with numba: see its
    docstring for which runs when); :func:`modes_of`, :func:`modes_one`: the
    vectorised path on matrix entries, and one matrix in Python floats.
:mod:`phugoid.core.modal.poly`, :mod:`phugoid.core.modal.adjugate`
    The vectorised kernels: eigenvalues by the characteristic polynomial and
    Bairstow's iteration with error estimates (LAPACK for what they cannot
    vouch for), eigenvectors from the adjugate of A - lambda I.
:mod:`phugoid.core.modal.expand`
    The characteristic polynomial and the adjugate entries expanded term by
    term for a given pattern of zero entries, compiled once per pattern.
:mod:`phugoid.core.modal.scalar`
    The same algorithms for one matrix in Python floats.
:mod:`phugoid.core.modal.eigenvalues`
    :func:`eigvals4`, :func:`charpoly4`: the eigenvalues of a stack, by LAPACK,
    the vectorised kernels or a compiled Bairstow kernel; the backend
    switches (:data:`POLY_MIN_POINTS`, :data:`POLY_CHUNK`,
    :func:`numba_available`) and the numba helpers other modules share.
:mod:`phugoid.core.modal.naming`
    The mode codes (:data:`CODE_NAMES`, :data:`CODE_NOTES`) and
    :func:`classify_longitudinal`, :func:`classify_lateral`: the naming rules
    of :func:`phugoid.linear.modes.find_modes` as array operations (and
    :func:`~phugoid.core.modal.naming.classify_one` for one matrix).
"""
from phugoid.core.modal.eigenvalues import POLY_CHUNK, POLY_MIN_POINTS, charpoly4, eigvals4, numba_available
from phugoid.core.modal.fused import modes4, modes_of, modes_one
from phugoid.core.modal.naming import (APERIODIC, APERIODIC_BOTH, APERIODIC_DR, APERIODIC_PH, APERIODIC_SP,
                                       CODE_NAMES, CODE_NOTES, DUTCH_ROLL, OSCILLATORY, OSCILLATORY_TOL, PHUGOID,
                                       ROLL, ROLL_SPIRAL, SHORT_PERIOD, SPIRAL, classify_lateral,
                                       classify_longitudinal)

__all__ = ["modes4", "modes_of", "modes_one", "eigvals4", "charpoly4", "classify_longitudinal", "classify_lateral",
           "CODE_NAMES", "CODE_NOTES", "POLY_MIN_POINTS", "POLY_CHUNK", "OSCILLATORY_TOL", "numba_available",
           "SHORT_PERIOD", "PHUGOID", "APERIODIC_PH", "APERIODIC_SP", "APERIODIC_BOTH",
           "OSCILLATORY", "DUTCH_ROLL", "ROLL", "SPIRAL", "ROLL_SPIRAL", "APERIODIC_DR",
           "APERIODIC"]
