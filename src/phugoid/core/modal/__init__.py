"""Batched modal analysis of 4x4 state matrices: eigenvalues and mode names for N conditions.

Plain functions on numpy arrays (one leading index per flight condition), used
by :mod:`phugoid.envelope.sweep` to analyse a whole flight envelope at once.
One concept in three modules:

:mod:`phugoid.core.modal.eigenvalues`
    :func:`eigvals4`, :func:`charpoly4`: the eigenvalues of a stack, by LAPACK
    or by a compiled Bairstow kernel (Faddeev-LeVerrier characteristic
    polynomial); the numba backend switches (:func:`numba_available`,
    :data:`NUMBA_MIN_POINTS`).
:mod:`phugoid.core.modal.naming`
    The mode codes (:data:`CODE_NAMES`, :data:`CODE_NOTES`) and
    :func:`classify_longitudinal`, :func:`classify_lateral`: the naming rules
    of :func:`phugoid.linear.modes.find_modes` as array operations.
:mod:`phugoid.core.modal.fused`
    :func:`modes4`: eigenvalues and codes in one pass (one compiled loop with
    numba, else the two steps above).
"""
from phugoid.core.modal.eigenvalues import NUMBA_MIN_POINTS, charpoly4, eigvals4, numba_available
from phugoid.core.modal.fused import modes4
from phugoid.core.modal.naming import (APERIODIC, APERIODIC_BOTH, APERIODIC_DR, APERIODIC_PH, APERIODIC_SP,
                                       CODE_NAMES, CODE_NOTES, DUTCH_ROLL, OSCILLATORY, OSCILLATORY_TOL, PHUGOID,
                                       ROLL, ROLL_SPIRAL, SHORT_PERIOD, SPIRAL, classify_lateral,
                                       classify_longitudinal)

__all__ = ["modes4", "eigvals4", "charpoly4", "classify_longitudinal", "classify_lateral",
           "CODE_NAMES", "CODE_NOTES", "NUMBA_MIN_POINTS", "OSCILLATORY_TOL", "numba_available",
           "SHORT_PERIOD", "PHUGOID", "APERIODIC_PH", "APERIODIC_SP", "APERIODIC_BOTH",
           "OSCILLATORY", "DUTCH_ROLL", "ROLL", "SPIRAL", "ROLL_SPIRAL", "APERIODIC_DR",
           "APERIODIC"]
