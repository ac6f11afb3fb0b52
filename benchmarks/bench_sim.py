"""Simulator cost on one core (targets: a run ≤ 1.5× the engine's floor and ≤ 0.05 wall s
per simulated second; docs/findings.md, the platform: cost).

Prints, for the 35°/13 m/s tabletop run with control and logging:
- the CPU of the run against the engine's floor measured in the same process: the same
  world, then the run's own recorded PyBullet calls that change the simulation replayed
  in order (efforts, external forces, forward kinematics, steps), checked to end in the
  run's final state bit for bit; and with the run's pure reads replayed too;
- wall seconds per simulated second and runs per second in one warm session (neutral and
  DART), the cost of rebuilding the world between runs, and the fresh-process cost
  (interpreter start, imports, connection and one run) measured with a subprocess.

    .venv/bin/python benchmarks/bench_sim.py [--repeats N]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import pybullet as pb

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import sim  # noqa: E402
from sim.run import start_world  # noqa: E402

RUN_SPEC = {"run_id": "bench", "entry_speed_mps": 13.0, "timeout_s": 12.0,
            "terrain": {"profile": "tabletop", "angle_deg": 35.0, "rise_m": 3.0,
                        "fillet_radius_m": 10.0, "lip_radius_m": None, "lip_arc_m": None,
                        "gap_m": 15.0, "washboard": None},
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


# -- the engine's floor: the same run's PyBullet calls replayed ------------------------------
STATE_CALLS = ("setJointMotorControlArray", "applyExternalForce", "getLinkStates",
               "stepSimulation")
"""Calls that change the simulation: the efforts, the external forces, the forward
kinematics getLinkStates(..., computeForwardKinematics=1) updates, the step."""
READ_CALLS = ("getJointStates", "getBasePositionAndOrientation", "getBaseVelocity",
              "getContactPoints")
"""The other calls a run makes per sub-step or control step (pure reads)."""


def _record(session: sim.Session, spec: dict) -> tuple[list, float, tuple]:
    """The run's PyBullet calls after the world is built, in order (name, args, kwargs),
    its simulated seconds and its final base and joint state."""
    calls: list = []
    originals = {name: getattr(pb, name) for name in STATE_CALLS + READ_CALLS}

    def recorder(name, fn):
        def call(*args, **kwargs):
            calls.append((name, args, kwargs))
            return fn(*args, **kwargs)
        return call

    for name, fn in originals.items():
        setattr(pb, name, recorder(name, fn))
    try:
        run = session.run(spec)
    finally:
        for name, fn in originals.items():
            setattr(pb, name, fn)
    return calls, run.trace.t_s.iloc[-1] + 0.01, _final_state(session.client)


def _final_state(client: int) -> tuple:
    body = pb.getBodyUniqueId(pb.getNumBodies(physicsClientId=client) - 1,
                              physicsClientId=client)       # the car: built last
    joints = range(pb.getNumJoints(body, physicsClientId=client))
    return (pb.getBasePositionAndOrientation(body, physicsClientId=client),
            pb.getBaseVelocity(body, physicsClientId=client),
            tuple(pb.getJointState(body, j, physicsClientId=client)[:2] for j in joints))


def _replay(session: sim.Session, spec: dict, calls: list, names: tuple[str, ...]) -> tuple:
    """Build the run's world, make the recorded calls named ``names`` in order; returns
    the final state."""
    start_world(session.client, session.validate(spec))
    table = {name: getattr(pb, name) for name in names}
    for name, args, kwargs in calls:
        fn = table.get(name)
        if fn is not None:
            fn(*args, **kwargs)
    return _final_state(session.client)


def floor_ratio(repeats: int) -> None:
    """CPU of the 35°/13 run (neutral + DART) against the replay of its own PyBullet calls
    in the same process, alternated ``repeats`` times (medians)."""
    spec = {**RUN_SPEC, "controller": {"action": "neutral", "airborne": "dart"}}
    with sim.Session() as session:
        calls, simulated, final = _record(session, spec)
        for names, label in ((STATE_CALLS, "floor"), (STATE_CALLS + READ_CALLS, "with reads")):
            if _replay(session, spec, calls, names) != final:
                sys.exit(f"error: the replay ({label}) did not reproduce the run bit for bit")
        cpu = {"run": [], "floor": [], "reads": []}
        for _ in range(repeats):
            t0 = time.process_time()
            session.run(spec)
            t1 = time.process_time()
            _replay(session, spec, calls, STATE_CALLS)
            t2 = time.process_time()
            _replay(session, spec, calls, STATE_CALLS + READ_CALLS)
            t3 = time.process_time()
            cpu["run"].append(t1 - t0)
            cpu["floor"].append(t2 - t1)
            cpu["reads"].append(t3 - t2)
    run, floor, reads = (statistics.median(cpu[k]) / simulated for k in ("run", "floor", "reads"))
    print(f"35°/13 neutral + DART, {simulated:.2f} simulated s, {len(calls)} PyBullet calls, "
          f"medians of {repeats}, CPU s per simulated s:")
    print(f"  run {run:.4f}; replay of its calls {floor:.4f} (the floor: efforts, forces, "
          f"forward kinematics, steps), with its reads too {reads:.4f}")
    print(f"  run / floor = {run / floor:.2f}x (target <= 1.5x); run / floor with reads = "
          f"{run / reads:.2f}x")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    print(f"pid {os.getpid()}, one core, python {sys.version.split()[0]}")
    floor_ratio(args.repeats)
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
