"""The job of rule ``session``: one session's spec built and simulated in one process.

The spec is written first (``spec.write_session_spec``: seeds and nuisance from the
protocol hash, the calibration tables a calibrated study embeds), then read back verified
and run by the simulator (``sim.session_job.run_spec_file``) in this same process, with a
PyBullet connection of its own: one Snakemake job per session, and every session a freshly
started process and physics server, so a killed run loses only the sessions in flight.
"""

from pathlib import Path

from pipeline.protocol.errors import ProtocolError
from pipeline.sessions.spec import write_session_spec
from sim.session_job import SessionInputError, run_spec_file


def run_session(protocol, study_id: str, condition_id: str, session: int, spec_out: Path,
                runs_out: Path, trace_out: Path) -> int:
    """Write the session's spec at ``spec_out``, run it, write its records at ``runs_out``
    and traces at ``trace_out``; return the number of runs."""
    write_session_spec(protocol, study_id, condition_id, session, Path(spec_out))
    try:
        return run_spec_file(spec_out, runs_out, trace_out)
    except SessionInputError as exc:
        raise ProtocolError(str(spec_out), "runs", "session spec refused by the simulator",
                            str(exc)) from exc
