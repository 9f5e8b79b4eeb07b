"""Routh-Hurwitz stability test for real polynomials of any order.

The Routh array of a characteristic polynomial counts its roots in the right
half-plane without computing them: the number of sign changes down the first
column equals the number of roots with positive real part.  For the
longitudinal quartic ``A s^4 + B s^3 + C s^2 + D s + E`` the test reduces to
the named conditions ``A, B, C, D, E > 0`` and Routh's discriminant
``R = D (B C - A D) - B^2 E > 0`` (Gehlot et al. (2019), section 2.2, after Napolitano,
*Aircraft Dynamics: From Modeling to Simulation*, 2012), which also say
*how* the aircraft is unstable.

Two special cases are handled as the textbooks do (Ogata, *Modern Control
Engineering*, and Nise, *Control Systems Engineering*, in their sections on
Routh's stability criterion):

* a zero first element in a row that is not all zero is replaced by a small
  positive ``epsilon`` and the construction continues (the epsilon method);
* a row of zeros (roots placed symmetrically about the origin, e.g. on the
  imaginary axis) is replaced by the coefficients of the derivative of the
  auxiliary polynomial formed from the row above it.

Either case means the polynomial is not asymptotically stable.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from phugoid.errors import DataError

__all__ = [
    "routh_array",
    "routh_hurwitz",
    "RouthResult",
    "QuarticConditions",
]

#: Relative size below which a computed Routh entry is taken as zero.
DEFAULT_RTOL = 1e-9
#: Size of the epsilon substituted for a zero first element, relative to the
#: largest entry of the two rows that produced it.
DEFAULT_EPSILON = 1e-7


def _as_coefficients(coefficients) -> np.ndarray:
    try:
        c = np.asarray(coefficients, dtype=float)
    except (TypeError, ValueError):
        raise DataError("coefficients must be a sequence of real numbers, "
                        "highest power first", key="coefficients") from None
    if c.ndim != 1:
        raise DataError(f"coefficients must be one-dimensional, got shape {c.shape}",
                        key="coefficients")
    if c.size < 2:
        raise DataError("coefficients must describe a polynomial of degree >= 1 "
                        f"(at least 2 values), got {c.size}", key="coefficients")
    if not np.all(np.isfinite(c)):
        raise DataError("coefficients must all be finite", key="coefficients")
    if c[0] == 0.0:
        raise DataError("leading coefficient is zero; pass the polynomial without "
                        "leading zeros (highest power first)", key="coefficients")
    return c


@dataclass(frozen=True)
class _Construction:
    array: np.ndarray
    epsilon_rows: tuple[int, ...]     # row indices where epsilon was substituted
    zero_rows: tuple[int, ...]        # row indices replaced by d/ds of the auxiliary polynomial


def _construct(c: np.ndarray, *, rtol: float, epsilon: float) -> _Construction:
    """Build the Routh array of ``c`` (highest power first)."""
    n = c.size - 1                      # degree
    width = n // 2 + 1
    arr = np.zeros((n + 1, width))
    arr[0, : len(c[0::2])] = c[0::2]
    arr[1, : len(c[1::2])] = c[1::2]
    # Scale of every entry: the magnitude of the terms that formed it, so that
    # cancellation to round-off can be told from a genuine small value.
    scale = np.abs(arr)
    eps_rows: list[int] = []
    zero_rows: list[int] = []

    for k in range(1, n + 1):
        if k >= 2:
            up, up2 = arr[k - 1], arr[k - 2]
            piv = up[0]
            t1 = piv * up2[1:]
            t2 = up2[0] * up[1:]
            arr[k, :-1] = (t1 - t2) / piv
            scale[k, :-1] = (np.abs(t1) + np.abs(t2)) / abs(piv)
            # Entries that cancelled to round-off are exact zeros.
            arr[k, np.abs(arr[k]) <= rtol * scale[k]] = 0.0
        if not np.any(arr[k]):
            # Row of zeros: roots symmetric about the origin. Replace it by the
            # derivative of the auxiliary polynomial of the row above, whose
            # powers are m, m-2, ... with m = n - (k - 1).
            m = n - (k - 1)
            powers = m - 2 * np.arange(width)
            deriv = arr[k - 1] * np.where(powers > 0, powers, 0)
            if not np.any(deriv):
                raise DataError("degenerate polynomial: the Routh array has two "
                                "consecutive zero rows", key="coefficients")
            arr[k] = deriv
            scale[k] = np.abs(deriv)
            zero_rows.append(k)
        if arr[k, 0] == 0.0:
            # Zero first element in a non-zero row: epsilon method.
            big = max(scale[k].max(), scale[k - 1].max())
            arr[k, 0] = epsilon * big
            scale[k, 0] = arr[k, 0]
            eps_rows.append(k)
    arr += 0.0                          # no negative zeros in the output
    return _Construction(arr, tuple(eps_rows), tuple(zero_rows))


def _finite_construction(c, *, rtol, epsilon):
    """The Routh array of ``c`` and, for a quartic, its named conditions; a DataError when either
    overflows (coefficients spanning too many orders of magnitude)."""
    with np.errstate(all="ignore"):
        built = _construct(c, rtol=rtol, epsilon=epsilon)
        quartic = QuarticConditions.from_coefficients(c) if c.size == 5 else None
    if not np.all(np.isfinite(built.array)) or (quartic is not None and not np.isfinite(quartic.R)):
        raise DataError("the Routh array overflows: the coefficients span too many orders of magnitude "
                        f"(largest {np.max(np.abs(c)):.3g}, smallest nonzero "
                        f"{np.min(np.abs(c[c != 0])):.3g})", key="coefficients")
    return built, quartic


def routh_array(coefficients, *, rtol: float = DEFAULT_RTOL,
                epsilon: float = DEFAULT_EPSILON) -> tuple[np.ndarray, np.ndarray]:
    """Routh array and its first column for a real polynomial.

    Parameters
    ----------
    coefficients : array_like of float
        Polynomial coefficients, highest power first, ``[a0, a1, ..., an]`` for
        ``a0 s^n + a1 s^(n-1) + ... + an`` [units of the polynomial; the test
        is scale-free]. Degree ``n >= 1``; ``a0 != 0``.
    rtol : float, optional
        Relative tolerance below which a computed entry counts as zero,
        relative to the size of the products that formed it [-].
    epsilon : float, optional
        Size of the positive number substituted for a zero first element,
        relative to the largest entry of the rows involved [-].

    Returns
    -------
    array : numpy.ndarray, shape (n + 1, n // 2 + 1)
        The Routh array, row ``k`` belonging to ``s^(n-k)``; rows are padded
        with zeros on the right. A zero first element appears as the
        substituted epsilon; a zero row appears as the derivative of its
        auxiliary polynomial.
    first_column : numpy.ndarray, shape (n + 1,)
        ``array[:, 0]``.

    Raises
    ------
    phugoid.errors.DataError
        If the coefficients are not finite, not one-dimensional, fewer than
        two, or start with zero.

    Notes
    -----
    Row ``k >= 2``: ``r_k[j] = (r_{k-1}[0] r_{k-2}[j+1] - r_{k-2}[0] r_{k-1}[j+1]) / r_{k-1}[0]``
    (Routh's tabulation, e.g. Ogata, *Modern Control Engineering*). Special
    cases: epsilon method for a zero first element; for a zero row, the
    auxiliary polynomial ``P(s)`` built from the row above with powers
    ``m, m-2, ...`` is differentiated and its coefficients replace the row
    (Ogata; Nise, *Control Systems Engineering*).

    Examples
    --------
    >>> arr, col = routh_array([1.0, 2.0, 3.0, 4.0, 5.0])
    >>> col.tolist()
    [1.0, 2.0, 1.0, -6.0, 5.0]
    """
    c = _as_coefficients(coefficients)
    built, _ = _finite_construction(c, rtol=rtol, epsilon=epsilon)
    arr = built.array
    arr.flags.writeable = False
    return arr, arr[:, 0]


def _sign_changes(column: np.ndarray) -> int:
    signs = np.sign(column[column != 0.0])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


@dataclass(frozen=True)
class QuarticConditions:
    """The named Routh-Hurwitz conditions of a quartic ``A s^4 + ... + E``.

    Coefficients are sign-normalised so that ``A > 0`` (multiplying the
    polynomial by -1 does not move its roots).

    Attributes
    ----------
    A, B, C, D, E : float
        Coefficients of ``s^4 ... s^0`` [units of the polynomial].
    BC_minus_AD : float
        ``B C - A D``, the numerator of the ``s^2`` row's first element.
    R : float
        Routh's discriminant ``D (B C - A D) - B^2 E``.
    """

    A: float
    B: float
    C: float
    D: float
    E: float
    BC_minus_AD: float
    R: float

    @property
    def satisfied(self) -> bool:
        """True when ``A, B, C, D, E > 0`` and ``R > 0`` (stable quartic)."""
        return (min(self.A, self.B, self.C, self.D, self.E) > 0.0) and self.R > 0.0

    def to_dict(self) -> dict:
        return {"A": self.A, "B": self.B, "C": self.C, "D": self.D, "E": self.E,
                "BC_minus_AD": self.BC_minus_AD, "R": self.R,
                "satisfied": self.satisfied}

    @classmethod
    def from_coefficients(cls, coefficients) -> "QuarticConditions":
        c = _as_coefficients(coefficients)
        if c.size != 5:
            raise DataError(f"a quartic needs 5 coefficients, got {c.size}",
                            key="coefficients")
        c = c * np.sign(c[0])
        A, B, C, D, E = (float(x) for x in c)
        bc_ad = B * C - A * D
        return cls(A, B, C, D, E, bc_ad, D * bc_ad - B * B * E)


@dataclass(frozen=True)
class RouthResult:
    """Outcome of the Routh-Hurwitz test.

    Attributes
    ----------
    coefficients : numpy.ndarray
        The polynomial tested, highest power first.
    array : numpy.ndarray
        The Routh array (see :func:`routh_array`).
    first_column : numpy.ndarray
        Its first column.
    sign_changes : int
        Sign changes down the first column = number of roots with positive
        real part.
    stable : bool
        True when every root has a negative real part (no sign change and no
        zero in the first column before substitution).
    diagnosis : str
        The verdict in words.
    quartic : QuarticConditions or None
        The named conditions when the polynomial is a quartic.
    epsilon_rows, zero_rows : tuple of int
        Rows where the epsilon method or the auxiliary-polynomial rule was
        applied (row ``k`` is ``s^(n-k)``).
    """

    coefficients: np.ndarray
    array: np.ndarray
    first_column: np.ndarray
    sign_changes: int
    stable: bool
    diagnosis: str
    quartic: QuarticConditions | None = None
    epsilon_rows: tuple[int, ...] = field(default=())
    zero_rows: tuple[int, ...] = field(default=())

    @property
    def degree(self) -> int:
        return int(self.coefficients.size - 1)

    def to_dict(self) -> dict:
        """Plain JSON-ready dict: coefficients, first_column, sign_changes, stable, diagnosis."""
        return {
            "coefficients": [float(x) for x in self.coefficients],
            "first_column": [float(x) for x in self.first_column],
            "sign_changes": int(self.sign_changes),
            "stable": bool(self.stable),
            "diagnosis": self.diagnosis,
        }

    def __repr__(self) -> str:
        return (f"RouthResult(degree={self.degree}, sign_changes={self.sign_changes}, "
                f"stable={self.stable}, diagnosis={self.diagnosis!r})")


def _plural(k: int, word: str) -> str:
    return f"{k} {word}" + ("" if k == 1 else "s")


def _diagnose(c: np.ndarray, changes: int, built: _Construction,
              quartic: QuarticConditions | None) -> str:
    n = c.size - 1
    special = bool(built.zero_rows or built.epsilon_rows)
    if changes == 0 and not special:
        what = "the root has a" if n == 1 else f"all {n} roots have"
        return (f"stable: {what} negative real part"
                f"{'' if n == 1 else 's'} (no sign change in the first column)")

    # Roots only refine the wording (complex pair or real root, roots on the
    # axis); the count and the verdict come from the array.
    roots = np.roots(c)
    big = max(1.0, float(np.max(np.abs(roots)))) if roots.size else 1.0
    tol = 1e-6 * big
    rhp = roots[roots.real > tol]
    n_rhp_complex = int(np.count_nonzero(np.abs(rhp.imag) > tol))
    n_rhp_real = rhp.size - n_rhp_complex
    n_axis = int(np.count_nonzero(np.abs(roots.real) <= tol)) if special else 0
    n_origin = int(np.count_nonzero(np.abs(roots) <= tol)) if special else 0

    def axis_words() -> str:
        parts = []
        if n_axis - n_origin > 0:
            parts.append(_plural((n_axis - n_origin) // 2, "pair") +
                         " of roots on the imaginary axis (neutral oscillation)")
        if n_origin:
            parts.append(_plural(n_origin, "root") + " at s = 0")
        return " and ".join(parts) if parts else "roots on the imaginary axis"

    head = ""
    if quartic is not None:
        q = quartic
        failed = [name for name, v in
                  (("A", q.A), ("B", q.B), ("C", q.C), ("D", q.D), ("E", q.E),
                   ("BC - AD", q.BC_minus_AD), ("R", q.R)) if not v > 0.0]
        others = [f for f in failed if f not in ("E", "R")]
        also = f" (also {', '.join(others)} <= 0)" if others else ""
        if q.E < 0.0:
            return (f"unstable, static divergence: E = {q.E:.6g} < 0, so an odd number "
                    f"of real roots lie in the right half-plane "
                    f"({_plural(changes, 'root')} with positive real part in all); "
                    "an aperiodic divergence, usually from negative static stability"
                    + also)
        if q.E > 0.0 and q.R < 0.0 and changes == 2:
            kind = ("a complex pair: oscillatory divergence, usually the phugoid"
                    if n_rhp_complex >= 2 else
                    "two real roots: two aperiodic divergences")
            return (f"unstable, R = D(BC - AD) - B^2 E = {q.R:.6g} < 0 with E > 0: "
                    f"two roots in the right half-plane, {kind}" + also)
        if changes == 0 and special:
            if q.E == 0.0 or n in built.zero_rows:
                return ("marginal: E = 0, a root at s = 0 (neutral static stability); "
                        "not asymptotically stable" + also)
            if min(q.A, q.B, q.C, q.D, q.E, q.BC_minus_AD) > 0.0:
                return ("marginal: R = D(BC - AD) - B^2 E = 0 with E > 0, a pair of "
                        "roots on the imaginary axis (neutral oscillation); "
                        "not asymptotically stable")
        if failed:
            head = f"quartic conditions not met ({', '.join(failed)} <= 0); "

    if changes == 0:
        return (head + f"marginal: {axis_words()}, none with positive real part; "
                "not asymptotically stable")
    detail = []
    if n_rhp_complex:
        detail.append(_plural(n_rhp_complex // 2, "complex pair") + " (oscillatory divergence)")
    if n_rhp_real:
        detail.append(_plural(n_rhp_real, "real root") + " (aperiodic divergence)")
    tail = f": {' and '.join(detail)}" if detail else ""
    extra = f"; also {axis_words()}" if n_axis else ""
    return (head + f"unstable: {_plural(changes, 'root')} with positive real part"
            + tail + extra)


def routh_hurwitz(coefficients, *, rtol: float = DEFAULT_RTOL,
                  epsilon: float = DEFAULT_EPSILON) -> RouthResult:
    """Routh-Hurwitz stability test of a real polynomial.

    Parameters
    ----------
    coefficients : array_like of float
        Characteristic-polynomial coefficients, highest power first
        [units of the polynomial; the verdict is scale-free].
    rtol : float, optional
        Relative zero tolerance for computed entries [-] (see :func:`routh_array`).
    epsilon : float, optional
        Relative size of the epsilon substituted for a zero first element [-].

    Returns
    -------
    RouthResult
        Array, first column, sign changes (= roots with positive real part),
        the stability verdict and a diagnosis in words; for a quartic, also
        the named conditions in :attr:`RouthResult.quartic`.

    Raises
    ------
    phugoid.errors.DataError
        For invalid coefficients (see :func:`routh_array`).

    Notes
    -----
    For the longitudinal quartic ``A s^4 + B s^3 + C s^2 + D s + E`` with
    ``A > 0`` the first column is ``A, B, (BC - AD)/B, R/(BC - AD), E`` with
    ``R = D (B C - A D) - B^2 E``; stability needs ``A..E > 0`` and
    ``R > 0`` (Gehlot et al. (2019) section 2.2, after Napolitano, *Aircraft Dynamics*,
    2012). ``R < 0`` with ``E > 0`` gives two roots in the right
    half-plane, normally an unstable complex pair (oscillatory divergence,
    usually the phugoid); ``E < 0`` gives an odd number of positive real roots
    (static divergence). ``R = 0`` or ``E = 0`` are the marginal boundaries
    (neutral oscillation, neutral static stability). The wording "complex
    pair" or "real root" in the diagnosis is refined with ``numpy.roots``;
    the counts and the verdict come from the array alone.

    Examples
    --------
    >>> routh_hurwitz([1.0, 3.0, 3.0, 1.0]).stable
    True
    >>> routh_hurwitz([1.0, 1.0, 2.0, 2.0, 3.0]).sign_changes
    2
    """
    c = _as_coefficients(coefficients)
    built, quartic = _finite_construction(c, rtol=rtol, epsilon=epsilon)
    arr = built.array
    arr.flags.writeable = False
    col = arr[:, 0]
    changes = _sign_changes(col)
    stable = changes == 0 and not built.zero_rows and not built.epsilon_rows
    diagnosis = _diagnose(c, changes, built, quartic)
    c_ro = c.copy()
    c_ro.flags.writeable = False
    return RouthResult(coefficients=c_ro, array=arr, first_column=col,
                       sign_changes=changes, stable=stable, diagnosis=diagnosis,
                       quartic=quartic, epsilon_rows=built.epsilon_rows,
                       zero_rows=built.zero_rows)
