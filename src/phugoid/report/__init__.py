"""The report an engineer hands in: one self-contained HTML (or Markdown) file.

>>> from phugoid.report import build_report, write_report       # doctest: +SKIP
>>> doc = build_report("xv5a")                                  # doctest: +SKIP
>>> write_report(doc, "xv5a.html")                              # doctest: +SKIP

:func:`build_report` gathers the aircraft data and its sources; per flight
condition the trim, the mode tables, the approximations and their errors,
the main transfer functions, the responses to the standard manoeuvres, the
pole map and the MIL-F-8785C verdicts; a flying-qualities summary with
charts; envelope sweeps when there are several conditions; and the validity
notes.  A section whose module or data is missing becomes a note.
:func:`write_report` renders and writes atomically.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

from phugoid.errors import DataError
from phugoid.report.build import build_report, envelope_grid
from phugoid.report.document import Document, Figure, Note, Paragraph, Pre, Section, Table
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


def _same_file(a: Path, b: Path) -> bool:
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


def check_output_path(out, *, protect=()) -> Path:
    """The path a report may be written to, or a :class:`~phugoid.errors.DataError` saying why not.

    Parameters
    ----------
    out : str or path-like
        Output file.
    protect : sequence of path-like
        Files that must not be overwritten (the aircraft file).
    """
    text = os.fspath(out)
    p = Path(text)
    if not text or text.endswith(("/", os.sep)) or p.is_dir():
        raise DataError(f"--out '{text}' is a directory; give a file name such as report.html")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise DataError(f"--out '{text}': the directory '{parent}' does not exist")
    for q in protect:
        if q and _same_file(p, Path(q)):
            raise DataError(f"--out '{text}' is the aircraft file itself; refusing to overwrite it")
    return p


def write_report(doc: Document, out, *, format: str = "html", protect=()) -> Path:  # noqa: A002
    """Render ``doc`` and write it to ``out`` atomically (a temporary file, then a rename).

    Parameters
    ----------
    doc : Document
    out : str or path-like
        Output file; an existing report is replaced, a directory or a
        protected file is refused.
    format : {"html", "markdown"}
    protect : sequence of path-like
        Files that must not be overwritten (e.g. the aircraft file).

    Returns
    -------
    Path
        The file written.
    """
    p = check_output_path(out, protect=protect)
    text = render(doc, format=format)
    parent = p.parent if str(p.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        os.replace(tmp, p)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return p
