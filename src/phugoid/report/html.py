"""Render a :class:`~phugoid.report.document.Document` as one self-contained HTML file.

Figures are embedded as base64 PNG ``data:`` URIs and the style sheet is
inline, so the file needs no network and no other file; the print style
sheet keeps figures and tables whole on a page.
"""
from __future__ import annotations

import base64
import html
import struct

from phugoid.report.document import Document, Figure, Note, Paragraph, Pre, Section, Table

__all__ = ["to_html"]

CSS = """
:root { --ink: #1d232b; --muted: #5b6573; --rule: #d5dae1; --head: #eef1f5; --accent: #1f5f99; }
* { box-sizing: border-box; }
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: var(--ink); margin: 0 auto;
       max-width: 1180px; padding: 24px 32px 64px; line-height: 1.45; font-size: 14px; }
header { border-bottom: 3px solid var(--accent); margin-bottom: 18px; }
h1 { font-size: 26px; margin: 0 0 4px; }
h2 { font-size: 20px; margin-top: 36px; border-bottom: 1px solid var(--rule); padding-bottom: 4px; }
h3 { font-size: 16px; margin-top: 24px; color: var(--accent); }
h4 { font-size: 14px; margin-top: 18px; }
.subtitle { color: var(--muted); margin: 0 0 6px; }
.meta { color: var(--muted); font-size: 12px; margin: 0 0 12px; }
nav.toc { background: #f7f9fb; border: 1px solid var(--rule); padding: 8px 18px; margin: 12px 0 24px; }
nav.toc h2 { border: none; margin: 6px 0; font-size: 16px; }
nav.toc ol { margin: 4px 0; padding-left: 22px; }
nav.toc a { color: var(--accent); text-decoration: none; }
table.data { border-collapse: collapse; margin: 10px 0 4px; font-size: 12.5px; max-width: 100%; }
table.data caption { caption-side: top; text-align: left; font-weight: bold; padding: 4px 0; }
table.data th, table.data td { border: 1px solid var(--rule); padding: 3px 7px; text-align: left;
                               vertical-align: top; }
table.data th { background: var(--head); }
table.data td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.level-1 { background: #d9f2d9; } td.level-2 { background: #fff0c2; }
td.level-3 { background: #ffd6cc; } td.level-4 { background: #f2a6a6; font-weight: bold; }
.tablewrap { overflow-x: auto; }
p.footnote { font-size: 11.5px; color: var(--muted); margin: 2px 0 12px; }
figure { margin: 14px 0; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--rule); }
figcaption { font-size: 12px; color: var(--muted); margin-top: 4px; }
pre { background: #f6f8fa; border: 1px solid var(--rule); padding: 8px 10px; font-size: 12px;
      white-space: pre-wrap; }
.note { border-left: 4px solid #8fa9c4; background: #f3f7fb; padding: 6px 10px; margin: 8px 0; }
.note-missing { border-left-color: #c8a040; background: #fcf7e8; }
.note-warning { border-left-color: #c0504d; background: #fbeeee; }
.problems { border: 1px solid #c8a040; background: #fcf7e8; padding: 6px 14px; margin: 10px 0; }
@page { size: A4; margin: 14mm 12mm; }
@media print {
  body { max-width: none; padding: 0; font-size: 10.5px; }
  nav.toc { page-break-after: always; }
  section.level-1 { page-break-before: always; }
  figure, table.data, pre, .note { page-break-inside: avoid; break-inside: avoid; }
  h2, h3, h4 { page-break-after: avoid; break-after: avoid; }
  .tablewrap { overflow: visible; }
  a { color: inherit; text-decoration: none; }
}
"""


def _e(s) -> str:
    return html.escape(str(s), quote=True)


def _png_size(png: bytes):
    """(width, height) from a PNG header, or None."""
    if len(png) >= 24 and png[:8] == b"\x89PNG\r\n\x1a\n":
        return struct.unpack(">II", png[16:24])
    return None


def _looks_numeric(s: str) -> bool:
    t = str(s).strip().replace(",", "").replace("*", "")
    if t in ("", "-"):
        return False
    try:
        float(t.split()[0])
        return True
    except ValueError:
        return t.startswith(("+", "-")) and any(ch.isdigit() for ch in t)


