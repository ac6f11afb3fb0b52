"""The calibration stage: the selector's tables (calmap, outcome, baseline) from a
calibration study's run table (``selector_tables``, re-exported here) and the DART speed
gate's table (``gatetable``)."""

from pipeline.calibration.selector_tables import (
    POINT_COLUMNS,
    TABLES,
    build,
    calibration_runs,
    digest,
    records,
    write_tables,
)

__all__ = [
    "POINT_COLUMNS",
    "TABLES",
    "build",
    "calibration_runs",
    "digest",
    "records",
    "write_tables",
]
