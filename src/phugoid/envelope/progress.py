"""Progress reporting for long sweeps: a callback ``progress(done, total)`` drawing a bar on stderr.

:func:`phugoid.envelope.sweep.sweep` calls its ``progress`` argument before
the first chunk of points and after every chunk; the sweep itself never prints.
"""
from __future__ import annotations

import sys
import time

__all__ = ["StderrProgress"]


class StderrProgress:
    """A progress callback drawing a one-line bar on stderr once a sweep has run 1 s.

    Parameters
    ----------
    label : str
        Text in front of the bar.
    min_seconds : float
        Nothing is drawn before this much time has passed [s].
    stream : file, optional
        Where to draw (default ``sys.stderr``).

    Notes
    -----
    Call it as ``progress(done, total)``; :func:`sweep` calls it with
    ``done = 0`` before the first chunk and after every chunk.  The bar ends
    with a newline when ``done == total``, and only if it was drawn.
    """

    def __init__(self, label: str = "sweep", *, min_seconds: float = 1.0, stream=None, width: int = 30):
        self.label = label
        self.min_seconds = float(min_seconds)
        self.stream = stream
        self.width = int(width)
        self._t0 = None
        self.shown = False

    def __call__(self, done: int, total: int) -> None:
        now = time.perf_counter()
        if self._t0 is None or done == 0:
            self._t0 = now
            if done == 0:
                return
        elapsed = now - self._t0
        if not self.shown and elapsed < self.min_seconds:
            return
        stream = self.stream if self.stream is not None else sys.stderr
        frac = 1.0 if total <= 0 else min(1.0, done / total)
        n = int(round(frac * self.width))
        stream.write(f"\r{self.label} [{'#' * n}{'.' * (self.width - n)}] {100 * frac:3.0f}% "
                     f"{done}/{total} points, {elapsed:.1f} s")
        self.shown = True
        if done >= total:
            stream.write("\n")
        stream.flush()
