"""The pipeline's own overhead: Snakemake's CPU against the CPU of the jobs it runs
(target: the scheduler ≤ 10 % of the jobs; docs/findings.md, wall times).

Runs a protocol profile (default ``default``) end to end as ``make run`` does (two
invocations, ``--cores 2``, the default workflow profile) in a temporary copy of the
repository. For each invocation the Snakemake process's own CPU (parsing the workflow,
building the DAG, scheduling, checking files) and the CPU of the jobs it started are read
from ``/proc/<pid>/stat`` once it has exited and before it is reaped (``utime + stime``
and ``cutime + cstime``: exact, no sampling). Prints both, their ratio, the wall time and
the number of jobs.

    .venv/bin/python benchmarks/bench_pipeline.py [--profile default] [--cores 2]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.workflow.conftest import make_workdir  # noqa: E402  (the workflow tests' copy)

TICKS = os.sysconf("SC_CLK_TCK")


@dataclass(frozen=True)
class Invocation:
    """One Snakemake invocation: wall seconds, its own CPU seconds, its jobs' CPU seconds,
    and the number of jobs it ran."""

    wall_s: float
    scheduler_cpu_s: float
    jobs_cpu_s: float
    jobs: int


def run_measured(cmd: list[str], cwd: Path) -> Invocation:
    """Run ``cmd``; read its own and its children's CPU from /proc when it has exited but
    is not yet reaped (``waitid`` with ``WNOWAIT``)."""
    t0 = time.perf_counter()
    log = tempfile.TemporaryFile()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
    os.waitid(os.P_PID, proc.pid, os.WEXITED | os.WNOWAIT)
    fields = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
    utime, stime, cutime, cstime = (int(f) / TICKS for f in fields[11:15])
    rc = proc.wait()
    wall = time.perf_counter() - t0
    log.seek(0)
    out = log.read().decode(errors="replace")
    if rc != 0:
        sys.exit(f"error: {' '.join(cmd)} exited {rc}:\n{out[-3000:]}")
    jobs = sum(1 for line in out.splitlines() if line.startswith("Finished jobid"))
    return Invocation(wall, utime + stime, cutime + cstime, jobs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", default="default", help="protocol profile")
    ap.add_argument("--protocol-dir", default=None,
                    help="its directory (default: tests/protocol for ci, else protocol)")
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args()
    protocol_dir = args.protocol_dir or ("tests/protocol" if args.profile == "ci" else "protocol")
    cmd = [sys.executable, "-m", "snakemake", "--workflow-profile",
           "workflow/profiles/default", "--cores", str(args.cores), "--config",
           f"protocol_profile={args.profile}", f"protocol_dir={protocol_dir}"]
    with tempfile.TemporaryDirectory(prefix="dart-s-bench-") as tmp:
        work = make_workdir(Path(tmp))
        runs = [run_measured(cmd, work) for _ in range(2)]     # as make run: two invocations
    wall = sum(r.wall_s for r in runs)
    scheduler = sum(r.scheduler_cpu_s for r in runs)
    jobs_cpu = sum(r.jobs_cpu_s for r in runs)
    print(f"profile {args.profile}, {args.cores} cores, two invocations as make run: "
          f"{sum(r.jobs for r in runs)} jobs, {wall:.1f} s wall")
    for i, r in enumerate(runs, 1):
        print(f"  invocation {i}: {r.jobs} jobs, {r.wall_s:.1f} s wall, Snakemake "
              f"{r.scheduler_cpu_s:.1f} CPU s, its jobs {r.jobs_cpu_s:.1f} CPU s")
    print(f"scheduler CPU / jobs' CPU = {scheduler:.1f} / {jobs_cpu:.1f} s = "
          f"{scheduler / jobs_cpu:.1%} (target <= 10 %)")


if __name__ == "__main__":
    main()
