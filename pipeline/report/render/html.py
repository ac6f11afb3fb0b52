"""Self-contained HTML rendering of report blocks (results/report/report.html).

Figures are embedded as base64 ``data:`` URIs and the style sheet is inline, so the
file opens without network access or the files beside it. Every heading, table and
figure with an anchor carries it as its ``id``; tables never scroll sideways at 1400 px
(wide tables are set in small type at the page width, their cells wrapped).
"""

import base64
import html
import re
from pathlib import Path

import pandas as pd

from pipeline.report.render.document import (
    Badge,
    Block,
    Contents,
    Disclosure,
    Figure,
    Heading,
    Link,
    Table,
    Text,
    cell,
)

STYLE = """
body { font-family: sans-serif; margin: 1em auto; max-width: 84em; padding: 0 1em;
       line-height: 1.35; }
h1 { font-size: 1.5em; margin: 0.2em 0; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; margin-top: 1.2em; }
p.lead { margin: 0.3em 0; color: #333; }
table { border-collapse: collapse; margin: 0.4em 0 1.2em; font-size: 0.85em;
        max-width: 100%; }
table.wide { table-layout: fixed; width: 100%; font-size: 0.68em; }
th, td { border: 1px solid #bbb; padding: 0.15em 0.4em; text-align: left;
         vertical-align: top; overflow-wrap: break-word; }
table.wide td, table.wide th { overflow-wrap: anywhere; }
th { background: #eee; }
code { background: #f4f4f4; padding: 0 0.2em; }
figure { margin: 1em 0 2em; }
img { max-width: 100%; }
.badge { display: inline-block; padding: 0 0.45em; border-radius: 0.6em; font-size: 0.92em;
         white-space: nowrap; border: 1px solid transparent; }
.badge.pass { background: #d7f0d9; color: #14521b; border-color: #8fcf96; }
.badge.fail { background: #f9d9d6; color: #7a1810; border-color: #e59a92; }
.badge.info { background: #dbe7f7; color: #173f73; border-color: #96b5df; }
.badge.none { background: #eee; color: #555; border-color: #ccc; }
.badge[title] { cursor: help; text-decoration: underline dotted; }
nav.contents ul { columns: 3; margin: 0.3em 0; }
details summary { cursor: pointer; }
"""


def inline(text: str) -> str:
    """Escaped paragraph text with `code` spans, **bold** and [links](#anchor) to anchors
    of the report."""
    escaped = html.escape(text, quote=False)
    escaped = re.sub(r"`([^`]*)`", r"<code>\1</code>", escaped)
    escaped = re.sub(r"\[([^\]]+)\]\((#[A-Za-z0-9_-]+)\)", r'<a href="\2">\1</a>', escaped)
    return re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", escaped)


def cell_html(value) -> str:
    """One table cell: a badge as a coloured span (its note as the tooltip), a link as an
    anchor, anything else as its escaped cell text."""
    if isinstance(value, Badge):
        title = f' title="{html.escape(value.note)}"' if value.note else ""
        return f'<span class="badge {value.tone}"{title}>{html.escape(value.text)}</span>'
    if isinstance(value, Link):
        return f'<a href="{html.escape(value.href)}">{html.escape(value.text)}</a>'
    return html.escape(cell(value))


def table(frame: pd.DataFrame, anchor: str = "", wide: bool = False) -> str:
    if frame.empty:
        return "<p>(no rows)</p>"
    attrs = (f' id="{html.escape(anchor)}"' if anchor else "") + (' class="wide"' if wide
                                                                  else "")
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in frame.columns)
    rows = "".join("<tr>" + "".join(f"<td>{cell_html(v)}</td>" for v in row) + "</tr>"
                   for row in frame.itertuples(index=False))
    return f"<table{attrs}><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>"


def data_uri(path: Path) -> str:
    """The PNG at ``path`` as a base64 data URI."""
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def contents(block: Contents) -> str:
    items = "".join(f'<li><a href="#{html.escape(anchor)}">{inline(text)}</a></li>'
                    for _, text, anchor in block.entries)
    return f'<nav class="contents"><ul>{items}</ul></nav>'


def render(blocks: list[Block], base: Path, title: str) -> str:
    """The HTML document of ``blocks``; figure paths are relative to ``base``."""
    body = []
    for block in blocks:
        if isinstance(block, Heading):
            body.append(f'<h{block.level} id="{html.escape(block.id)}">{inline(block.text)}'
                        f"</h{block.level}>")
        elif isinstance(block, Text):
            body.append(f'<p class="lead">{inline(block.text)}</p>')
        elif isinstance(block, Table):
            caption = f"<p>{inline(block.caption)}</p>" if block.caption else ""
            body.append(caption + table(block.frame, block.anchor, block.wide))
        elif isinstance(block, Figure):
            anchor = f' id="{html.escape(block.anchor)}"' if block.anchor else ""
            body.append(f'<figure{anchor}><img alt="{html.escape(block.caption)}" '
                        f'src="{data_uri(Path(base) / block.path)}">'
                        f"<figcaption>{inline(block.caption)}</figcaption></figure>")
        elif isinstance(block, Disclosure):
            body.append(f"<details><summary>{inline(block.summary)}</summary>"
                        f"<p>{inline(block.text)}</p></details>")
        elif isinstance(block, Contents):
            body.append(contents(block))
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
            f"<title>{html.escape(title)}</title><style>{STYLE}</style></head>\n<body>\n"
            + "\n".join(body) + "\n</body></html>\n")
