"""The report as a list of blocks: one document model, rendered to Markdown and to HTML
alike (``markdown.render``, ``html.render``), its tables also to LaTeX (``latex``).

Blocks: :class:`Heading` (with an anchor), :class:`Text`, :class:`Table` (cells may be
:class:`Badge` or :class:`Link`), :class:`Figure`, :class:`Disclosure` (a short text
with the whole one behind it) and :class:`Contents` (the table of contents, filled from
the headings by :func:`with_contents`). Every number of the report is a cell or a text
of these blocks, so the two renderings cannot disagree.
"""

import json
import math
import re
from dataclasses import dataclass, field, replace
from typing import Any

import pandas as pd


def slug(text: str) -> str:
    """An anchor made of ``text``: lower case, runs of other characters as one ``-``."""
    return re.sub(r"[^a-z0-9_]+", "-", text.lower()).strip("-") or "section"


@dataclass(frozen=True)
class Heading:
    """A section heading; ``anchor`` is its id (:func:`slug` of the text if empty)."""

    level: int
    text: str
    anchor: str = ""

    @property
    def id(self) -> str:
        return self.anchor or slug(self.text)


@dataclass(frozen=True)
class Text:
    """A paragraph; `backticks` mark code, **double stars** bold."""

    text: str


TONES = ("pass", "fail", "info", "none")
"""Badge tones: pass (green), fail (red), info (blue: descriptive), none (grey: not run,
not applicable)."""


@dataclass(frozen=True)
class Badge:
    """A coloured label in a table cell (a verdict, a gate); ``note`` is its tooltip in
    HTML and follows it in brackets in Markdown and LaTeX."""

    text: str
    tone: str = "none"
    note: str = ""

    def __post_init__(self):
        if self.tone not in TONES:
            raise ValueError(f"badge tone must be one of {TONES}, got {self.tone!r}")

    def __str__(self) -> str:
        return f"{self.text} ({self.note})" if self.note else self.text


@dataclass(frozen=True)
class Link:
    """A link in a table cell to an anchor of the report (``#id``)."""

    text: str
    href: str

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class Table:
    """A table; ``anchor`` is its id (none if empty). ``wide`` tables are set in small
    type at the page width, their cells wrapped (no sideways scrolling)."""

    frame: pd.DataFrame
    caption: str = ""
    anchor: str = ""
    wide: bool = False


@dataclass(frozen=True)
class Figure:
    """A PNG under the report directory (``path`` relative to it) and its caption."""

    path: str
    caption: str
    anchor: str = ""


@dataclass(frozen=True)
class Disclosure:
    """``summary`` shown, ``text`` behind it (HTML ``<details>``)."""

    summary: str
    text: str


@dataclass(frozen=True)
class Contents:
    """The table of contents: (level, text, anchor) of the headings it lists."""

    entries: tuple[tuple[int, str, str], ...] = field(default_factory=tuple)


Block = Heading | Text | Table | Figure | Disclosure | Contents


def with_contents(blocks: list[Block], levels: tuple[int, ...] = (2,)) -> list[Block]:
    """``blocks`` with every :class:`Contents` filled with the headings of ``levels``."""
    entries = tuple((b.level, b.text, b.id) for b in blocks
                    if isinstance(b, Heading) and b.level in levels)
    return [replace(b, entries=entries) if isinstance(b, Contents) else b for b in blocks]


def demoted(blocks: list[Block], by: int = 1) -> list[Block]:
    """``blocks`` with every heading ``by`` levels lower (a section moved under another)."""
    return [replace(b, level=b.level + by) if isinstance(b, Heading) else b for b in blocks]


def first_sentence(text: str) -> str:
    """The first sentence of ``text`` (up to the first '. ' or the end)."""
    text = " ".join(str(text).split())
    head, sep, _ = text.partition(". ")
    return head + "." if sep else text


def cell(value: Any) -> str:
    """Table cell text: floats to 4 significant digits; missing values empty; a badge or a
    link as its text."""
    if isinstance(value, Badge | Link):
        return str(value)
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
