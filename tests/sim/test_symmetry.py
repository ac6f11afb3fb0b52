"""Roll symmetry (docs/platform.md, roll symmetry; a prototype built up 20–47° of roll from
solver symmetry breaking): a symmetric car on a symmetric jump with symmetric inputs must
keep |roll| small, or the roll criterion measures numerics.  "Small" here is
2° over flight and the 2 s landing window (the criterion itself is 30°), run with the
protocol's physics options; 45°/16 m/s is the fastest and steepest corner of the boundary
scan (30–45° × 8–16 m/s), 35°/19.5 m/s the fastest approach.  Measured with the tyre force:
≤ 0.004° roll and ≤ 1 mm drift in every case; with rigid wheel contacts 2.8° at 45°/16 and
3.2° (1.0 m drift) at 35°/19.5.  The fixes
(docs/platform.md, "Roll symmetry"): a mirror-symmetric ramp mesh and the tyre force
(physics.tyre) in place of the solver's four rigid wheel contacts."""

import math

import pytest

from tests.sim.conftest import jump_spec


def _max_roll_deg(run):
    post = run.trace[run.trace.phase.isin(["P1", "P2"])]
    return math.degrees(post.roll_rad.abs().max())


@pytest.mark.parametrize(("angle", "speed", "action", "airborne"), [
    (35.0, 13.0, "neutral", "none"), (35.0, 16.0, "neutral", "none"),
    (35.0, 19.5, "neutral", "none"), (20.0, 13.0, "neutral", "none"),
    (35.0, 13.0, "static", "dart"), (35.0, 16.0, "neutral", "dart"),
    (40.0, 13.0, "neutral", "dart"), (40.0, 13.0, "static", "none"),
    (45.0, 16.0, "neutral", "none"), (45.0, 16.0, "static", "dart")])
def test_symmetric_jump_keeps_roll_small(run_cached, angle, speed, action, airborne):
    run = run_cached(jump_spec(angle=angle, speed=speed, action=action, airborne=airborne))
    assert run.events["complete"]
    assert _max_roll_deg(run) < 2.0
    assert abs(run.trace.y_m).max() < 0.05         # lateral drift


def test_symmetric_hard_landing_keeps_roll_small(run_cached):
    """Fastest and steepest scanned tabletop (45°/19.5 m/s, 3 m rise, 10 m fillet):
    8.0° with rigid wheel contacts and the one-diagonal mesh."""
    run = run_cached(jump_spec(angle=45.0, speed=19.5))
    assert run.events["complete"]
    assert _max_roll_deg(run) < 2.0
