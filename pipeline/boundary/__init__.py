"""Boundary location: the stage-1 scan summary or ladder effects and the point the
preregistered selection rule picks (``selection``, re-exported here), and the stage-2 lock
that fixes that pick before stage 2 runs (``stage2``)."""

from pipeline.boundary.selection import (
    ENDPOINTS,
    GRID_RULE,
    LADDER_COLUMNS,
    LADDER_RULE,
    NO_BOUNDARY,
    NO_VALLEY,
    RULE_KINDS,
    SUMMARY_COLUMNS,
    Selection,
    SelectionRule,
    design_points,
    ladder_effects,
    largest_success_gap,
    most_negative_effect,
    scan_summary,
    select,
    success_counts,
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
    "design_points",
    "ladder_effects",
    "largest_success_gap",
    "most_negative_effect",
    "scan_summary",
    "select",
    "success_counts",
]
