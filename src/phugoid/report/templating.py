"""The jinja2 environment of the report templates (``phugoid/report/templates/``), with their filters.

Templates whose name ends in ``.html.j2`` are autoescaped (every text of the
document reaches the page escaped); the Markdown templates (``.md.j2``) are
not, and escape table cells with the ``md_cell`` filter.  The templates ask
what a block is with the tests ``paragraph``, ``table``, ``figure``,
``note`` and ``pre``.
"""
from __future__ import annotations

import base64
import functools
import struct

import jinja2

from phugoid.report.document import Figure, Note, Paragraph, Pre, Table

__all__ = ["environment", "NOTE_LABELS"]

#: How the Markdown report introduces a note of each kind.
NOTE_LABELS = {"missing": "Not available", "warning": "Warning", "note": "Note"}


def _b64(png: bytes) -> str:
    return base64.b64encode(png).decode("ascii")


def _png_size(png: bytes):
    """(width, height) [px] from a PNG header, or None."""
    if len(png) >= 24 and png[:8] == b"\x89PNG\r\n\x1a\n":
        return struct.unpack(">II", png[16:24])
    return None


def _looks_numeric(s) -> bool:
    t = str(s).strip().replace(",", "").replace("*", "")
    if t in ("", "-"):
        return False
    try:
        float(t.split()[0])
        return True
    except ValueError:
        return t.startswith(("+", "-")) and any(ch.isdigit() for ch in t)


def _cell_class(value, level) -> str:
    """CSS classes of an HTML table cell: its Level colour (``level-1`` ... ``level-4``) and ``num``."""
    cls = []
    if level is not None:
        cls.append(f"level-{min(int(level), 4)}")
    if _looks_numeric(value):
        cls.append("num")
    return " ".join(cls)


def _md_cell(value) -> str:
    return str(value).replace("|", "\\|").replace("\n", " ")


def _note_label(kind) -> str:
    return NOTE_LABELS.get(kind, "Note")


def _unknown_block(b):
    raise TypeError(f"unknown report block {type(b).__name__}")


@functools.lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    """The (cached) environment loading ``phugoid/report/templates``."""
    env = jinja2.Environment(
        loader=jinja2.PackageLoader("phugoid.report", "templates"),
        autoescape=jinja2.select_autoescape(enabled_extensions=("html.j2",), default_for_string=False,
                                            default=False),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters.update(b64=_b64, png_size=_png_size, md_cell=_md_cell)
    env.globals.update(cell_class=_cell_class, note_label=_note_label, unknown_block=_unknown_block)
    env.tests.update(paragraph=lambda b: isinstance(b, Paragraph), table=lambda b: isinstance(b, Table),
                     figure=lambda b: isinstance(b, Figure), note=lambda b: isinstance(b, Note),
                     pre=lambda b: isinstance(b, Pre))
    return env
