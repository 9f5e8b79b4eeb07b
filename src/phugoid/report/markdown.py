"""Render a :class:`~phugoid.report.document.Document` as Markdown.

The text is the template ``templates/report.md.j2`` (macros in
``templates/blocks.md.j2``).  Tables are pipe tables, their number columns
right-aligned; figures are embedded as base64 PNG ``data:`` URIs so the file
stands alone (viewers that refuse data URIs show the caption).

:func:`lay_out` (used by :mod:`~phugoid.report.html` too) gives every table the
layout of phugoid's text tables (:func:`phugoid.io.tables.format_columns`): one
spelling per heading, one number format per column, number columns marked to be
right-aligned.
"""
from __future__ import annotations

import dataclasses

from phugoid.io.tables import format_columns, heading
from phugoid.report.document import Document, Section, Table
from phugoid.report.templating import environment

__all__ = ["to_markdown", "lay_out", "LaidOutTable"]


@dataclasses.dataclass(frozen=True)
class LaidOutTable(Table):
    """A :class:`~phugoid.report.document.Table` with its columns laid out: ``numeric[k]`` is True for a
    column of numbers (right-aligned)."""

    numeric: tuple = ()


def _table(t: Table) -> LaidOutTable:
    header = tuple(heading(h) for h in t.header)
    rows, numeric = format_columns(header, [tuple(r) for r in t.rows])
    return LaidOutTable(header=header, rows=tuple(tuple(r) for r in rows), caption=t.caption, id=t.id,
                        levels=t.levels, footnote=t.footnote, numeric=tuple(numeric))


def _section(s: Section) -> Section:
    blocks = tuple(_table(b) if isinstance(b, Table) else b for b in s.blocks)
    return dataclasses.replace(s, blocks=blocks, subsections=tuple(_section(x) for x in s.subsections))


def lay_out(doc: Document) -> Document:
    """``doc`` with every table laid out (:class:`LaidOutTable`); the text of every other block is kept."""
    return dataclasses.replace(doc, sections=tuple(_section(s) for s in doc.sections))


def to_markdown(doc: Document) -> str:
    """The document as Markdown text (str), ending in one newline."""
    return environment().get_template("report.md.j2").render(doc=lay_out(doc)).rstrip() + "\n"
