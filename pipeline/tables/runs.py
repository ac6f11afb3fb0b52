"""Per-study run table (endpoints) and effects table, from session outputs.

``analysis`` is imported inside the functions that use it, so that the many small
spec jobs (``python -m pipeline spec``) do not pay for importing the statistics stack.
"""

from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow.parquet as pq

import provenance
from analysis.endpoints import empty_trace_endpoints, run_endpoints
from pipeline import layout
from pipeline.protocol import located
from pipeline.protocol.errors import ProtocolError

SORT_KEYS = ["condition", "session", "pair", "order"]
EMPTY_EFFECTS_COLUMNS = ("id", "family", "status", "condition", "arm_a", "arm_b", "endpoint",
                         "alternative")


def endpoint_params(protocol) -> dict[str, Any]:
    """``params`` of ``analysis.endpoints.run_endpoints``: endpoints.yaml + timebase_rtol."""
    return {**protocol.endpoints, "timebase_rtol": protocol.analysis["timebase_rtol"]}


def check_same_protocol(path: Path, protocol) -> dict[str, Any]:
    """Refuse an input whose provenance names another protocol hash; return it."""
    prov = provenance.read_provenance(path)
    found = prov.get("protocol_sha256")
    if found != protocol.sha256:
        raise ProtocolError(str(path), "dart_s.provenance.protocol_sha256",
                            "data collected under another protocol",
                            f"{found} != frozen {protocol.sha256} (profile "
                            f"{protocol.profile}); rerun the session")
    return prov


def _is_true(value: Any) -> bool:
    """True for a true bool/1; false for false, 0, None and NaN."""
    return value is not None and not pd.isna(value) and bool(value)


def gate_flags(row: dict[str, Any]) -> dict[str, bool]:
    """Per-run integrity flags the contrast gates use (SPEC §8)."""
    return {"gate_timebase_ok": _is_true(row["timebase_ok"]),
            "gate_window_complete": _is_true(row["window_complete"]),
            "gate_hard_limit_ok": not _is_true(row["wheel_over_221_2"])}


def run_table(protocol, study_id: str) -> tuple[pd.DataFrame, dict[str, Any]]:
    """One row per run of the study: record, endpoints, gate flags; and the session seeds,
    endpoint params and the ``calibration`` provenance entry of every session (None for a
    study without a selector) by session runs path.

    Where sim's run record and ``run_endpoints`` share a name (``takeoff_v_mps``,
    ``first_contact_pitch_rad``, ...), the endpoint (computed from the trace) keeps the
    name and the record's value is kept beside it as ``sim_<name>``.
    """
    study = protocol.studies[study_id]
    params = endpoint_params(protocol)
    rows, seeds, calibrations = [], {}, {}
    for condition, session in layout.sessions_of(study):
        keys = {"study": study_id, "condition": condition, "session": session}
        runs_path = Path(layout.SESSION_RUNS.format(**keys))
        trace_path = Path(layout.SESSION_TRACE.format(**keys))
        prov = check_same_protocol(runs_path, protocol)
        check_same_protocol(trace_path, protocol)
        seeds[f"{condition}/{session}"] = prov.get("seeds", {}).get("session_seed")
        calibrations[str(runs_path)] = prov.get("calibration")
        records = pq.read_table(runs_path).to_pandas()
        traces = pq.read_table(trace_path).to_pandas()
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
    return frame, {"session_seeds": seeds, "endpoint_params": params,
                   "calibration": calibrations}


def effects_table(protocol, study_id: str, runs: pd.DataFrame) -> pd.DataFrame:
    """``analysis.contrasts.contrast_table`` over the study's preregistered contrasts.

    A study without contrasts (e.g. the descriptive static-authority study) gets an
    effects table with the contrast-spec columns and no rows.
    """
    # deferred: analysis.contrasts loads scipy (~1.3 s); only the effects jobs need it
    from analysis.contrasts import contrast_table

    specs = protocol.contrasts(study_id)
    if not specs:
        return pd.DataFrame(columns=list(EMPTY_EFFECTS_COLUMNS))
    boot = protocol.analysis["bootstrap"]
    return contrast_table(runs, specs, alpha=protocol.analysis["alpha"],
                          n_resamples=boot["n_resamples"], seed=boot["seed"],
                          not_run=not_run_contrasts(protocol, study_id, specs))


def cross_study_effects_table(protocol, family_id: str,
                              runs: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """``analysis.contrasts.cross_study_table`` over one cross-study family's contrasts,
    from the run tables of its studies (``runs``: study -> run table)."""
    from analysis.contrasts import cross_study_table  # deferred: scipy, as above

    boot = protocol.analysis["bootstrap"]
    return cross_study_table(runs, protocol.cross_study_contrasts(family_id),
                             alpha=protocol.analysis["alpha"],
                             n_resamples=boot["n_resamples"], seed=boot["seed"])


def not_run_contrasts(protocol, study_id: str, specs: list[dict]) -> dict[str, str]:
    """Contrast id -> reason, for the contrasts at (or, condition-weighted, over) a located
    condition whose stage 1 chose no point (``pipeline.located``). A pending located
    condition is refused: its stage 1 must be locked before the study is analysed."""
    states = located.of_study(protocol.located, study_id)
    out = {}
    for spec in specs:
        for condition in spec.get("conditions") or [spec["condition"]]:
            state = states.get(condition)
            if state is None or state.status == located.RESOLVED:
                continue
            if state.status == located.PENDING:
                raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"),
                                    f"conditions.{condition}", "located condition pending",
                                    f"{state.reason}; run the boundary step of "
                                    f"'{state.source}' first")
            out.setdefault(spec["id"], f"located from '{state.source}': {state.reason}")
    return out


def located_provenance(protocol, study_id: str) -> dict[str, Any]:
    """The ``located`` provenance entry of a study with located conditions (empty dict
    otherwise): per located condition, its source, status, reason, the chosen stage-1
    condition and the stage-1 records hash the stage-2 lock holds."""
    states = located.of_study(protocol.located, study_id)
    return {"located": {c: s.as_record() for c, s in sorted(states.items())}} if states else {}
