"""How long before its latch point a run must start for the approach to have settled
(docs/platform.md, run phases: the start; ``approach.settle_s`` in protocol/vehicle.yaml).

The car is placed at static ride height, already rolling at its target speed; the speed
law then holds the target, and the placement's small transient (pitch, pitch rate,
strokes, speed) decays. Two parts, on the 35° tabletop at 9, 13, 16 and 19.5 m/s:

1. **Settling** (the criterion). One run per speed from far back (5 s before the latch
   point), no nuisance: the time after the start from which the transient stays below 5 %
   of the run-to-run SD (part 2's reference draws) of the takeoff endpoint it feeds:
   |pitch − settled pitch| against the takeoff-pitch SD, |pitch rate| against the
   takeoff-pitch-rate SD, |speed − settled speed| against the entry-speed SD. The
   transient decays in time, so the start is a time at the target speed before the latch
   point: the protocol's ``settle_s`` is the smallest candidate (0.25, 0.5, 0.75, 1, 1.5,
   2 s) at or above the longest settling time over the speeds.
2. **Endpoints** (reported). Three arms (neutral, neutral + DART, static preset + DART),
   each with the same six nuisance draws of the standard model (protocol/noise.yaml),
   starting each candidate time before the latch point and, as the reference, 50 m
   before the fillet (the run-up before this study). For each endpoint (entry speed at
   the latch, takeoff speed, pitch and pitch rate, first-contact pitch): the paired
   difference from the reference, its mean (the shift of the mean) and its largest
   absolute value, in reference SDs.

A paired comparison of endpoints was the criterion first fixed for this study (at every
speed, arm and endpoint, |mean paired difference| ≤ 0.1 SD and every paired difference
≤ 0.25 SD; printed as "paired criterion"); it failed
at every distance, 15 m included, because moving the start moves where the 10 ms control
steps fall on the ramp, which the pair's start offset (uniform ±0.5 m) already
randomises: the takeoff state is sampled at a control step, and at 16 m/s some phases
give a 60 ms lip re-contact and a takeoff pitch 1.4° lower (CHANGELOG.md, 2026-12-17).

    .venv/bin/python benchmarks/approach_settling.py [--draws 6]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import sim  # noqa: E402
from sim.control.approach import latch_distance  # noqa: E402
from sim.vehicle import load_vehicle  # noqa: E402

SPEEDS = (9.0, 13.0, 16.0, 19.5)
ARMS = (("neutral", "none"), ("neutral", "dart"), ("static", "dart"))
CANDIDATES = (0.25, 0.5, 0.75, 1.0, 1.5, 2.0)
SETTLE_FRACTION = 0.05
"""The transient is settled below this fraction of the run-to-run SD (part 1)."""
LONG_SETTLE_S = 5.0
REFERENCE_RUNUP_M = 50.0
ENDPOINTS = ("entry_speed_mps", "takeoff_v_mps", "takeoff_pitch_rad",
             "takeoff_pitch_rate_radps", "first_contact_pitch_rad")
TERRAIN = {"profile": "tabletop", "angle_deg": 35.0, "rise_m": 3.0, "fillet_radius_m": 10.0,
           "lip_radius_m": None, "lip_arc_m": None, "gap_m": 15.0, "washboard": None}


def draws(n: int) -> list[tuple[dict, dict]]:
    """``n`` (session, pair) nuisance draws of the standard model, seeded."""
    model = yaml.safe_load((ROOT / "protocol" / "noise.yaml").read_text())["models"]["standard"]
    rng = np.random.default_rng(20261217)

    def draw(spec):
        if spec["dist"] == "normal":
            return float(rng.normal(spec["mean"], spec["sd"]))
        if spec["dist"] == "uniform":
            return float(rng.uniform(spec["low"], spec["high"]))
        return float(spec["value"])

    return [({k: draw(v) for k, v in model["session"].items()},
             {k: draw(v) for k, v in model["pair"].items()}) for _ in range(n)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--draws", type=int, default=6)
    args = ap.parse_args()
    veh = load_vehicle()
    approach = veh.approach
    with sim.Session() as probe:
        lip_x = probe.validate({"run_id": "probe", "entry_speed_mps": 13.0,
                                "terrain": TERRAIN,
                                "controller": {"action": "neutral", "airborne": "none"},
                                }).terrain.lip_x
    starts = {"reference": None, **{f"{d:g} s": d for d in CANDIDATES}}
    reference_sd: dict[float, dict[str, float]] = {}
    worst = {name: 0.0 for name in starts if name != "reference"}
    failed = {name: False for name in worst}
    print(f"35° tabletop, {args.draws} nuisance draws; start s before the latch point; paired "
          "difference from the reference (50 m before the fillet), mean / largest |.|, in "
          "reference SDs")
    for speed in SPEEDS:
        for action, airborne in ARMS:
            values = {name: [] for name in starts}
            for session_nz, pair_nz in draws(args.draws):
                target = speed + pair_nz["entry_speed_offset_mps"] + session_nz["speed_bias_mps"]
                d_latch = latch_distance(target, approach["t_act_s"],
                                         approach["a_brake_stop_mps2"], approach["d_margin_m"])
                with sim.Session(session_nz) as session:
                    for name, d in starts.items():
                        # settle_s: from the start to the latch point at the target speed
                        # (sim.spec.start_x); the reference starts 50 m before the fillet,
                        # as every run did before this study
                        settle = (d if d is not None
                                  else (REFERENCE_RUNUP_M + lip_x - d_latch) / target)
                        run = session.run({
                            "run_id": f"{speed}/{action}/{airborne}/{name}",
                            "entry_speed_mps": speed, "timeout_s": 14.0, "terrain": TERRAIN,
                            "vehicle": {"approach": {"settle_s": settle}},
                            "controller": {"action": action, "airborne": airborne},
                            "nuisance": pair_nz})
                        ev = run.events
                        if not ev["complete"]:
                            sys.exit(f"error: {run.run_id} incomplete: {ev['reason']}")
                        values[name].append([float(ev[k]) for k in ENDPOINTS])
            ref = np.asarray(values["reference"])
            sd = ref.std(axis=0, ddof=1)
            if (action, airborne) == ARMS[0]:
                reference_sd[speed] = dict(zip(ENDPOINTS, sd.tolist(), strict=True))
            cells = []
            for name, d in starts.items():
                if d is None:
                    continue
                diff = (np.asarray(values[name]) - ref) / np.where(sd > 0, sd, math.inf)
                mean, peak = np.abs(diff.mean(axis=0)), np.abs(diff).max(axis=0)
                fails = (mean > 0.1) | (peak > 0.25)
                worst[name] = max(worst[name], float(peak.max()))
                failed[name] = failed[name] or bool(fails.any())
                cells.append(f"{name}: " + " ".join(
                    f"{m:.2f}/{p:.2f}{'*' if f else ''}" for m, p, f in
                    zip(mean, peak, fails, strict=True)))
            print(f"{speed:4.1f} m/s {action}+{airborne} (SD: " + ", ".join(
                f"{k} {s:.3g}" for k, s in zip(ENDPOINTS, sd, strict=True)) + ")")
            for cell in cells:
                print(f"    {cell}")
    print("largest paired difference over every cell, in SDs: " + ", ".join(
        f"{name} {w:.2f}" for name, w in worst.items()) + "  (* marks a failed cell)")
    print("paired criterion (first fixed, reported): " + ", ".join(
        f"{n} {'fails' if f else 'passes'}" for n, f in failed.items()))
    print("part 1, settling (neutral, no nuisance, from 5 s before the latch point): time "
          f"from the start until the transient stays below {SETTLE_FRACTION:.0%} of the SD")
    need = 0.0
    for speed in SPEEDS:
        t_settle = settling_time(speed, reference_sd[speed])
        need = max(need, t_settle)
        print(f"  {speed:4.1f} m/s: {t_settle:.2f} s ({speed * t_settle:.1f} m)")
    chosen = min((d for d in CANDIDATES if d >= need), default=None)
    print(f"longest settling time {need:.2f} s; approach.settle_s: "
          f"{'none of the candidates' if chosen is None else f'{chosen:g} s'}")


def settling_time(speed: float, sd: dict[str, float]) -> float:
    """Seconds after the start from which the placement transient stays below
    ``SETTLE_FRACTION`` of ``sd`` (part 1), from one long neutral run without nuisance."""
    with sim.Session() as session:
        run = session.run({"run_id": f"settle/{speed}", "entry_speed_mps": speed,
                           "timeout_s": 20.0, "terrain": TERRAIN,
                           "vehicle": {"approach": {"settle_s": LONG_SETTLE_S}},
                           "controller": {"action": "neutral", "airborne": "none"}})
    trace = run.trace[run.trace.t_s < run.events["latch_t_s"]]
    settled = trace.iloc[-10:]
    ratios = np.column_stack([
        np.abs(trace.pitch_rad - settled.pitch_rad.mean()) / sd["takeoff_pitch_rad"],
        np.abs(trace.pitch_rate_radps) / sd["takeoff_pitch_rate_radps"],
        np.abs(trace.vx_mps - settled.vx_mps.mean()) / sd["entry_speed_mps"]]).max(axis=1)
    above = np.flatnonzero(ratios > SETTLE_FRACTION)
    return 0.0 if above.size == 0 else float(trace.t_s.iloc[above[-1]] + 0.01)


if __name__ == "__main__":
    main()
