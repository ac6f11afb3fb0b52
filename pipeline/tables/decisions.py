"""The decisions table of a selector study (results/<study>/decisions.parquet): one row
per DART-S selector request in its run table (docs/selector.md, decision record)."""

from pathlib import Path

import pyarrow.parquet as pq

import provenance
from pipeline.protocol.errors import ProtocolError
from pipeline.tables.runs import check_same_protocol, inherited_provenance


def write_decisions(protocol, study_id: str, runs_path: Path, out: Path) -> None:
    """The job of rule ``decisions``."""
    from sim.records import decision_table  # deferred: sim loads PyBullet; only this job

    if study_id not in protocol.selector_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"), "calibrated_by",
                            "not a selector study", f"'{study_id}' has no selector arm")
    prov = check_same_protocol(Path(runs_path), protocol)
    frame = decision_table(pq.read_table(runs_path).to_pandas())
    provenance.write_table(frame, out, provenance.make(protocol, study=study_id,
                                                       **inherited_provenance(prov)))
