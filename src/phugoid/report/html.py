"""Render a :class:`~phugoid.report.document.Document` as one self-contained HTML file.

The page is the template ``templates/report.html.j2`` (macros in
``templates/blocks.html.j2``), autoescaped.  Figures are embedded as base64
PNG ``data:`` URIs and the style sheet (``templates/report.css``) is inline,
so the file needs no network and no other file; the print style sheet keeps
figures and tables whole on a page.
"""
from __future__ import annotations

from phugoid.report.document import Document
from phugoid.report.templating import environment

__all__ = ["to_html"]


def to_html(doc: Document) -> str:
    """The document as one self-contained HTML5 page (str)."""
    return environment().get_template("report.html.j2").render(doc=doc)
