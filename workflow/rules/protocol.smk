"""Protocol stage, at parse time: validate, freeze check, design check, stamp; then the
code stamps and the packages' bytecode (common.smk), once the protocol passed.

The checks run whenever the workflow is parsed (also for a dry run and on every
cluster node), so an edited but not re-frozen protocol is refused before any job
starts. The stamp results/protocol/<profile>.check.json (profile, hash, per-file hashes,
design rows) is an input of every data job; it is rewritten only when it records
another hash, i.e. after a re-freeze (or a revert to an earlier freeze), which makes
the whole DAG rerun by modification time. Touching or reformatting a protocol file
without changing its content reruns nothing. The stamp is written here, not by a rule,
so that this does not depend on Snakemake's metadata in .snakemake/ (a missing
intermediate file is not regenerated while its downstream outputs look up to date).
"""

from snakemake.exceptions import WorkflowError

from pipeline.protocol import freeze
from pipeline.protocol.errors import ProtocolError

try:
    PROTOCOL = freeze.load_frozen(PROFILE, PROTOCOL_DIR, stage2_lock=layout.STAGE2_LOCK)
except ProtocolError as exc:
    raise WorkflowError(f"protocol refused: {exc}") from None
freeze.refresh_stamp(PROTOCOL, CHECK)
CODE = {name: code_stamp(name) for name in CODE_SETS}
compile_packages()


wildcard_constraints:
    study="|".join(PROTOCOL.studies),
    condition=ID_PATTERN,
    session="[0-9]+",
