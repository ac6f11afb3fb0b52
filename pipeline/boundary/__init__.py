"""Boundary location: the stage-1 scan summary or ladder effects and the point the
preregistered selection rule picks (``selection``, re-exported here with the rule as the
protocol declares it, ``pipeline.protocol.selection_rule``), and the stage-2 lock that
fixes that pick before stage 2 runs (``stage2``)."""

from pipeline.boundary.selection import (
    LADDER_COLUMNS,
    NO_BOUNDARY,
    NO_VALLEY,
    SUMMARY_COLUMNS,
    Selection,
    ladder_effects,
    largest_success_gap,
    most_negative_effect,
    scan_summary,
    select,
    success_counts,
)
from pipeline.protocol.selection_rule import (
    ENDPOINTS,
    GRID_RULE,
    LADDER_RULE,
    RULE_KINDS,
    SelectionRule,
)

__all__ = [
    "ENDPOINTS",
    "GRID_RULE",
    "LADDER_COLUMNS",
    "LADDER_RULE",
    "NO_BOUNDARY",
    "NO_VALLEY",
    "RULE_KINDS",
    "SUMMARY_COLUMNS",
    "Selection",
    "SelectionRule",
    "ladder_effects",
    "largest_success_gap",
    "most_negative_effect",
    "scan_summary",
    "select",
    "success_counts",
]
