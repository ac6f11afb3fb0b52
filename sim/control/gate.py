"""DART speed gate / no-go at the latch (paper Sec. III-C, Table I; docs/platform.md,
controllers): pass, reshape the takeoff speed, or refuse (brake to a stop before the lip).

The gate looks up the natural outcome at the measured entry speed in a per-profile
baseline table passed in the run spec (``controller.params.gate_table``: rows of
``entry_speed_mps`` and ``feasible``, from calibration runs).  pass: the nearest row is
feasible.  reshape: brake at a_brake,shape to the fastest feasible tabulated speed below
the entry speed that can be reached before the fillet.  refuse: otherwise brake to a stop
at a_brake,stop before the lip.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from sim.control.approach import stopping_distance


@dataclass(frozen=True)
class GateDecision:
    decision: str            # pass | reshape | refuse
    target_mps: float        # speed to hold after the latch (0 on refuse)


def speed_gate(table: Sequence[Mapping], v: float, runway_m: float,
               a_shape: float) -> GateDecision:
    """Decision at entry speed ``v`` with ``runway_m`` left before the fillet."""
    nearest = min(table, key=lambda row: (abs(row["entry_speed_mps"] - v),
                                          row["entry_speed_mps"]))
    if nearest["feasible"]:
        return GateDecision("pass", v)
    for row in sorted(table, key=lambda r: -r["entry_speed_mps"]):
        target = row["entry_speed_mps"]
        if (row["feasible"] and target < v
                and stopping_distance(v, target, a_shape) <= runway_m):
            return GateDecision("reshape", target)
    return GateDecision("refuse", 0.0)
