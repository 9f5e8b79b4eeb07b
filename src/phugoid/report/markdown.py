"""Render a :class:`~phugoid.report.document.Document` as Markdown.

The text is the template ``templates/report.md.j2`` (macros in
``templates/blocks.md.j2``).  Tables are pipe tables; figures are embedded as
base64 PNG ``data:`` URIs so the file stands alone (viewers that refuse data
URIs show the caption).
"""
from __future__ import annotations

from phugoid.report.document import Document
from phugoid.report.templating import environment

__all__ = ["to_markdown"]


def to_markdown(doc: Document) -> str:
    """The document as Markdown text (str), ending in one newline."""
    return environment().get_template("report.md.j2").render(doc=doc).rstrip() + "\n"
