"""Blow-ups end the run incomplete with a reason; the session carries on (incomplete runs are
kept and count as endpoint failures; docs/platform.md, run phases)."""

import math

import sim
import sim.world
from tests.sim.conftest import jump_spec

SHORT = jump_spec(timeout_s=1.0)


def test_exception_inside_a_run_is_recorded(monkeypatch):
    original = sim.world.World.step
    count = {"n": 0}

    def step(self, torque, u):
        count["n"] += 1
        if count["n"] > 20:
            raise RuntimeError("solver exploded")
        original(self, torque, u)

    with sim.Session() as session:
        monkeypatch.setattr(sim.world.World, "step", step)
        broken = session.run(SHORT)
        monkeypatch.undo()
        after = session.run(SHORT)
    assert not broken.events["complete"]
    assert broken.events["reason"] == "error:RuntimeError: solver exploded"
    assert len(broken.trace) == 21 and broken.events["n_steps"] == 21
    assert after.events["reason"] == "timeout" and len(after.trace) == 101


def test_nan_state_ends_the_run(monkeypatch):
    original = sim.world.World.state
    count = {"n": 0}

    def state(self):
        s = original(self)
        count["n"] += 1
        if count["n"] > 30:
            return s.__class__(**{**s.__dict__, "pos": (math.nan, 0.0, 0.0)})
        return s

    monkeypatch.setattr(sim.world.World, "state", state)
    run = sim.simulate(SHORT)
    assert run.events["reason"] == "nan" and not run.events["complete"]
    assert len(run.trace) == 30 and run.trace.notna().all().all()


def test_tunnelling_ends_the_run(monkeypatch):
    original = sim.world.World.state
    count = {"n": 0}

    def state(self):
        s = original(self)
        count["n"] += 1
        if count["n"] > 10:
            low = tuple((x, y, z - 1.0) for x, y, z in s.wheel_pos)
            return s.__class__(**{**s.__dict__, "wheel_pos": low})
        return s

    monkeypatch.setattr(sim.world.World, "state", state)
    run = sim.simulate(SHORT)
    assert run.events["reason"] == "tunnelling" and not run.events["complete"]
    assert len(run.trace) == 11
