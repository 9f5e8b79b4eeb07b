"""The report as data: sections of paragraphs, tables, figures and notes.

:mod:`phugoid.report.build` fills a :class:`Document` from the section modules;
:mod:`~phugoid.report.html` and :mod:`~phugoid.report.markdown` render it through the
jinja2 templates of ``phugoid/report/templates``.  Nothing here computes.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

__all__ = ["Paragraph", "Table", "Figure", "Note", "Pre", "Section", "Document", "slug"]


def slug(text: str) -> str:
    """An HTML id from a title: lower case letters, digits, underscores and hyphens."""
    s = re.sub(r"[^a-z0-9_]+", "-", str(text).lower()).strip("-")
    return s or "section"


@dataclass(frozen=True)
class Paragraph:
    """A paragraph of plain text."""

    text: str


@dataclass(frozen=True)
class Table:
    """A table: header, rows of strings, caption, an id for links and tests.

    ``levels`` optionally maps (row, column) to a MIL-F-8785C Level (1-4)
    used to colour the cell.
    """

    header: tuple
    rows: tuple
    caption: str = ""
    id: str = ""
    levels: dict = field(default_factory=dict)
    footnote: str = ""


@dataclass(frozen=True)
class Figure:
    """A figure: PNG or SVG bytes with its caption and display size.

    ``width`` and ``height`` are the size it is shown at [CSS px] (the PNG's
    pixels; an SVG is shown at the size the PNG would have), 0 when unknown.
    """

    data: bytes
    caption: str
    alt: str = ""
    id: str = ""
    format: str = "png"
    width: int = 0
    height: int = 0

    @property
    def png(self) -> bytes:
        """The PNG bytes (empty for an SVG figure)."""
        return self.data if self.format == "png" else b""

    @property
    def mime(self) -> str:
        """Media type of :attr:`data` (``image/png`` or ``image/svg+xml``)."""
        return "image/svg+xml" if self.format == "svg" else "image/png"


@dataclass(frozen=True)
class Note:
    """A remark set apart from the text: ``kind`` is ``"note"``, ``"warning"`` or ``"missing"``."""

    text: str
    kind: str = "note"


@dataclass(frozen=True)
class Pre:
    """Preformatted text (equations, polynomials)."""

    text: str


@dataclass(frozen=True)
class Section:
    """A titled section; ``blocks`` are the items above, ``subsections`` more sections."""

    title: str
    blocks: tuple = ()
    subsections: tuple = ()
    id: str = ""

    @property
    def anchor(self) -> str:
        return self.id or slug(self.title)


@dataclass(frozen=True)
class Document:
    """A whole report.

    Attributes
    ----------
    title, subtitle : str
    sections : tuple of Section
    meta : dict
        Generator, version, date, aircraft file.
    problems : tuple of str
        Sections that could not be built (each also appears as a note in
        its place), e.g. an optional module that is not installed.
    """

    title: str
    subtitle: str
    sections: tuple
    meta: dict = field(default_factory=dict)
    problems: tuple = ()

    def walk(self):
        """Every (depth, section), depth first."""
        def rec(secs, depth):
            for s in secs:
                yield depth, s
                yield from rec(s.subsections, depth + 1)
        yield from rec(self.sections, 0)

    def figures(self):
        return [b for _, s in self.walk() for b in s.blocks if isinstance(b, Figure)]

    def tables(self):
        return [b for _, s in self.walk() for b in s.blocks if isinstance(b, Table)]
