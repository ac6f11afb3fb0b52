"""The decision latch calls one chooser with the latch state (the seam
for DART-S; docs/selector.md, the selector in the run loop)."""

import pytest

from sim.control import latch
from sim.control.presets import GroundAction
from tests.sim.conftest import jump_spec


def test_chooser_called_once_at_the_latch(monkeypatch):
    import sim
    seen = []

    def choose(state, params):
        seen.append(state)
        return GroundAction("static", u=(1.0, 1.0, -1.0, -1.0), record={"source": "test"})

    monkeypatch.setitem(latch.GROUND_ACTIONS, "probe",
                        latch.GroundActionDef(choose, frozenset({"probe_gain"})))
    spec = jump_spec(controller={"action": "probe", "airborne": "none",
                                 "params": {"probe_gain": 2.0}}, timeout_s=3.5)
    run = sim.simulate(spec)
    assert len(seen) == 1
    state = seen[0]
    assert state.speed_mps == pytest.approx(13.0, abs=0.05)
    assert state.d_lip_m <= state.d_latch_m == pytest.approx(26.0, abs=0.2)
    assert state.profile == "tabletop" and state.angle_deg == 35.0 and not state.rough
    assert len(state.wheel_speed_radps) == 4
    ev = run.events
    assert ev["action_executed"] == "static" and ev["action_source"] == "test"
    assert ev["latch_t_s"] == state.t_s
