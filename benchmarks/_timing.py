"""Timing helpers shared by the benchmark scripts (run as ``python benchmarks/bench_*.py``).

The rules every benchmark follows: both sides call the public API a user calls; imports and
JIT compilation happen before any timed region and are printed on their own line; results are
checked equal to a stated tolerance before timing; both sides are timed with the same statistic
(the median) over the same number of repetitions, interleaved (A B, B A, A B, ...), so a change
of machine load during the run hits both sides alike.
"""
from __future__ import annotations

import os
import statistics
import time


def interleaved(fns, repeats, *, number=1):
    """Median wall time [s] per call of each function, sampled in interleaved rounds.

    Parameters
    ----------
    fns : dict of str to callable
        The contestants (no arguments); each is called once untimed first (warm-up).
    repeats : int
        Samples per contestant (the same for all).
    number : int
        Calls per sample (the same for all); the sample is their mean.

    Returns
    -------
    dict of str to float
        Median seconds per call.
    """
    names = list(fns)
    for k in names:
        fns[k]()
    samples = {k: [] for k in names}
    for r in range(repeats):
        order = names if r % 2 == 0 else names[::-1]
        for k in order:
            fn = fns[k]
            t0 = time.perf_counter()
            for _ in range(number):
                fn()
            samples[k].append((time.perf_counter() - t0) / number)
    return {k: statistics.median(v) for k, v in samples.items()}


def timed_once(fn):
    """(seconds, result) of one call."""
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def machine():
    """One line describing the machine and the timing rules."""
    return (f"machine: {os.cpu_count()} logical cores (load may be shared), "
            f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}; "
            f"statistic: median of interleaved repetitions, the same count on both sides")


def fmt(seconds):
    """A time in the most readable unit."""
    if seconds >= 1.0:
        return f"{seconds:.3f} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.3f} ms"
    return f"{seconds * 1e6:.2f} us"
