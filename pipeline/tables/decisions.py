"""The decisions table of a selector study (results/<study>/decisions.parquet): one row
per DART-S selector request in its run table (docs/selector.md, decision record)."""

from pathlib import Path

import provenance
from pipeline.protocol.errors import ProtocolError
from pipeline.tables.runs import inherited_provenance, input_hashes, read_input


def write_decisions(protocol, study_id: str, runs_path: Path, out: Path) -> None:
    """The job of rule ``decisions``."""
    from sim.records import decision_table  # deferred: sim loads PyBullet; only this job

    if study_id not in protocol.selector_studies:
        raise ProtocolError(protocol.path(f"studies/{study_id}.yaml"), "calibrated_by",
                            "not a selector study", f"'{study_id}' has no selector arm")
    runs, prov = read_input(Path(runs_path), protocol)
    provenance.write_table(decision_table(runs), out, provenance.make(
        protocol, study=study_id, **inherited_provenance(prov),
        inputs=input_hashes([(runs_path, prov)])))
