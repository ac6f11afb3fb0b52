"""The pipeline's own overhead: the whole DAG versus the sessions it runs.

Runs a protocol profile (default ``ci``) end to end with Snakemake on one core in a
temporary copy of the repository, then re-runs every session process of that DAG by
itself on the same specs. Prints runs per second of the DAG and of the bare sessions,
simulated seconds per wall second, and the overhead the pipeline adds (Snakemake start
and scheduling, spec jobs, protocol check, run tables, effects, report) in seconds and as
a share of the DAG's wall time.

    .venv/bin/python benchmarks/bench_pipeline.py [--profile ci]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.workflow.conftest import make_workdir  # noqa: E402  (the workflow tests' copy)


def _timed(cmd: list[str], cwd: Path) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", default="ci", help="protocol profile")
    ap.add_argument("--protocol-dir", default=None,
                    help="its directory (default: tests/protocol for ci, else protocol)")
    args = ap.parse_args()
    protocol_dir = args.protocol_dir or ("tests/protocol" if args.profile == "ci" else "protocol")
    with tempfile.TemporaryDirectory(prefix="dart-s-bench-") as tmp:
        work = make_workdir(Path(tmp))
        dag_wall = _timed([sys.executable, "-m", "snakemake", "--workflow-profile",
                           "workflow/profiles/default", "--cores", "1", "--config",
                           f"protocol_profile={args.profile}", f"protocol_dir={protocol_dir}"],
                          work)
        specs = sorted((work / "results" / "specs").rglob("*.json"))
        session_wall, runs, simulated = 0.0, 0, 0.0
        for i, spec in enumerate(specs):
            out = work / "bench" / str(i)
            out.mkdir(parents=True)
            session_wall += _timed([sys.executable, "-m", "sim", str(spec), "--runs",
                                    str(out / "runs.parquet"), "--trace",
                                    str(out / "trace.parquet")], work)
            runs += pq.read_metadata(out / "runs.parquet").num_rows
            trace = pq.read_table(out / "trace.parquet", columns=["run_id", "t_s"]).to_pandas()
            simulated += float(trace.groupby("run_id").t_s.max().sum())
    overhead = dag_wall - session_wall
    print(f"profile {args.profile}: {len(specs)} sessions, {runs} runs, "
          f"{simulated:.1f} simulated s, one core")
    print(f"DAG end to end: {dag_wall:.1f} s wall, {runs / dag_wall:.2f} runs/s")
    print(f"sessions alone: {session_wall:.1f} s wall, {runs / session_wall:.2f} runs/s, "
          f"{session_wall / max(simulated, 1e-9):.3f} wall s per simulated s "
          f"(process start and imports included)")
    print(f"pipeline overhead: {overhead:.1f} s ({overhead / dag_wall:.0%} of the DAG's wall)")


if __name__ == "__main__":
    main()
