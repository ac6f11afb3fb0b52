"""The session spec of one (study, condition, session): the JSON a ``python -m sim``
session runs (docs/interfaces.md, session spec), with its provenance and, for a
calibrated study, the calibration tables its arms embed."""

from pathlib import Path

import provenance
from pipeline.sessions import embedding, expand


def write_session_spec(protocol, study_id: str, condition_id: str, session: int,
                       out: Path) -> None:
    """The job of rule ``session_spec``."""
    extra, rows = {}, None
    if study_id in protocol.calibrated_studies:
        rows, extra["calibration"] = embedding.load(protocol, study_id)
    prov = provenance.make(protocol, **extra)
    provenance.write_json(Path(out), expand.session_spec(protocol, study_id, condition_id,
                                                         session, prov, rows))
