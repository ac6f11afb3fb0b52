"""Markdown rendering of report blocks (results/report/report.md)."""

import pandas as pd

from pipeline.report.render.document import Block, Figure, Heading, Table, Text, text_frame


def table(frame: pd.DataFrame) -> str:
    """A pipe table of every row of ``frame``."""
    if frame.empty:
        return "(no rows)\n"
    cells = text_frame(frame)
    lines = ["| " + " | ".join(map(str, frame.columns)) + " |",
             "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join(v.replace("|", "\\|") for v in row) + " |"
              for row in cells.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def render(blocks: list[Block]) -> str:
    """The Markdown text of ``blocks``."""
    out = []
    for block in blocks:
        if isinstance(block, Heading):
            out.append(f"{'#' * block.level} {block.text}\n")
        elif isinstance(block, Text):
            out.append(block.text + "\n")
        elif isinstance(block, Table):
            out.append((f"{block.caption}\n\n" if block.caption else "") + table(block.frame))
        elif isinstance(block, Figure):
            out.append(f"![{block.caption}]({block.path})\n\n*{block.caption}*\n")
    return "\n".join(out)