def _table(t: Table) -> str:
    out = ['<div class="tablewrap">', f'<table class="data"{f" id={_q(t.id)}" if t.id else ""}>']
    if t.caption:
        out.append(f"<caption>{_e(t.caption)}</caption>")
    out.append("<thead><tr>" + "".join(f"<th>{_e(h)}</th>" for h in t.header) + "</tr></thead><tbody>")
    for r, row in enumerate(t.rows):
        cells = []
        for c, v in enumerate(row):
            cls = []
            lv = t.levels.get((r, c))
            if lv is not None:
                cls.append(f"level-{min(int(lv), 4)}")
            if _looks_numeric(v):
                cls.append("num")
            attr = f' class="{" ".join(cls)}"' if cls else ""
            cells.append(f"<td{attr}>{_e(v)}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table></div>")
    if t.footnote:
        out.append(f'<p class="footnote">{_e(t.footnote)}</p>')
    return "\n".join(out)


def _q(s: str) -> str:
    return '"' + _e(s) + '"'


def _figure(f: Figure) -> str:
    b64 = base64.b64encode(f.png).decode("ascii")
    size = _png_size(f.png)
    wh = f' width="{size[0]}" height="{size[1]}"' if size else ""
    fid = f" id={_q(f.id)}" if f.id else ""
    return (f"<figure{fid}><img src=\"data:image/png;base64,{b64}\" alt={_q(f.alt or f.caption)}{wh}>"
            f"<figcaption>{_e(f.caption)}</figcaption></figure>")


def _block(b) -> str:
    if isinstance(b, Paragraph):
        return f"<p>{_e(b.text)}</p>"
    if isinstance(b, Table):
        return _table(b)
    if isinstance(b, Figure):
        return _figure(b)
    if isinstance(b, Note):
        return f'<p class="note note-{_e(b.kind)}">{_e(b.text)}</p>'
    if isinstance(b, Pre):
        return f"<pre>{_e(b.text)}</pre>"
    raise TypeError(f"unknown report block {type(b).__name__}")


def _section(s: Section, depth: int) -> str:
    h = min(2 + depth, 6)
    out = [f'<section class="level-{depth + 1}" id={_q(s.anchor)}>', f"<h{h}>{_e(s.title)}</h{h}>"]
    out += [_block(b) for b in s.blocks]
    out += [_section(sub, depth + 1) for sub in s.subsections]
    out.append("</section>")
    return "\n".join(out)


def _toc(doc: Document) -> str:
    def items(secs, depth):
        if not secs or depth > 1:
            return ""
        lis = []
        for s in secs:
            lis.append(f'<li><a href="#{_e(s.anchor)}">{_e(s.title)}</a>{items(s.subsections, depth + 1)}</li>')
        return "<ol>" + "".join(lis) + "</ol>"
    return f'<nav class="toc"><h2>Contents</h2>{items(doc.sections, 0)}</nav>'


def to_html(doc: Document) -> str:
    """The document as one self-contained HTML5 page (str)."""
    meta = doc.meta
    parts = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
             '<meta name="viewport" content="width=device-width, initial-scale=1">',
             f'<meta name="generator" content={_q(meta.get("generator", "phugoid"))}>',
             f"<title>{_e(doc.title)}</title>", f"<style>{CSS}</style>", "</head>", "<body>",
             "<header>", f"<h1>{_e(doc.title)}</h1>", f'<p class="subtitle">{_e(doc.subtitle)}</p>',
             f'<p class="meta">Generated by {_e(meta.get("generator", "phugoid"))} on {_e(meta.get("date", ""))} '
             f'from {_e(meta.get("aircraft_file", ""))}.</p>', "</header>"]
    if doc.problems:
        parts.append('<div class="problems"><strong>Sections not available:</strong><ul>'
                     + "".join(f"<li>{_e(p)}</li>" for p in doc.problems) + "</ul></div>")
    parts.append(_toc(doc))
    parts.append("<main>")
    parts += [_section(s, 0) for s in doc.sections]
    parts += ["</main>", "</body>", "</html>", ""]
    return "\n".join(parts)
