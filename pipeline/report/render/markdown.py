"""Markdown rendering of report blocks (results/report/report.md).

Anchors are written as ``<a id="..."></a>`` before their heading, table or figure, so
that the links of the claims table and the contents resolve in any Markdown viewer that
passes inline HTML; a badge is its text in bold, a disclosure its summary followed by the
whole text in a ``<details>`` element.
"""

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


def cell_markdown(value) -> str:
    """One pipe-table cell: a badge in bold (its note in brackets), a link as a link."""
    if isinstance(value, Badge):
        return f"**{value.text}**" + (f" ({value.note})" if value.note else "")
    if isinstance(value, Link):
        return f"[{value.text}]({value.href})"
    return cell(value)


def table(frame: pd.DataFrame) -> str:
    """A pipe table of every row of ``frame``."""
    if frame.empty:
        return "(no rows)\n"
    lines = ["| " + " | ".join(map(str, frame.columns)) + " |",
             "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join(cell_markdown(v).replace("|", "\\|").replace("\n", " ")
                                for v in row) + " |"
              for row in frame.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def anchor(name: str) -> str:
    return f'<a id="{name}"></a>\n' if name else ""


def render(blocks: list[Block]) -> str:
    """The Markdown text of ``blocks``."""
    out = []
    for block in blocks:
        if isinstance(block, Heading):
            out.append(f"{anchor(block.id)}{'#' * block.level} {block.text}\n")
        elif isinstance(block, Text):
            out.append(block.text + "\n")
        elif isinstance(block, Table):
            out.append(anchor(block.anchor) + (f"{block.caption}\n\n" if block.caption else "")
                       + table(block.frame))
        elif isinstance(block, Figure):
            out.append(f"{anchor(block.anchor)}![{block.caption}]({block.path})\n\n"
                       f"*{block.caption}*\n")
        elif isinstance(block, Disclosure):
            out.append(f"{block.summary}\n\n<details><summary>whole text</summary>\n\n"
                       f"{block.text}\n\n</details>\n")
        elif isinstance(block, Contents):
            out.append("\n".join(f"- [{text}](#{name})" for _, text, name in block.entries)
                       + "\n")
    return "\n".join(out)
