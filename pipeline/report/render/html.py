"""Self-contained HTML rendering of report blocks (results/report/report.html).

Figures are embedded as base64 ``data:`` URIs and the style sheet is inline, so the
file opens without network access or the files beside it.
"""

import base64
import html
import re
from pathlib import Path

import pandas as pd

from pipeline.report.render.document import Block, Figure, Heading, Table, Text, text_frame

STYLE = """
body { font-family: sans-serif; margin: 2em auto; max-width: 110em; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; }
th { background: #eee; }
code { background: #f4f4f4; padding: 0 0.2em; }
figure { margin: 1em 0 2em; }
img { max-width: 100%; }
"""


def inline(text: str) -> str:
    """Escaped paragraph text with `code` spans."""
    return re.sub(r"`([^`]*)`", r"<code>\1</code>", html.escape(text, quote=False))


def table(frame: pd.DataFrame) -> str:
    if frame.empty:
        return "<p>(no rows)</p>"
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in frame.columns)
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in row) + "</tr>"
                   for row in text_frame(frame).itertuples(index=False))
    return f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>"


def data_uri(path: Path) -> str:
    """The PNG at ``path`` as a base64 data URI."""
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def render(blocks: list[Block], base: Path, title: str) -> str:
    """The HTML document of ``blocks``; figure paths are relative to ``base``."""
    body = []
    for block in blocks:
        if isinstance(block, Heading):
            body.append(f"<h{block.level}>{inline(block.text)}</h{block.level}>")
        elif isinstance(block, Text):
            body.append(f"<p>{inline(block.text)}</p>")
        elif isinstance(block, Table):
            caption = f"<p>{inline(block.caption)}</p>" if block.caption else ""
            body.append(caption + table(block.frame))
        elif isinstance(block, Figure):
            body.append(f'<figure><img alt="{html.escape(block.caption)}" '
                        f'src="{data_uri(Path(base) / block.path)}">'
                        f"<figcaption>{inline(block.caption)}</figcaption></figure>")
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title><style>{STYLE}</style></head>\n<body>\n"
            + "\n".join(body) + "\n</body></html>\n")
