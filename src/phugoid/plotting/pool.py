"""Figures as bytes: each made and drawn once (PNG or SVG), in worker processes where that helps.

The report (:mod:`phugoid.report`) asks for each figure with a picklable
recipe, ``make`` (a :func:`functools.partial` of a :mod:`phugoid.plotting`
function and its data: time histories, mode tables, sweeps).
:class:`FigurePool` runs ``make()`` and draws the figure
(:func:`figure_bytes`):

* ``jobs=1``: at once, in this process;
* ``jobs>1`` (where ``os.fork`` exists: Linux): in ``jobs`` worker
  processes.  The first is forked when the pool starts (``phugoid report``
  starts it before it loads the report's modules); it imports matplotlib
  and forks the others, which share that import, while the report loads
  and computes its first sections; then they make and draw the figures
  while it computes the next ones.  A recipe goes to a worker pickled, and
  a worker runs the same functions on equal data: the bytes are those of
  the serial path (tests/test_speed_report.py checks it).  If a worker
  fails, the figure is made again in the calling process, so that an error
  is raised there as the serial path raises it.

The figures' cost is matplotlib's (0.1 to 0.25 s of CPU a figure: tick
labels, texts, lines, legends, the PNG encoding), not the data's: the 23
figures of ``phugoid report boeing747 --all`` take some 4 s of CPU, most of
the report's time.  matplotlib is imported only by the functions that draw.
"""
from __future__ import annotations

import functools
import gc
import io
import os
import sys

from phugoid.errors import DataError

__all__ = ["FIGURE_FORMATS", "FigurePool", "figure_bytes", "figure_format_of", "draw_figure", "default_jobs",
           "report_figures", "PNG_COMPRESS_LEVEL", "PNG_TEXT_HINTING"]

#: Figure formats a report can ask for: PNG, SVG, or "auto", the smaller of the two for each figure
#: (:func:`figure_bytes`; both are drawn, so it costs the time of both).
FIGURE_FORMATS = ("png", "svg", "auto")

#: The first bytes of every PNG file (how :func:`figure_format_of` tells an "auto" figure's format).
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

#: zlib level of the PNG figures: 1 is several times faster than the default 6 and the
#: figures (large flat areas) come out about 3 % larger.
PNG_COMPRESS_LEVEL = 1

#: FreeType hinting of the PNG figures' text: unhinted glyphs render in about half the time
#: of the font's own hinting (a report draws some 10,000 of them), a little softer at 90 dpi.
PNG_TEXT_HINTING = "no_hinting"

#: Salt of the ids in the SVG figures (matplotlib draws a random one otherwise): the same
#: figure gives the same bytes.
SVG_HASH_SALT = "phugoid-report"


