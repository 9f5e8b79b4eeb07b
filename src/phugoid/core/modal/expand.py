"""Characteristic polynomial and adjugate of 4x4 matrices by term expansion, specialised to a zero pattern.

Plain functions: the coefficients of det(sI - A) are sums of signed
products of entries (the principal minors, 64 terms in all), and each entry
of adj(A - lambda I) is a 3x3 minor (6 terms).  State matrices have many
entries that are zero in every flight condition (a longitudinal matrix has 6
zeros and a 1, which leave 15 of the 64 terms), so for a given *pattern*
(which entries are 0, +1, -1 or anything else) the surviving terms are
written out once as Python source and compiled (:func:`charpoly_function`,
:func:`cofactor_function`; a few patterns per aircraft, kept in a small
table).  The compiled functions use only ``+ - *`` and ``abs``, so they run
on floats (one matrix: :mod:`phugoid.core.modal.scalar`) and on numpy arrays
(the entry rows of a stack: :mod:`phugoid.core.modal.poly`) alike, with the
same operations in the same order, hence bit-identical results.

Notes
-----
E_k(A), the sum of the k x k principal minors, is the coefficient of
s^(4-k) of det(sI - A) times (-1)^k (Horn & Johnson, *Matrix Analysis*, 2nd
ed., sec. 1.2); each minor is the Leibniz sum over permutations.  The bound
returned beside each coefficient is the sum of the absolute values of its
terms: the rounding error of the sum is below a few machine epsilons times
it (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., sec.
4.2).
"""
from __future__ import annotations

import itertools

__all__ = ["pattern_of", "pattern_of_floats", "charpoly_function", "cofactor_function", "ZERO", "ONE", "MINUS_ONE", "ANY"]

ZERO, ONE, MINUS_ONE, ANY = 0, 1, 2, 3
_NAMES = [f"a{i}{j}" for i in range(4) for j in range(4)]
_MAX_TABLE = 64
_CHARPOLY: dict = {}
_COFACTOR: dict = {}


_CODE = {0.0: ZERO, 1.0: ONE, -1.0: MINUS_ONE}          # -0.0 == 0.0 and hashes alike
_ANY16 = (ANY,) * 16


def pattern_of(values) -> tuple:
    """The pattern of 16 entries: None counts as 0, a float by its value, an array as ANY."""
    return tuple(ZERO if x is None else _CODE.get(x, ANY) if x.__class__ is float else ANY for x in values)


def pattern_of_floats(values) -> tuple:
    """:func:`pattern_of` of 16 Python floats (one matrix)."""
    return tuple(map(_CODE.get, values, _ANY16))


def _sign(perm) -> int:
    s = 1
    for i in range(len(perm)):
        for j in range(i + 1, len(perm)):
            if perm[i] > perm[j]:
                s = -s
    return s


def _terms(rows, cols, pattern):
    """Surviving (sign, factor names) of the Leibniz expansion of the minor rows x cols."""
    out = []
    for perm in itertools.permutations(range(len(cols))):
        sign = _sign(perm)
        names = []
        for r, k in zip(rows, perm):
            e = 4 * r + cols[k]
            code = pattern[e]
            if code == ZERO:
                break
            if code == MINUS_ONE:
                sign = -sign
            elif code == ANY:
                names.append(_NAMES[e])
        else:
            out.append((sign, names))
    return out


def _sum_code(var, terms, bound):
    """Source lines setting ``var`` (and ``bound``) to the signed sum of the terms (0.0 if none)."""
    lines = []
    if not terms:
        lines.append(f"    {var} = 0.0")
        if bound:
            lines.append(f"    {bound} = 0.0")
        return lines
    for k, (sign, names) in enumerate(terms):
        prod = " * ".join(names) if names else "1.0"
        if k == 0:
            lines.append(f"    {var} = {prod}" if sign > 0 else f"    {var} = -({prod})")
        else:
            lines.append(f"    t = {prod}")
            lines.append(f"    {var} = {var} {'+' if sign > 0 else '-'} t")
        if bound:
            src = "abs(t)" if k else f"abs({var})"
            lines.append(f"    {bound} = {src}" if k == 0 else f"    {bound} = {bound} + {src}")
    return lines


def _compile(name, lines):
    ns: dict = {}
    exec(compile("\n".join(lines), f"<phugoid.core.modal.expand:{name}>", "exec"), ns)  # noqa: S102
    return ns[name]


def _remember(table, key, fn):
    if len(table) >= _MAX_TABLE:
        table.pop(next(iter(table)))
    table[key] = fn
    return fn


def charpoly_function(pattern):
    """``f(a00, a01, ..., a33) -> (a3, a2, a1, a0, b3, b2, b1, b0)`` for matrices of this pattern.

    Parameters
    ----------
    pattern : tuple of 16 int
        :data:`ZERO`, :data:`ONE`, :data:`MINUS_ONE` or :data:`ANY` per entry
        (row by row); entries marked ZERO or +-1 must be exactly that.

    Returns
    -------
    callable
        Arguments: the 16 entries (floats or arrays); results: the
        coefficients of det(sI - A) = s^4 + a3 s^3 + a2 s^2 + a1 s + a0 and
        the sums of the absolute values of their terms (floats where no
        array enters).
    """
    fn = _CHARPOLY.get(pattern)
    if fn is not None:
        return fn
    lines = [f"def charpoly({', '.join(_NAMES)}):"]
    out = []
    for k in (1, 2, 3, 4):
        terms = []
        for S in itertools.combinations(range(4), k):
            terms += _terms(S, S, pattern)
        # det(sI - A) = sum_k (-1)^k E_k s^(4-k)
        if k % 2:
            terms = [(-s, n) for s, n in terms]
        lines += _sum_code(f"c{k}", terms, f"b{k}")
        out.append(k)
    lines.append("    return c1, c2, c3, c4, b1, b2, b3, b4")
    return _remember(_CHARPOLY, pattern, _compile("charpoly", lines))


def cofactor_function(pattern, cells):
    """``g(m00, ..., m33) -> entries of adj(M)`` at ``cells`` for matrices M = A - lambda I of this pattern.

    Parameters
    ----------
    pattern : tuple of 16 int
        The pattern of A off the diagonal (diagonal entries are taken as
        :data:`ANY`: lambda varies).
    cells : tuple of (i, j) tuples
        Entries of the adjugate wanted: adj[i, j] = (-1)^(i + j) times the
        minor of M without row j and column i.

    Returns
    -------
    callable
        Arguments: the 16 entries of M; result: a tuple, one value per cell
        (0.0 where no term survives).
    """
    key = (pattern, cells)
    fn = _COFACTOR.get(key)
    if fn is not None:
        return fn
    pattern = tuple(ANY if e % 5 == 0 else c for e, c in enumerate(pattern))
    lines = [f"def cofactors({', '.join(_NAMES)}):"]
    names = []
    for n, (i, j) in enumerate(cells):
        rows = tuple(r for r in range(4) if r != j)
        cols = tuple(c for c in range(4) if c != i)
        terms = _terms(rows, cols, pattern)
        if (i + j) % 2:
            terms = [(-s, t) for s, t in terms]
        lines += _sum_code(f"z{n}", terms, None)
        names.append(f"z{n}")
    lines.append(f"    return ({', '.join(names)},)")
    return _remember(_COFACTOR, key, _compile("cofactors", lines))
