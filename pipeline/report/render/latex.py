"""LaTeX tables of the report (results/report/tables/*.tex, booktabs)."""

from pathlib import Path

import pandas as pd

import provenance
from pipeline.report.render.document import text_frame

#: tables wider than this many columns are scaled to the text width (needs graphicx)
WIDE_COLUMNS = 8


def tabular(frame: pd.DataFrame, caption: str, label: str) -> str:
    """A ``table`` environment of every row of ``frame`` (cell text as in report.md)."""
    cells = text_frame(frame) if not frame.empty else frame.astype(str)
    text = cells.to_latex(index=False, escape=True, caption=caption, label=f"tab:{label}",
                          position="htbp", column_format="l" * len(frame.columns))
    if len(frame.columns) > WIDE_COLUMNS:
        text = text.replace("\\begin{tabular}", "\\resizebox{\\textwidth}{!}{\\begin{tabular}")
        text = text.replace("\\end{tabular}", "\\end{tabular}}")
    return text


def write(frame: pd.DataFrame, directory: Path, name: str, caption: str) -> Path:
    """Write ``tables/<name>.tex``; return its path."""
    path = Path(directory) / f"{name}.tex"
    provenance.atomic_write_bytes(path, tabular(frame, caption, name).encode("utf-8"))
    return path