@functools.lru_cache(maxsize=1)
def _canvas_class():
    """The Agg canvas of the PNG figures: renderers kept per size, text drawn line by line.

    * One renderer per (width, height, dpi) for all the figures of that size:
      matplotlib caches text metrics per renderer, and a new renderer per
      figure measures every tick label again (a renderer is cleared before
      each draw, so nothing drawn changes).
    * Text drawn as matplotlib did up to version 3.10 (``FT2Font.set_text``,
      one bitmap per line of text, placed by Agg; the same FreeType layout
      that measures the text), not glyph by glyph in Python as matplotlib
      3.11 does: a report draws some 2,000 texts, and this takes a fifth
      off its drawing time.  Mathematical text, and any text where a step of
      this path is missing in the installed matplotlib, are drawn by
      matplotlib's own code.
    """
    import math

    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag

    from matplotlib.font_manager import fontManager, get_font

    renderers = {}
    fast = [True]
    heights = {}

    class Renderer(RendererAgg):
        def _get_font_height_metrics(self, prop):
            # the font's ascent, descent and line gap (OS/2, else hhea table) at this dpi, as
            # matplotlib's Text layout computes them for every text it lays out; here once a font
            key = (prop.copy(), self.dpi)
            got = heights.get(key)
            if got is None:
                got = (None, None, None)
                font = get_font(fontManager._find_fonts_by_props(prop))
                for name, gap, asc, desc in (("OS/2", "sTypoLineGap", "sTypoAscender", "sTypoDescender"),
                                             ("hhea", "lineGap", "ascent", "descent")):
                    table = font.get_sfnt_table(name)
                    if table is None:
                        continue
                    scale = prop.get_size_in_points() * self.dpi / 72 / font.get_sfnt_table("head")["unitsPerEm"]
                    got = (table[asc] * scale, -table[desc] * scale, table[gap] * scale)
                    break
                heights[key] = got
            return got

        def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
            if ismath or not fast[0]:
                return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
            try:
                font = self._prepare_font(prop)
                font.set_text(s, 0, flags=get_hinting_flag())
                font.draw_glyphs_to_bitmap(antialiased=gc.get_antialiased())
                image = np.asarray(font.get_image())
                d = font.get_descent() / 64.0
                xo, yo = (v / 64.0 for v in font.get_bitmap_offset())
                a = math.radians(angle)
                self._renderer.draw_text_image(image, round(x + xo + d * math.sin(a)),
                                               round(y + yo + d * math.cos(a)) + 1, angle, gc)
            except (AttributeError, TypeError, ValueError):   # pragma: no cover - another matplotlib
                fast[0] = False
                return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)

    class ReusingCanvas(FigureCanvasAgg):
        def get_renderer(self):
            w, h = self.get_width_height(physical=True)
            key = (w, h, self.figure.dpi)
            r = renderers.get(key)
            if r is None:
                if len(renderers) >= 8:
                    renderers.pop(next(iter(renderers)))
                r = renderers[key] = Renderer(w, h, self.figure.dpi)
            self.renderer = r
            self._lastKey = key
            return r

    return ReusingCanvas


def figure_format_of(data: bytes) -> str:
    """``"png"`` or ``"svg"``: the format of figure bytes (of :func:`figure_bytes`)."""
    return "png" if data[:8] == PNG_SIGNATURE else "svg"


