"""Compiled kernels of :mod:`phugoid.core.lsim`: discretisation, response and checks in one call.

Plain Python source compiled by numba (``cache=True``) on first use through
:func:`phugoid.core.modal.eigenvalues.numba_compile`; this module imports
neither numba nor scipy, so importing it costs nothing.

One call of :func:`zoh_single` (one run) or :func:`zoh_batch` does the whole
zero-order-hold response:

1. the exponential of the augmented matrix ``M = [[A, 0, B], [Ci, 0, Di],
   [0, 0, 0]] dt`` (:func:`phugoid.core.lsim_helpers.expm_taylor`): ``Ad``
   and ``Bd`` of the state augmented with the integrated outputs ``z_dot =
   Ci x + Di u`` (Van Loan's block form, as
   :func:`phugoid.core.lsim.zoh_discretize`);
2. the response ``x[k+1] = Ad x[k] + Bd u[k]`` (:func:`_response`), run by
   run: a run is a stretch of samples over which the input does not change.
   A short run is stepped; over a long one (a step's or doublet's tail) the
   input term is a constant ``w``, ``x[k0+j] = Ad^j x[k0] + q_j`` with
   ``q_j = sum_{i<j} Ad^i w``, and the samples are filled by doubling,
   ``x[k0+F+j] = Ad^F x[k0+j] + q_F`` for ``j < F`` (``Ad^2F = (Ad^F)^2``,
   ``q_2F = Ad^F q_F + q_F``): each block of samples depends only on the
   block before, not sample on sample, so the products vectorise (about
   1.5 ns per sample for four states, against about 5 ns for a step, which
   is bound by the latency of one step's products);
3. the outputs ``y = C x + D u (+ z)``, one pass each;
4. the checks: the time vector's step is uniform, and the response is
   finite.  A non-finite input or state makes every later state non-finite
   (every product is formed, zeros included, and ``0 * inf`` is NaN), so the
   last state and the last input sample tell; the caller then names the input.

The arrays are state-major (``Xs[i, k]``, one row per state), so the blocks
are contiguous.  The state vector, the input sample, ``Ad`` and ``Bd`` are
also carried as tuples whose lengths are part of the compiled signature
(zero tuples of lengths ``n``, ``n * n``, ``m`` and ``n * m``, built into
the entry points of :func:`single_entry`): numba compiles one kernel per
number of states and inputs, and the loops over them unroll.

Notes
-----
Exact for any matrix, defective ones included: the doubling is products of
powers, no eigen-decomposition.  Rounding: the doubling forms each sample
with about ``log2(run length)`` products, the stepping with one per sample;
both are within 1e-13 of each state's largest magnitude of
:func:`scipy.signal.lsim` on the tests' models.  A power ``Ad^F`` that
overflows (a fast divergence over a long run) ends the doubling and the run
is stepped on, so that ``0 * inf`` cannot spoil a finite response.
"""
from __future__ import annotations

import numpy as np

from phugoid.core.lsim_helpers import (BAD_INPUT, BAD_RESPONSE, BAD_STEP, OK, expm_taylor, outputs_into,
                                       status_of, uniform_ok)

__all__ = ["zoh_single", "zoh_batch", "single_entry", "KERNEL_HELPERS", "MAX_TUPLE_STATES", "RUN_MIN",
           "OK", "BAD_STEP", "BAD_INPUT", "BAD_RESPONSE"]

#: Models with more states (with the integrated outputs) use the numpy backend
#: (the unrolled tuple code grows as n^2).
MAX_TUPLE_STATES = 12

#: Runs of constant input longer than this are filled by doubling after this many steps.
RUN_MIN = 32

#: Helpers the kernels call, compiled with them (see ``numba_compile``).
KERNEL_HELPERS = ("expm_taylor", "uniform_ok", "outputs_into", "status_of", "_matvec", "_discrete", "_fill",
                  "_run_end", "_powers", "_double", "_response")


def tuple_setitem(tup, i, value):
    """``tup`` with item ``i`` replaced (pure-Python stand-in for numba's intrinsic)."""
    return tup[:i] + (value,) + tup[i + 1:]


