"""The report as a list of blocks, rendered to Markdown and to HTML alike."""

import json
import math
from dataclasses import dataclass
from typing import Any

import pandas as pd


@dataclass(frozen=True)
class Heading:
    level: int
    text: str


@dataclass(frozen=True)
class Text:
    """A paragraph; `backticks` mark code."""

    text: str


@dataclass(frozen=True)
class Table:
    frame: pd.DataFrame
    caption: str = ""


@dataclass(frozen=True)
class Figure:
    """A PNG under the report directory (``path`` relative to it) and its caption."""

    path: str
    caption: str


Block = Heading | Text | Table | Figure


def cell(value: Any) -> str:
    """Table cell text: floats to 4 significant digits; missing values empty."""
    if isinstance(value, list | tuple | dict):
        return json.dumps(value, sort_keys=True, default=str)
    if value is None or value is pd.NA or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def text_frame(frame: pd.DataFrame) -> pd.DataFrame:
    """``frame`` with every value replaced by its cell text."""
    return frame.apply(lambda column: column.map(cell)).astype(str)
