"""The report an engineer hands in: one self-contained HTML (or Markdown) file.

>>> from phugoid.report import build_report, write_report       # doctest: +SKIP
>>> doc = build_report("xv5a")                                  # doctest: +SKIP
>>> write_report(doc, "xv5a.html")                              # doctest: +SKIP

:func:`build_report` (:mod:`phugoid.report.build`) gathers the aircraft data
and its sources; per flight condition the trim, the mode tables, the
approximations and their errors, the main transfer functions, the responses
to the standard manoeuvres, the pole map and the MIL-F-8785C verdicts; a
flying-qualities summary with charts; envelope sweeps when there are several
conditions; and the validity notes.  A section whose module or data is
missing becomes a note.  The figures (PNG or SVG, ``figure_format``) are
made and drawn once each, in worker processes where that helps
(:mod:`phugoid.plotting.pool`).  :func:`render` turns the
:class:`~phugoid.report.document.Document` into text through the jinja2
templates of ``phugoid/report/templates`` (:mod:`~phugoid.report.html`,
:mod:`~phugoid.report.markdown`); :func:`write_report` renders and writes
atomically, with the output checks of :mod:`phugoid.io.outputs`.
"""
from __future__ import annotations

import os
from pathlib import Path

from phugoid.errors import DataError
from phugoid.io.outputs import OutputFiles, check_output
from phugoid.report.build import build_report
from phugoid.report.document import Document, Figure, Note, Paragraph, Pre, Section, Table
from phugoid.report.envelope import envelope_grid
from phugoid.report.html import to_html
from phugoid.report.markdown import to_markdown

__all__ = ["build_report", "render", "write_report", "check_output_path", "envelope_grid", "Document", "Section", "Table", "Figure",
           "Note", "Paragraph", "Pre", "FORMATS"]

FORMATS = ("html", "markdown")


def render(doc: Document, *, format: str = "html") -> str:  # noqa: A002
    """The document as text: ``"html"`` (self-contained page) or ``"markdown"``."""
    if format == "html":
        return to_html(doc)
    if format == "markdown":
        return to_markdown(doc)
    raise DataError(f"unknown report format {format!r}; expected 'html' or 'markdown'")


def _inputs(protect):
    return [("aircraft file", q) for q in protect if q]


def check_output_path(out, *, protect=()) -> Path:
    """The file a report may be written to, or a :class:`~phugoid.errors.DataError` saying why not.

    The checks of :func:`phugoid.io.outputs.check_output` (not a directory,
    an existing directory, a file name the file system accepts, not a
    device, FIFO or socket, not a protected file), and a trial temporary
    file beside it, removed at once, so that a directory that cannot be
    written in (``/proc``, a read-only mount) is reported before the work.

    Parameters
    ----------
    out : str or path-like
        Output file.  A symbolic link is followed: the file returned is its
        target.
    protect : sequence of path-like
        Files that must not be overwritten (the aircraft file).

    Returns
    -------
    Path
        The file that :func:`write_report` will replace or create.
    """
    target = check_output(out, protect=_inputs(protect))
    with OutputFiles(protect=_inputs(protect)) as files:
        files.add(out)
    return target


def write_report(doc: Document, out, *, format: str = "html", protect=()) -> Path:  # noqa: A002
    """Render ``doc`` and write it to ``out`` atomically (a temporary file, then a rename).

    Parameters
    ----------
    doc : Document
    out : str or path-like
        Output file.  An existing regular file is replaced (keeping its
        permissions); a symbolic link is followed, so its target is
        replaced and the link stays; a directory, a device, FIFO or socket,
        and a protected file are refused (:func:`check_output_path`).
    format : {"html", "markdown"}
    protect : sequence of path-like
        Files that must not be overwritten (e.g. the aircraft file).

    Returns
    -------
    Path
        The file written (a link's target).
    """
    target = check_output(out, protect=_inputs(protect))
    with OutputFiles(protect=_inputs(protect)) as files:
        tmp = files.add(out)
        text = render(doc, format=format)
        with open(tmp, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        files.commit()
    return target
