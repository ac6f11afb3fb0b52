"""Simulator cost on one core (goal ≤ 0.05 wall s per simulated second;
docs/findings.md, the platform: cost).

Prints, for the 35°/13 m/s tabletop run with control and logging (neutral and DART):
wall seconds per simulated second and runs per second in one warm session, the cost of
rebuilding the world between runs, and the fresh-process cost (interpreter start, imports,
connection and one run) measured with a subprocess.

    .venv/bin/python benchmarks/bench_sim.py [--repeats N]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import sim  # noqa: E402

RUN_SPEC = {"run_id": "bench", "entry_speed_mps": 13.0, "timeout_s": 12.0,
            "terrain": {"profile": "tabletop", "angle_deg": 35.0, "rise_m": 3.0,
                        "fillet_radius_m": 10.0, "lip_radius_m": None, "lip_arc_m": None,
                        "runup_m": 50.0, "gap_m": 15.0, "washboard": None},
            "controller": {"action": "neutral", "airborne": "none"}}


def _warm(session: sim.Session, spec: dict, repeats: int) -> tuple[float, float]:
    """Wall and simulated seconds over ``repeats`` runs after one warm-up run."""
    session.run(spec)
    wall = simulated = 0.0
    for _ in range(repeats):
        t0 = time.perf_counter()
        run = session.run(spec)
        wall += time.perf_counter() - t0
        simulated += run.trace.t_s.iloc[-1] + 0.01
    return wall, simulated


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    print(f"pid {os.getpid()}, one core, python {sys.version.split()[0]}")
    with sim.Session() as session:
        for airborne in ("none", "dart"):
            spec = {**RUN_SPEC, "controller": {"action": "neutral", "airborne": airborne}}
            wall, simulated = _warm(session, spec, args.repeats)
            print(f"35°/13 neutral + airborne={airborne}: "
                  f"{wall / simulated:.4f} wall s per simulated s, "
                  f"{args.repeats / wall:.2f} runs/s ({simulated / args.repeats:.2f} s runs)")
        flat = {**RUN_SPEC, "terrain": {"profile": "flat"}, "entry_speed_mps": 0.0,
                "timeout_s": 0.01}
        session.run(flat)
        t0 = time.perf_counter()
        for _ in range(20):
            session.run(flat)
        print(f"world rebuild (resetSimulation + build + 2 steps): "
              f"{(time.perf_counter() - t0) / 20 * 1e3:.1f} ms")
        per_sim_s, _ = _warm(session, RUN_SPEC, 1)
    code = "import json, sys, sim; sim.simulate(json.loads(sys.argv[1]))"
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", code, json.dumps(RUN_SPEC)], cwd=ROOT, check=True,
                   capture_output=True)
    total = time.perf_counter() - t0
    print(f"fresh process with one run: {total:.2f} s; minus a warm run ({per_sim_s:.2f} s): "
          f"{total - per_sim_s:.2f} s process start, imports and connection")


if __name__ == "__main__":
    main()
