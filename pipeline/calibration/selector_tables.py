"""Calibration tables: calmap.parquet, outcome.parquet and baseline.parquet of a calibration
study, from its run table (docs/selector.md, CalMap, outcome table, baseline table and
calibration).

A calibration point is (ramp-profile class, designed ramp angle in degrees, commanded entry
speed in m/s): the class of the condition's terrain profile (the study's
``calibration.profile_classes``), the resolved terrain's ``angle_deg`` and the condition's
``entry_speed_mps`` (recorded as ``entry_speed_target_mps``; the pair-level speed offset is
nuisance, not a coordinate). ``sim.control`` is imported inside the builder, so that the
protocol checks do not import the simulator.
"""

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

import provenance
from pipeline import layout
from pipeline.protocol.canonical import sha256_of
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.points import POINT_COLUMNS, calibration_points
from pipeline.tables.runs import inherited_provenance, input_hashes, read_input

TABLES = layout.SELECTOR_TABLES
"""The tables a calibration study yields, in build order."""


def calibration_runs(protocol, study_id: str, runs: pd.DataFrame) -> tuple[pd.DataFrame, int]:
    """The run-table rows the builders take, and how many were excluded.

    Adds ``profile_class``, ``angle_deg``, ``speed_mps`` (from the condition) and ``action``
    (= ``controller_action``: neutral for the DART arm, the preset id otherwise). Runs that
    fail the time-base check are excluded (excluded from analysis and counted, as in
    every contrast);
    the pair of an excluded run then lacks an arm and drops out of the paired tables.
    """
    keyed = runs.copy()
    table = pd.DataFrame.from_dict(calibration_points(protocol, study_id), orient="index")
    for column in POINT_COLUMNS:
        keyed[column] = keyed["condition"].map(table[column])
    keyed["action"] = keyed["controller_action"]
    kept = keyed[keyed["gate_timebase_ok"].astype(bool)].reset_index(drop=True)
    return kept, len(keyed) - len(kept)


def build(protocol, study_id: str, runs: pd.DataFrame, table: str) -> pd.DataFrame:
    """One calibration table (``TABLES``) from the calibration runs of ``calibration_runs``.

    CalMap and baseline are built with their default query parameters (a query's support
    comes from the run spec, docs/selector.md, selector in the run loop); the outcome table
    with the study's ``calibration.outcome_rule``, which travels in its rows.
    """
    # deferred: sim loads PyBullet (~0.8 s); every pipeline command imports this module
    from sim.control.baseline import BaselineTable
    from sim.control.calmap import CalMap
    from sim.control.outcome import OutcomeParams, OutcomeRule, OutcomeTable

    rule = OutcomeRule(**protocol.studies[study_id].calibration.outcome_rule)
    builders = {
        "calmap": lambda: CalMap.from_calibration(runs),
        "outcome": lambda: OutcomeTable.from_calibration(runs, OutcomeParams(rule=rule)),
        "baseline": lambda: BaselineTable.from_calibration(runs),
    }
    return builders[table]().to_frame()


def records(frame: pd.DataFrame) -> list[dict[str, Any]]:
    """Rows as JSON-safe mappings (numpy scalars to Python), the embedded form."""
    return [{k: (v.item() if isinstance(v, np.generic) else v) for k, v in row.items()}
            for row in frame.to_dict(orient="records")]


def digest(frame: pd.DataFrame) -> str:
    """Content hash of a table: SHA-256 of the canonical JSON of its rows (the
    ``pipeline.canonical`` form), independent of file layout and Parquet metadata."""
    return sha256_of(records(frame))


def write_tables(protocol, study_id: str, runs_path: Path, outs: Mapping[str, Path]) -> None:
    """The job of rule ``calibration_tables``: every table of ``TABLES`` of a calibration
    study at ``outs[table]``, each with its content hash and the study's calibration block
    in its provenance."""
    if study_id not in protocol.calibration_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"), "calibration",
                            "not a calibration study", f"'{study_id}'")
    frame, prov = read_input(Path(runs_path), protocol)
    runs, excluded = calibration_runs(protocol, study_id, frame)
    for table in TABLES:
        frame = build(protocol, study_id, runs, table)
        provenance.write_table(frame, outs[table], provenance.make(
            protocol, study=study_id, **inherited_provenance(prov), table=table,
            inputs=input_hashes([(runs_path, prov)]),
            table_sha256=digest(frame), runs_used=len(runs), runs_excluded_timebase=excluded,
            **protocol.studies[study_id].calibration.as_record()))
