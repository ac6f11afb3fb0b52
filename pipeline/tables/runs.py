"""The run table of a study (results/<study>/runs.parquet): every session's run records
with the endpoints computed from their traces and the integrity flags the contrast gates
use (docs/interfaces.md, run table; docs/statistics.md, endpoints and gates)."""

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

import provenance
from analysis.endpoints import empty_trace_endpoints, run_endpoints
from pipeline import layout
from pipeline.protocol import located
from pipeline.protocol.errors import ProtocolError

SORT_KEYS = ["condition", "session", "pair", "order"]


def endpoint_params(protocol) -> dict[str, Any]:
    """``params`` of ``analysis.endpoints.run_endpoints``: endpoints.yaml + timebase_rtol."""
    return {**protocol.endpoints, "timebase_rtol": protocol.analysis["timebase_rtol"]}


def check_same_protocol(path: Path, protocol, prov: dict[str, Any] | None = None
                        ) -> dict[str, Any]:
    """Refuse an input whose provenance (read from ``path`` unless given) names another
    protocol hash; return the provenance."""
    prov = provenance.read_provenance(path) if prov is None else prov
    found = prov.get("protocol_sha256")
    if found != protocol.sha256:
        raise ProtocolError(str(path), "dart_s.provenance.protocol_sha256",
                            "data collected under another protocol",
                            f"{found} != frozen {protocol.sha256} (profile "
                            f"{protocol.profile}); rerun the session")
    return prov


def read_input(path: Path, protocol) -> tuple[pd.DataFrame, dict[str, Any]]:
    """An input table of a job and its provenance: its records verified against the content
    hash its writer recorded (``provenance.read_table``), and refused if it was made under
    another protocol."""
    frame, prov = provenance.read_frame(Path(path))
    return frame, check_same_protocol(Path(path), protocol, prov)


def input_hashes(paths_and_provs) -> dict[str, str]:
    """``inputs`` provenance entry: path -> content hash of every table a job read, so each
    output names exactly the records it was made from (the hash chain of the results)."""
    return {str(path): prov[provenance.CONTENT_KEY] for path, prov in paths_and_provs}


def _is_true(value: Any) -> bool:
    """True for a true bool/1; false for false, 0, None and NaN."""
    return value is not None and not pd.isna(value) and bool(value)


def gate_flags(row: dict[str, Any]) -> dict[str, bool]:
    """Per-run integrity flags the contrast gates use: the ballistic time-base check, a
    complete post-touchdown window, no wheel beyond the 221.2 rad/s hard limit (paper
    Sec. IV; docs/statistics.md, gates)."""
    return {"gate_timebase_ok": _is_true(row["timebase_ok"]),
            "gate_window_complete": _is_true(row["window_complete"]),
            "gate_hard_limit_ok": not _is_true(row["wheel_over_221_2"])}


@dataclass(frozen=True)
class RunTable:
    """A study's run table and what its provenance records: the session seeds by
    ``condition/session``, the endpoint params, and the ``calibration`` provenance entry
    of every session's records by path (None for a study without a calibration), and the
    content hash of every session table read (``inputs``)."""

    frame: pd.DataFrame
    session_seeds: dict[str, int | None]
    endpoint_params: dict[str, Any]
    calibrations: dict[str, Any]
    inputs: dict[str, str]


def run_table(protocol, study_id: str) -> RunTable:
    """One row per run of the study: record, endpoints, gate flags (``RunTable``).

    Where sim's run record and ``run_endpoints`` share a name (``takeoff_v_mps``,
    ``first_contact_pitch_rad``, ...), the endpoint (computed from the trace) keeps the
    name and the record's value is kept beside it as ``sim_<name>``.
    """
    study = protocol.studies[study_id]
    params = endpoint_params(protocol)
    rows, seeds, calibrations, inputs = [], {}, {}, []
    for condition, session in layout.sessions_of(study):
        keys = {"study": study_id, "condition": condition, "session": session}
        runs_path = Path(layout.SESSION_RUNS.format(**keys))
        trace_path = Path(layout.SESSION_TRACE.format(**keys))
        records, prov = read_input(runs_path, protocol)
        traces, trace_prov = read_input(trace_path, protocol)
        inputs += [(runs_path, prov), (trace_path, trace_prov)]
        seeds[f"{condition}/{session}"] = prov.get("seeds", {}).get("session_seed")
        calibrations[str(runs_path)] = prov.get("calibration")
        by_run = {rid: t.drop(columns="run_id").reset_index(drop=True)
                  for rid, t in traces.groupby("run_id", sort=False)}
        for record in records.to_dict("records"):
            trace = by_run.get(record["run_id"])
            # a run that left no trace row is an endpoint failure, never an exclusion
            endpoints = (empty_trace_endpoints() if trace is None or trace.empty
                         else run_endpoints(trace, record, params))
            row = {**{(f"sim_{k}" if k in endpoints else k): v for k, v in record.items()},
                   **endpoints}
            rows.append({**row, **gate_flags(row)})
    frame = pd.DataFrame(rows).sort_values(SORT_KEYS, kind="stable").reset_index(drop=True)
    return RunTable(frame, seeds, params, calibrations, input_hashes(inputs))


def located_provenance(protocol, study_id: str) -> dict[str, Any]:
    """The ``located`` provenance entry of a study with located conditions (empty dict
    otherwise): per located condition, its source, status, reason, the chosen stage-1
    condition and the stage-1 records hash the stage-2 lock holds."""
    states = located.of_study(protocol.located, study_id)
    return {"located": {c: s.as_record() for c, s in sorted(states.items())}} if states else {}


def inherited_provenance(prov: dict[str, Any]) -> dict[str, Any]:
    """Provenance items an output inherits from its input table: the session seeds and,
    for a calibrated study, the calibration tables' hashes."""
    return {k: prov[k] for k in ("session_seeds", "calibration") if k in prov}


def write_run_table(protocol, study_id: str, out: Path) -> None:
    """The job of rule ``run_table``: results/<study>/runs.parquet with its provenance
    (seeds, endpoint params, the calibration the sessions embedded, located conditions);
    sessions built from other calibration tables than the current ones are refused."""
    # deferred: pipeline.sessions.embedding imports this module (an import cycle otherwise)
    from pipeline.sessions import embedding

    table = run_table(protocol, study_id)
    extra: dict[str, Any] = {"session_seeds": table.session_seeds,
                             "endpoint_params": table.endpoint_params,
                             "inputs": table.inputs}
    if study_id in protocol.calibrated_studies:
        extra["calibration"] = embedding.check_sessions(protocol, study_id,
                                                        table.calibrations)
    provenance.write_table(table.frame, out, provenance.make(
        protocol, study=study_id, **extra, **located_provenance(protocol, study_id)))
