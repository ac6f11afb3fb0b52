"""Run records of a session (docs/interfaces.md, session spec).

``RUNS.parquet`` has one row per run (run_id, meta fields, ``nuisance_*``, target speed,
controller names, every event); ``TRACE.parquet`` concatenates the traces behind a
``run_id`` column.  Both carry the session's provenance (``session_provenance``: the
spec's, extended with the pybullet and numpy versions and the session seed), written by
``provenance.write_table``.
``decision_row`` / ``decision_table`` extract the DART-S decisions (one row per selector
request) from run records.
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib.metadata import version
from typing import TYPE_CHECKING

import numpy as np

from sim.control.latch import GROUND_ACTIONS
from sim.run import Run
from sim.spec import RunSpec

if TYPE_CHECKING:
    import pandas as pd

SELECTOR_PREFIX = GROUND_ACTIONS["selector"].record_prefix


def run_record(run: Run, spec: RunSpec) -> dict:
    """The flat record of one run."""
    row = {"run_id": run.run_id, **spec.meta}
    row.update({f"nuisance_{k}": v for k, v in spec.nuisance.items()})
    row.update(entry_speed_target_mps=spec.entry_speed_mps, controller_action=spec.action,
               controller_airborne=spec.airborne, controller_speed_gate=spec.speed_gate)
    row.update(run.events)
    return row


def decision_row(record: Mapping) -> dict | None:
    """One row of decisions.parquet from a run record or ``Run.events`` (docs/selector.md,
    selector in the run loop): ``run_id`` (if present) and every ``selector_<key>`` item as
    ``<key>`` (the decision record, then ``realized_*``); None for a run without a selector
    request (a fixed action, or a speed-gate refusal before the selector was asked)."""
    action = record.get(f"{SELECTOR_PREFIX}action")
    if not isinstance(action, str):
        return None
    row = {"run_id": record["run_id"]} if "run_id" in record else {}
    row.update({k[len(SELECTOR_PREFIX):]: v for k, v in record.items()
                if k.startswith(SELECTOR_PREFIX)})
    return row


def decision_table(runs: pd.DataFrame) -> pd.DataFrame:
    """decisions.parquet: one row per selector request in a run table (empty if none)."""
    rows = [r for r in (decision_row(rec) for rec in runs.to_dict(orient="records"))
            if r is not None]
    import pandas as pd  # deferred: 0.6 s of a session's start (the pipeline calls this)

    return pd.DataFrame(rows)


def session_provenance(session: Mapping, spec_path: str, spec_sha256: str) -> dict:
    """The provenance of a session's tables: the spec's, plus engine versions and seed, with
    ``inputs`` naming the spec and its content hash (the link of the hash chain from the
    records to what they were asked for; the spec's own ``inputs`` stay with the spec)."""
    prov = {k: v for k, v in (session.get("provenance") or {}).items()
            if k not in ("content_sha256", "inputs")}
    prov.update(pybullet_version=version("pybullet"), numpy_version=np.__version__,
                session_seed=(session.get("session") or {}).get("seed"),
                inputs={str(spec_path): spec_sha256})
    return prov

