"""A session: one PyBullet DIRECT connection running many runs (one fresh process per
session; docs/protocol.md, seeds and nuisance).

``resetSimulation`` rebuilds the world between runs, so every run starts from the same
state (bit-identical across resets, connections and processes; docs/platform.md,
determinism).  Session-level
nuisance (``session.nuisance``) fills the keys a run's own ``nuisance`` leaves out; the
pipeline draws the values, sim only applies and records them.
"""

from __future__ import annotations

from collections.abc import Mapping

import pybullet as pb

from sim.native import load as load_native
from sim.run import Run, StepHook, execute
from sim.spec import RunSpec, parse_run_spec
from sim.world import check_forces


class Session:
    """``forces``: the form of the per-sub-step force laws, ``"compiled"`` (sim.native;
    loaded here, so a missing or stale build stops the session before its first run
    instead of failing every run) or ``"python"`` (sim.physics.forces; bit-identical)."""

    def __init__(self, nuisance: Mapping | None = None, forces: str = "compiled"):
        check_forces(forces)
        if forces == "compiled":
            load_native()
        self.nuisance = dict(nuisance or {})
        self.forces = forces
        self.client = pb.connect(pb.DIRECT)

    def validate(self, spec: Mapping) -> RunSpec:
        """Parse a run spec against this session (raises ValueError naming the field)."""
        return parse_run_spec(spec, self.nuisance)

    def run(self, spec: Mapping, on_step: StepHook | None = None) -> Run:
        """Run one spec; ``on_step`` (optional) observes every step (sim.run.StepHook)."""
        return self.run_parsed(self.validate(spec), spec, on_step)

    def run_parsed(self, parsed: RunSpec, spec: Mapping,
                   on_step: StepHook | None = None) -> Run:
        """Run ``spec`` as ``validate(spec)`` parsed it (``parsed``), without parsing it
        again: a session job validates every run before the first one runs."""
        return execute(self.client, parsed, dict(spec), on_step, self.forces)

    def close(self) -> None:
        if self.client is not None:
            pb.disconnect(physicsClientId=self.client)
            self.client = None

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def simulate(spec: Mapping) -> Run:
    """Run one spec in a fresh connection (docs/interfaces.md, run output)."""
    with Session() as session:
        return session.run(spec)