def _matvec(A, x, w):
    """``A x + w`` for a flattened square tuple ``A`` and tuples ``x``, ``w``.

    Two partial sums per row halve the chain of dependent additions.
    """
    n = len(x)
    y = x
    for i in range(n):
        acc0 = w[i]
        acc1 = 0.0
        for j in range(0, n - 1, 2):
            acc0 += A[i * n + j] * x[j]
            acc1 += A[i * n + j + 1] * x[j + 1]
        if n % 2 == 1:
            acc0 += A[i * n + n - 1] * x[n - 1]
        y = tuple_setitem(y, i, acc0 + acc1)
    return y


def _discrete(A, B, spec, cols, discretize, dt, tn, tnn, tm, tnm):
    """(Ad, Bd) of the augmented state ``[x, z]``: ``(Ad, Ad_t, Bd_t)``, an array and tuples.

    ``Ci`` and ``Di`` of the integrated outputs are read from ``spec`` (see :func:`zoh_single`).
    """
    na = len(tn)
    m = len(tm)
    n = A.shape[0]
    m_all = B.shape[1]
    n_int = na - n
    p = int(spec[0])
    oCi = 2 + p * n + p * m_all
    oDi = oCi + n_int * n
    q = na + m
    wk = np.zeros((4, q, q))
    M = wk[0]
    E = wk[1]
    if discretize:
        for i in range(n):
            for j in range(n):
                M[i, j] = A[i, j] * dt
            for c in range(m):
                M[i, na + c] = B[i, cols[c]] * dt
        for r in range(n_int):
            for j in range(n):
                M[n + r, j] = spec[oCi + r * n + j] * dt
            for c in range(m):
                M[n + r, na + c] = spec[oDi + r * m_all + cols[c]] * dt
        expm_taylor(M, E, wk[2:])
    else:
        for i in range(q):
            E[i, i] = 1.0
        for i in range(n):
            for j in range(n):
                E[i, j] = A[i, j]
            for c in range(m):
                E[i, na + c] = B[i, cols[c]]
    Ad_t = tnn
    for i in range(na):
        for j in range(na):
            Ad_t = tuple_setitem(Ad_t, i * na + j, E[i, j])
    Bd_t = tnm
    for i in range(na):
        for c in range(m):
            Bd_t = tuple_setitem(Bd_t, i * m + c, E[i, na + c])
    return E[:na, :na], Ad_t, Bd_t


def _fill(P, q, Xs, src, dst, cnt, tn):
    """``Xs[:, dst + j] = P Xs[:, src + j] + q`` for ``j < cnt`` (``P`` a flattened tuple).

    Unsigned indices (no negative-index wrap-around) let the loop over ``j``
    vectorise; blocks of 256 samples keep the source rows in the L1 cache
    while the ``na`` rows are written.
    """
    na = len(tn)
    for b0 in range(0, cnt, 256):
        c = np.uint64(min(256, cnt - b0))
        s0 = np.uint64(src + b0)
        d0 = np.uint64(dst + b0)
        for i in range(na):
            qi = q[i]
            for j in range(c):
                acc = qi
                for l in range(na):
                    acc += P[i * na + l] * Xs[np.uint64(l), s0 + j]
                Xs[np.uint64(i), d0 + j] = acc


def _run_end(Ut, cols, u, k, N):
    """The first sample after ``k`` whose inputs differ from ``u`` (``N`` when none).

    Blocks of 64 samples are compared at once (a vectorised test), then one by one.
    """
    m = cols.size
    k1 = k + 1
    while k1 + 64 <= N:
        eq = True
        for c in range(m):
            row = cols[c]
            uc = u[c]
            b = np.uint64(k1)
            for j in range(np.uint64(64)):
                eq &= Ut[row, b + j] == uc
        if not eq:
            break
        k1 += 64
    while k1 < N:
        eq = True
        for c in range(m):
            eq &= Ut[cols[c], k1] == u[c]
        if not eq:
            break
        k1 += 1
    return k1


