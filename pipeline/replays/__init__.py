"""Replays: side-view strips of runs a profile names, re-simulated from their session
specs and checked against the recorded events (``strips``, re-exported here)."""

from pipeline.replays.strips import (
    caption,
    entries,
    find,
    path_of,
    recorded_events,
    render,
)

__all__ = [
    "caption",
    "entries",
    "find",
    "path_of",
    "recorded_events",
    "render",
]
