"""The session spec of one (study, condition, session): the JSON a ``python -m sim``
session runs (docs/interfaces.md, session spec), with its provenance and, for a
calibrated study, the calibration tables its arms embed.

The spec records its own content hash (``provenance.write_spec``) and, in ``inputs``, the
content hash of every calibration table it embeds, so the hash chain of the results runs
from the report through the session records and their spec to the calibration runs."""

from pathlib import Path

import provenance
from pipeline.sessions import embedding, expand


def write_session_spec(protocol, study_id: str, condition_id: str, session: int,
                       out: Path) -> None:
    """Write the session spec at ``out`` (the first half of rule ``session``'s job,
    ``pipeline.sessions.job``)."""
    extra, rows = {}, None
    if study_id in protocol.calibrated_studies:
        embedded = embedding.load(protocol, study_id)
        rows, extra["calibration"], extra["inputs"] = (embedded.rows, embedded.entry,
                                                       embedded.inputs)
    prov = provenance.make(protocol, **extra)
    provenance.write_spec(Path(out), expand.session_spec(protocol, study_id, condition_id,
                                                         session, prov, rows))