def _response(Ad, Ad_t, Bd_t, cols, Ut, x0, Xs, tn, tnn, tm):
    """Fill ``Xs`` (na, N) with the response from ``x0`` (a tuple) to the inputs ``Ut[cols]``, run by run.

    See the module notes.  Returns the state after the last sample (``Ad x[N-1] + Bd u[N-1]``).
    """
    na = len(tn)
    m = len(tm)
    N = Xs.shape[1]
    Pw = np.empty((0, na, na))              # powers Ad^(2^i), made at the first long run
    usable = -1
    x = x0
    u = tm
    same = 0                                # samples so far with the input of sample k
    k = 0
    while k < N:
        un = tm
        eq = k > 0
        for c in range(m):
            v = Ut[cols[c], k]
            eq &= v == u[c]
            un = tuple_setitem(un, c, v)
        u = un
        same = same + 1 if eq else 1
        w = tn
        for i in range(na):
            acc = 0.0
            for c in range(m):
                acc += Bd_t[i * m + c] * u[c]
            w = tuple_setitem(w, i, acc)
        for i in range(na):
            Xs[i, k] = x[i]
        if same == RUN_MIN:                 # a long run, perhaps: find its end
            k1 = _run_end(Ut, cols, u, k, N)
            if k1 - k >= RUN_MIN:
                if usable < 0:
                    Pw, usable = _powers(Ad, N)
                _double(Pw, usable, Ad_t, x, w, Xs, k, k1, tn, tnn)
                for i in range(na):
                    x = tuple_setitem(x, i, Xs[i, k1 - 1])
                x = _matvec(Ad_t, x, w)
                k = k1
                continue
        x = _matvec(Ad_t, x, w)
        k += 1
    return x


def _powers(Ad, N):
    """``(Pw, usable)``: ``Pw[i] = Ad^(2^i)`` while ``2^i < N``, and the last ``i`` whose power is finite."""
    na = Ad.shape[0]
    levels = 1
    while (1 << levels) < N:
        levels += 1
    Pw = np.empty((levels + 1, na, na))
    for i in range(na):
        for j in range(na):
            Pw[0, i, j] = Ad[i, j]
    usable = 0
    finite = True
    for lv in range(levels):
        for i in range(na):
            for j in range(na):
                s = 0.0
                for l in range(na):
                    s += Pw[lv, i, l] * Pw[lv, l, j]
                Pw[lv + 1, i, j] = s
                finite &= abs(s) < np.inf
        if finite:
            usable = lv + 1
    return Pw, usable


def _double(Pw, usable, Ad_t, x, w, Xs, k0, k1, tn, tnn):
    """Fill ``Xs[:, k0+1:k1]`` from ``Xs[:, k0] = x`` under the constant input term ``w`` (module notes)."""
    na = len(tn)
    zero = True
    for i in range(na):
        zero &= x[i] == 0.0 and w[i] == 0.0
    if zero:                                # at rest, no input: zeros (and no 0 * inf from large powers)
        for i in range(na):
            for k in range(k0 + 1, k1):
                Xs[i, k] = 0.0
        return
    r = k1 - k0
    F = 1                                   # samples filled, Xs[:, k0:k0+F]; P = Ad^F, q = q_F
    lv = 0
    q = w
    while F < r and lv <= usable:
        P = tnn
        for i in range(na):
            for j in range(na):
                P = tuple_setitem(P, i * na + j, Pw[lv, i, j])
        cnt = min(F, r - F)
        _fill(P, q, Xs, k0, k0 + F, cnt, tn)
        F += cnt
        if F < r:
            q = _matvec(P, q, q)            # q_2F = Ad^F q_F + q_F
        lv += 1
    xs = tn
    for k in range(k0 + F, k1):             # only when a power overflowed: step the rest
        for i in range(na):
            xs = tuple_setitem(xs, i, Xs[i, k - 1])
        xs = _matvec(Ad_t, xs, w)
        for i in range(na):
            Xs[i, k] = xs[i]