def figure_bytes(fig, *, format: str = "png", dpi: int = 90) -> bytes:  # noqa: A002
    """``fig`` saved once to bytes: PNG at ``dpi`` [dots per inch] or SVG (text as paths), or the smaller.

    PNG: zlib level :data:`PNG_COMPRESS_LEVEL`, text hinting
    :data:`PNG_TEXT_HINTING`.  The figure is drawn once (it has no layout
    engine; see :func:`phugoid.plotting._common.new_figure`); ``"auto"``
    draws it twice, as PNG and as SVG, and returns the smaller bytes
    (:func:`figure_format_of` tells which).  SVG files carry no date and
    fixed ids, so the same figure always gives the same bytes.
    """
    import matplotlib

    if format == "auto":
        png = figure_bytes(fig, format="png", dpi=dpi)
        svg = figure_bytes(fig, format="svg", dpi=dpi)
        return svg if len(svg) < len(png) else png
    buf = io.BytesIO()
    if format == "png":
        _canvas_class()(fig)
        with matplotlib.rc_context({"text.hinting": PNG_TEXT_HINTING}):
            fig.savefig(buf, format="png", dpi=dpi, pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
    elif format == "svg":
        with matplotlib.rc_context({"svg.hashsalt": SVG_HASH_SALT, "svg.fonttype": "path"}):
            fig.savefig(buf, format="svg", dpi=dpi, metadata={"Date": None})
    else:
        raise DataError(f"unknown figure format {format!r}; expected one of {', '.join(FIGURE_FORMATS)}")
    return buf.getvalue()


def draw_figure(make, format: str = "png", dpi: int = 90):  # noqa: A002
    """``(bytes, (width, height) [in])`` of the figure ``make()`` returns, drawn by :func:`figure_bytes`.

    The figure is then given back (:func:`phugoid.plotting._common.release_figure`): the next
    figure of the same layout reuses its axes and tick artists.
    """
    from phugoid.plotting._common import release_figure

    fig = make()
    w, h = (float(v) for v in fig.get_size_inches())
    data = figure_bytes(fig, format=format, dpi=dpi)
    release_figure(fig)          # done with it: its axes may serve the next figure of its layout
    return data, (w, h)


def _cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _can_fork() -> bool:
    return hasattr(os, "fork") and sys.platform.startswith("linux")


def report_figures(conditions, *, envelope: bool = True) -> int:
    """How many figures :func:`phugoid.report.build_report` draws for ``conditions``: per condition
    one response figure per axis and a pole map, up to two criterion charts, and the five envelope
    charts per category group when several conditions are reported (an estimate of the last)."""
    n = sum(len(c.axes_available) + (1 if c.axes_available else 0) for c in conditions) + 2
    return n + (10 if envelope and len(conditions) > 1 else 0)


def default_jobs(n_figures: int) -> int:
    """Worker processes for a report of ``n_figures`` figures: one per usable CPU (at most 8);
    1 (none) for fewer than 4 figures, on one CPU or where ``os.fork`` is missing."""
    if n_figures < 4 or not _can_fork():
        return 1
    return max(1, min(_cpus(), 8))


def _warm_figure():
    """A small figure with what the report's figures use (log axes, mathtext tick labels, legend,
    boxed annotation, suptitle): drawing it once sets up matplotlib's lazily built parts."""
    from phugoid.plotting._common import new_figure
    from phugoid.plotting._layout import fit_grid

    fig = new_figure(figsize=(2.0, 1.5))
    ax = fig.subplots()
    ax.plot([1, 10], [1, 10], "o-", label="x")
    ax.set_xscale("log")
    ax.annotate("a\nb", (2, 2), xytext=(8, 8), textcoords="offset points", bbox=dict(boxstyle="round"))
    ax.legend(loc="best")
    fig.suptitle("t")
    fit_grid(fig, [[ax]])
    return fig


def _warm_worker(fmt: str = "png"):  # pragma: no cover - runs in the workers
    """Import and set up what drawing needs, once (while the report computes its first sections).

    The first worker does it before it forks the others, which share it.
    A worker ignores Ctrl-C (SIGINT goes to the whole process group): the
    report's process handles it and ends the workers.
    """
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from phugoid.plotting import envelope, maneuvers, poles, time_history  # noqa: F401

    figure_bytes(_warm_figure(), format=fmt, dpi=20)
    gc.freeze()     # what is set up stays: the collections of the figures' garbage skip it


def _watch_parent(parent: int):  # pragma: no cover - runs in the workers
    """End this worker when ``parent`` (the process that forked it) is gone, killed: no worker
    outlives the report, even one blocked on a message its killed sender left half written."""
    import threading
    import time

    def watch():
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=watch, daemon=True, name="phugoid-watch-parent").start()


def _serve(tasks, results, parent=None):  # pragma: no cover - runs in the workers
    """A worker's loop: ``(ticket, pickled recipe)`` in, ``(ticket, ok, (bytes, size))`` out, until None."""
    import pickle

    if parent is not None:
        _watch_parent(parent)
    while True:
        item = tasks.get()
        if item is None:
            return
        ticket, payload = item
        try:
            make, fmt, dpi = pickle.loads(payload)
            out = (ticket, True, draw_figure(make, fmt, dpi))
        except Exception:  # noqa: BLE001 - the report's process makes it again and raises
            out = (ticket, False, None)
        results.put(out)


def _first_worker(tasks, results, jobs, report, fmt):  # pragma: no cover - runs in the workers
    """The first worker: imports matplotlib once, then forks the others (they share the import)."""
    import multiprocessing
    import signal

    _watch_parent(report)
    _warm_worker(fmt)
    ctx = multiprocessing.get_context("fork")
    others = [ctx.Process(target=_serve, args=(tasks, results, os.getpid())) for _ in range(jobs - 1)]
    for proc in others:
        proc.start()

    def stop(signum, frame):      # ended by the report: end and reap the others first
        for proc in others:
            proc.terminate()
        for proc in others:
            proc.join()
        os._exit(1)

    signal.signal(signal.SIGTERM, stop)
    results.put((-1, True, [proc.pid for proc in others]))
    _serve(tasks, results)
    for proc in others:
        proc.join()


