"""Located conditions (stage 2 of boundary location, paper Sec. V): every one is resolved
from the stage-2 lock at load (``pipeline.protocol.located``), so that a lock written under
another protocol hash, or naming an unknown condition, stops the load, not a later job."""

from pipeline.protocol import located


def check_located(protocol) -> None:
    """Resolve every located condition from the stage-2 lock now (``located.resolve``
    refuses an entry locked under another protocol hash or naming an unknown condition),
    so that a stale lock stops the load, not a later job."""
    located.resolve(protocol, protocol.stage2_selections)
