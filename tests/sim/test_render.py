"""sim.render: the per-step hook changes nothing, frames show the car and the ramp, and a
replay that differs from its record is refused."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sim import render
from sim.session import Session
from sim.spec import parse_run_spec

from .conftest import TABLETOP_35, flat_spec

ROLLING = flat_spec(run_id="flat_rolling", entry_speed_mps=3.0, timeout_s=0.5)
SMALL_JUMP = {"run_id": "small_jump", "entry_speed_mps": 8.0, "timeout_s": 8.0,
              "terrain": {**TABLETOP_35, "angle_deg": 20.0, "rise_m": 1.0,
                          "fillet_radius_m": 5.0, "gap_m": 5.0},
              "controller": {"action": "neutral", "airborne": "dart"}}


@pytest.mark.parametrize("spec", [ROLLING, SMALL_JUMP], ids=["flat", "jump"])
def test_hook_does_not_change_the_run(spec):
    with Session() as session:
        plain = session.run(spec)
        recorder = render.PoseRecorder()
        hooked = session.run(spec, on_step=recorder)
    pd.testing.assert_frame_equal(plain.trace, hooked.trace)
    assert plain.events.keys() == hooked.events.keys()
    for key, value in plain.events.items():
        assert render._same(value, hooked.events[key]), key
    assert len(recorder.poses) == len(plain.trace)
    assert [p.t_s for p in recorder.poses] == list(plain.trace["t_s"])


def test_frame_has_the_requested_size_and_shows_the_car():
    run, frames = render.replay_frames(ROLLING, times=[("start", 0.0), ("end", 0.5)],
                                       width=96, height=64)
    assert [f.label for f in frames] == ["start", "end"]
    for frame in frames:
        assert frame.image.shape == (64, 96, 3) and frame.image.dtype == np.uint8
        assert frame.car_mask.shape == (64, 96)
        rows, cols = np.nonzero(frame.car_mask)
        assert len(rows) > 20                           # the car covers pixels ...
        assert abs(cols.mean() - 48) < 10               # ... at the centre (camera follows)
        car = frame.image[frame.car_mask].astype(int)
        sky = frame.image[0, 0].astype(int)
        assert (np.abs(car - sky).sum(axis=1) > 100).mean() > 0.9   # not background
    assert frames[1].t_s == pytest.approx(0.5)
    assert frames[0].pitch_rad == pytest.approx(run.trace["pitch_rad"].iloc[0])


def test_ramp_is_drawn_in_the_side_view():
    spec = parse_run_spec({"run_id": "r", "terrain": TABLETOP_35, "entry_speed_mps": 13.0,
                           "controller": {"action": "neutral", "airborne": "none"}})
    lip = spec.terrain.lip_x
    pose = render.Pose(0.0, 0.0, (lip + 3.0, 0.0, 4.0), (0.0, 0.0, 0.0, 1.0), (0.0,) * 8)
    with render.Scene(spec.vehicle, spec.terrain) as scene:
        frame = scene.render(pose, 120, 80)
        ramp = np.isin(frame.bodies, scene.ramp_bodies)
    assert frame.car_mask.any() and ramp.sum() > 100
    _, ramp_cols = np.nonzero(ramp)
    _, car_cols = np.nonzero(frame.car_mask)
    assert ramp_cols.mean() < car_cols.mean()           # the ramp is behind (left of) the car


def test_mismatching_record_is_refused():
    run, _ = render.replay(ROLLING)
    render.verify(run.events, dict(run.events), run.run_id)          # same: accepted
    tampered = {**run.events, "n_steps": run.events["n_steps"] + 1}
    with pytest.raises(render.ReplayMismatch, match="n_steps"):
        render.verify(run.events, tampered, run.run_id)
    with pytest.raises(render.ReplayMismatch, match="not in the record"):
        render.verify(run.events, {k: v for k, v in run.events.items() if k != "reason"})


def test_default_times_come_from_the_events():
    poses = [render.Pose(k * 0.01, 0.0, (0, 0, 0), (0, 0, 0, 1), ()) for k in range(300)]
    events = {"takeoff_t_s": 1.0, "apex_t_s": 1.5, "first_contact_t_s": 2.8}
    times = render.event_times(events, poses)
    assert [t for _, t in times] == [1.0, 1.5, 2.8, pytest.approx(2.99)]
    flat = render.event_times({"takeoff_t_s": math.nan}, poses)
    assert len(flat) == 4 and flat[0][1] == 0.0


def test_strip_writes_a_png(tmp_path):
    image = np.zeros((20, 30, 3), np.uint8)
    frame = render.Frame("x", 0.1, 0.05, image, np.zeros((20, 30), bool))
    render.strip([("a", [frame, frame]), ("b", [frame])], tmp_path / "s.png", "title")
    assert (tmp_path / "s.png").read_bytes()[:4] == b"\x89PNG"