def zoh_single(A, B, spec, cols, srcs, x0, t, tn, tnn, tm, tnm):
    """One zero-order-hold response from its sources: ``(status, t_out, U, X, Y)``.

    Parameters
    ----------
    A, B : ndarray, shape (n, n), (n, m_all)
        The continuous model.
    spec : ndarray, shape (2 + ...,)
        The outputs, packed: ``[p, n_int, C (p*n), D (p*m_all), Ci (n_int*n),
        Di (n_int*m_all), iof (p)]`` (see :func:`zoh_batch`), row-major.
    cols : ndarray of int64, shape (m,)
        The inputs given (columns of ``B``, increasing), ``m >= 1``.
    srcs : tuple of ndarray, shape (N,), or ndarray, shape (m, N)
        Their samples, one array or row per entry of ``cols``.
    x0 : ndarray, shape (n,), or None
        Initial state (zero when None).
    t : ndarray, shape (N,)
        Sample times [s]; the step ``(t[-1] - t[0]) / (N - 1)`` is checked
        positive and uniform.
    tn, tnn, tm, tnm : tuple of float
        Zero tuples of lengths ``na``, ``na * na``, ``m`` and ``na * m``, with
        ``na = n + n_int`` (the augmented state).

    Returns
    -------
    status : int
        As :func:`zoh_batch` (:data:`BAD_STEP` also for fewer than two times).
    t_out : ndarray, shape (N,)
        A copy of ``t``.
    U : ndarray, shape (N, m_all)
        The inputs (a view of one row per input): ``srcs`` in the columns
        ``cols``, zero elsewhere.
    X, Y : ndarray, shape (N, n), (N, p)
        States and outputs (views of one row per variable).
    """
    na = len(tn)
    m = len(tm)
    N = t.size
    n = A.shape[0]
    m_all = B.shape[1]
    p = int(spec[0])
    t_out = np.empty(N)
    dt = (t[N - 1] - t[0]) / (N - 1) if N >= 2 else 0.0
    step_ok = N >= 2 and dt > 0.0 and dt < np.inf
    if step_ok:                             # copy and check in one pass (as _uniform)
        tol = 1e-9 * max(dt, abs(t[N - 1]))
        t_out[0] = t[0]
        for k in range(1, N):
            tk = t[k]
            t_out[k] = tk
            step_ok &= abs(tk - t[k - 1] - dt) <= tol
    else:
        for k in range(N):
            t_out[k] = t[k]
    Ut = np.empty((m_all, N))
    c = 0
    for row in range(m_all):
        if c < m and cols[c] == row:
            src = srcs[c]
            for k in range(N):
                Ut[row, k] = src[k]
            c += 1
        else:
            for k in range(N):
                Ut[row, k] = 0.0
    Xs = np.empty((na, N))
    Ys = np.empty((p, N))
    status = BAD_STEP
    if step_ok:
        x = tn
        if x0 is not None:
            for i in range(n):
                x = tuple_setitem(x, i, x0[i])
        Ad, Ad_t, Bd_t = _discrete(A, B, spec, cols, True, dt, tn, tnn, tm, tnm)
        _response(Ad, Ad_t, Bd_t, cols, Ut, x, Xs, tn, tnn, tm)
        finite = True
        for i in range(na):
            finite &= abs(Xs[i, N - 1]) < np.inf
        if p:
            finite &= outputs_into(Xs, Ut, cols, spec, n, Ys)
        status = OK if finite else status_of(finite, Ut, cols, N - 1)
    return status, t_out, Ut.T, Xs[:n].T, Ys.T


