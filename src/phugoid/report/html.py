"""Render a :class:`~phugoid.report.document.Document` as one self-contained HTML file.

The page is the template ``templates/report.html.j2`` (macros in
``templates/blocks.html.j2``), autoescaped.  Figures are embedded as base64
PNG ``data:`` URIs and the style sheet (``templates/report.css``) is inline,
so the file needs no network and no other file; the print style sheet keeps
figures and tables whole on a page.  Tables are laid out by
:func:`phugoid.report.markdown.lay_out` (number columns right-aligned, one
number format per column).
"""
from __future__ import annotations

from phugoid.report.document import Document
from phugoid.report.markdown import lay_out
from phugoid.report.templating import environment

__all__ = ["to_html"]


def to_html(doc: Document) -> str:
    """The document as one self-contained HTML5 page (str)."""
    return environment().get_template("report.html.j2").render(doc=lay_out(doc))
