"""One session's job: read a session spec, run every run in order in one PyBullet
connection, write the run records and traces (docs/interfaces.md, session spec).

Shared by ``python -m sim`` and the pipeline's session job (``pipeline.sessions.job``),
which builds the spec in the same process first. Every run spec is validated before the
first run; a run that blows up is recorded with ``complete=false`` and the session carries
on. The tables are built as Arrow tables directly (``provenance.table_from_columns``), typed
as the DataFrames of the same rows would be, so the process does not import pandas.
"""

from __future__ import annotations

from pathlib import Path

from provenance import read_spec, table_from_columns, table_from_records, write_table
from sim.records import run_record, session_provenance
from sim.session import Session
from sim.telemetry import COLUMNS


class SessionInputError(ValueError):
    """The session spec cannot be run: not a readable spec (``provenance.ProvenanceError``
    is raised for that), no runs, an invalid run spec or a repeated ``run_id``."""


def run_spec_file(spec_path: Path | str, runs_path: Path | str, trace_path: Path | str) -> int:
    """Run the session spec at ``spec_path``; write its records at ``runs_path`` and its
    traces at ``trace_path`` (nothing written if the spec is refused). Returns the number
    of runs."""
    session_spec, spec_sha256 = read_spec(Path(spec_path))
    info = session_spec.get("session") or {}
    runs = session_spec.get("runs")
    if not isinstance(runs, list) or not runs:
        raise SessionInputError("runs: must be a non-empty list of run specs")
    with Session(info.get("nuisance")) as session:
        try:
            specs = [session.validate(r) for r in runs]
        except ValueError as exc:
            raise SessionInputError(f"invalid run spec: {exc}") from exc
        ids = [s.run_id for s in specs]
        if len(set(ids)) != len(ids):
            raise SessionInputError("runs: run_id values must be unique within a session")
        records = []
        trace: dict[str, list] = {"run_id": [], **{c: [] for c in COLUMNS}}
        for raw, spec in zip(runs, specs, strict=True):
            run = session.run_parsed(spec, raw)
            records.append(run_record(run, spec))
            rows = len(run.telemetry)
            trace["run_id"] += [run.run_id] * rows
            for name, values in run.telemetry.cols.items():
                trace[name] += values
    prov = session_provenance(session_spec, str(spec_path), spec_sha256)
    write_table(table_from_columns(trace), Path(trace_path), prov)
    write_table(table_from_records(records), Path(runs_path), prov)
    return len(records)