def single_entry(na: int, m: int):
    """:func:`zoh_single` for ``na`` augmented states and ``m`` inputs, the zero tuples built in.

    Returns ``entry(A, B, spec, cols, src, x0, t)``: ``src`` is the one input
    array (N,) when ``m == 1``, else the inputs stacked (m, N); ``x0`` an
    array (n,).  Every argument is an array, so the call is dispatched on
    numba's fast path (tuples are typed in Python); to be compiled by the
    caller (numba keys its cache on the tuples' values).
    """
    tn = (0.0,) * na
    tnn = (0.0,) * (na * na)
    tm = (0.0,) * m
    tnm = (0.0,) * (na * m)
    if m == 1:
        def entry(A, B, spec, cols, src, x0, t):  # pragma: no cover - compiled by numba
            return zoh_single(A, B, spec, cols, (src,), x0, t, tn, tnn, tm, tnm)
    else:
        def entry(A, B, spec, cols, src, x0, t):  # pragma: no cover - compiled by numba
            return zoh_single(A, B, spec, cols, src, x0, t, tn, tnn, tm, tnm)
    # one name per size: numba names the compiled symbol after the qualified name and a counter that
    # starts afresh in every process, so two sizes compiled first in two processes would share a
    # symbol, and a third process loading both from the on-disk cache would run one size's code with
    # the other's environment (a crash: "NRT_adapt_ndarray_to_python: descr is NULL")
    entry.__name__ = f"entry_na{na}_m{m}"
    entry.__qualname__ = f"single_entry.<locals>.{entry.__name__}"
    return entry


def zoh_batch(A, B, spec, discretize, cols, U, X0, t, dt, tn, tnn, tm, tnm, X, Y):
    """Zero-order-hold responses of a batch; returns a status code.

    Parameters
    ----------
    A, B : ndarray, shape (n, n), (n, m_all)
        The continuous model (``discretize`` true), or ``Ad``, ``Bd``.
    spec : ndarray
        The outputs ``y = C x + D u (+ z)`` and the integrated outputs
        ``z_dot = Ci x + Di u``, ``z(0) = 0``, packed as for :func:`zoh_single`
        (no integrated outputs when not ``discretize``).
    discretize : bool
        Whether to discretise: ``E = expm(M)``, ``M = [[A, 0, B], [Ci, 0, Di],
        [0, 0, 0]] dt`` (over the ``cols`` inputs).
    cols : ndarray of int64, shape (m,)
        The inputs that act (columns of ``U``, ``B``, ``D``, ``Di``); the others are not read.
    U : ndarray, shape (nb, N, m_all)
        Inputs [input units].
    X0 : ndarray, shape (nb, n)
        Initial states.
    t : ndarray, shape (N,) or (0,)
        Sample times [s], checked uniform with step ``dt`` (not checked when empty).
    dt : float
        Step [s].
    tn, tnn, tm, tnm : tuple of float
        Zero tuples of lengths ``na``, ``na * na``, ``m`` and ``na * m``
        (``na = n + n_int``): they fix the sizes at compile time.
    X, Y : ndarray, shape (nb, N, n), (nb, N, p)
        Outputs: states and outputs.

    Returns
    -------
    int
        :data:`OK`, :data:`BAD_STEP`, :data:`BAD_INPUT` (a non-finite input
        on the last sample; earlier ones make the response non-finite) or
        :data:`BAD_RESPONSE`.
    """
    na = len(tn)
    n = A.shape[0]
    nb = U.shape[0]
    N = U.shape[1]
    p = Y.shape[2]
    if not uniform_ok(t, dt):
        return BAD_STEP
    Ad, Ad_t, Bd_t = _discrete(A, B, spec, cols, discretize, dt, tn, tnn, tm, tnm)
    Xs = np.empty((na, N))
    Ys = np.empty((p, N))
    status = OK
    for b in range(nb):
        Ut = U[b].T
        x = tn
        for i in range(n):
            x = tuple_setitem(x, i, X0[b, i])
        _response(Ad, Ad_t, Bd_t, cols, Ut, x, Xs, tn, tnn, tm)
        finite = True
        for i in range(na):
            finite &= abs(Xs[i, N - 1]) < np.inf
        finite &= outputs_into(Xs, Ut, cols, spec, n, Ys)
        status = max(status, status_of(finite, Ut, cols, N - 1))
        for k in range(N):
            for i in range(n):
                X[b, k, i] = Xs[i, k]
            for r in range(p):
                Y[b, k, r] = Ys[r, k]
    return status