class FigurePool:
    """Make and draw figures, in ``jobs`` worker processes when ``jobs > 1``.

    Parameters
    ----------
    jobs : int
        Worker processes; 1 makes and draws every figure at once, here.
    format : {"png", "svg", "auto"}
        The format the workers get ready for (any can be asked for).

    Use it as a context manager.  On entering, one worker is forked; it
    imports matplotlib and forks the others, which share that import, while
    the report computes its first sections.  The workers take the figures
    from one queue (each the next one when free) and send back their bytes.
    On leaving, the workers are stopped and joined (ended by their process
    ids if the block was left early).  :meth:`submit` returns a ticket,
    :meth:`result` the ``(bytes, size)`` of a ticket.
    """

    def __init__(self, jobs: int = 1, *, format: str = "png"):  # noqa: A002
        self.jobs = min(max(1, int(jobs)), 64) if _can_fork() else 1
        self.format = format
        self._calls = {}      # ticket -> (make, format, dpi) of a figure sent to a worker
        self._results = {}    # ticket -> (bytes, size), or None: the worker failed
        self._tickets = 0
        self._first = None    # the first worker (a multiprocessing.Process)
        self._pids = []       # process ids of all the workers
        self._broken = False  # the workers are gone: the rest is drawn here
        self.workers = 0

    def __enter__(self):
        if self.jobs > 1:
            import multiprocessing

            for stream in (sys.stdout, sys.stderr):
                try:
                    stream.flush()
                except (OSError, ValueError, AttributeError):
                    pass
            ctx = multiprocessing.get_context("fork")
            self._tasks, self._done = ctx.Queue(), ctx.Queue()
            self._first = ctx.Process(target=_first_worker,
                                      args=(self._tasks, self._done, self.jobs, os.getpid(), self.format))
            self._first.start()
            self._pids = [self._first.pid]
            self.workers = self.jobs
        return self

    def __exit__(self, exc_type, *exc):
        if self._first is None:
            return False
        if exc_type is None and not self._broken:
            while any(t not in self._results for t in self._calls):   # collect what was sent (a worker
                if not self._receive():                               # cannot exit with results it holds)
                    break
            for _ in range(self.jobs):
                self._tasks.put(None)
            self._first.join()
        else:
            self._stop()
        self._tasks.cancel_join_thread()     # what a gone worker did not take is dropped, not waited for
        self._tasks.close()
        self._done.close()
        self._first = None
        return False

    def submit(self, make, *, format: str = "png", dpi: int = 90) -> int:  # noqa: A002
        """Queue the figure ``make()`` (a picklable callable returning a matplotlib figure).

        Without workers (or if ``make`` cannot be pickled) it is made and
        drawn at once, here (an error in ``make`` is raised here); with
        workers, :meth:`result` raises it.
        """
        import pickle

        ticket = self._tickets
        self._tickets += 1
        if self._first is not None and not self._broken:
            try:
                payload = pickle.dumps((make, format, dpi), protocol=pickle.HIGHEST_PROTOCOL)
            except (pickle.PicklingError, TypeError, AttributeError):
                payload = None
            if payload is not None:
                self._calls[ticket] = (make, format, dpi)
                self._tasks.put((ticket, payload))
                return ticket
        self._results[ticket] = draw_figure(make, format, dpi)
        return ticket

    def result(self, ticket: int):
        """``(bytes, (width, height) [in])`` of ``ticket``; made again here if its worker failed."""
        while ticket in self._calls and ticket not in self._results:
            if not self._receive():
                break                               # the workers are gone
        call = self._calls.pop(ticket, None)
        res = self._results.pop(ticket, None)
        if res is None:
            return draw_figure(*call)               # raises here as the serial path would
        return res

    # -- internals -------------------------------------------------------------------------
    def _receive(self) -> bool:
        """Take one message from the workers (a result, or the others' process ids); False when they
        are all gone."""
        import queue

        while True:
            try:
                ticket, ok, data = self._done.get(timeout=0.5)
            except queue.Empty:
                if not self._alive():
                    self._broken = True
                    return False
                continue
            if ticket == -1:
                self._pids += data
            else:
                self._results[ticket] = data if ok else None
            return True

    def _alive(self) -> bool:
        for pid in self._pids:
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                continue
            except PermissionError:  # pragma: no cover
                pass
            if pid != self._first.pid or self._first.is_alive():
                return True
        return False

    def _stop(self):
        """End the workers: the first one (ours, by its process id) ends and reaps the others."""
        self._first.terminate()
        self._first.join()
