"""Static authority (paper Table I): full lift / drop move the ride height by
+8.3 / −6.3 cm and the nose-up / nose-down presets pitch the body by +3.5° / −3.6°,
each within ±15 %."""

import math

import pytest

from tests.sim.conftest import flat_spec


def _settled(run_cached, action="neutral", preset_u=None, vehicle=None):
    extra = {}
    if preset_u is not None:
        extra["controller"] = {"action": action, "airborne": "none",
                               "params": {"preset_u": preset_u}}
    if vehicle is not None:
        extra["vehicle"] = vehicle
    run = run_cached(flat_spec(action, **extra))
    assert run.events["complete"] and run.events["reason"] == "ok"
    return run.trace.iloc[-1]


@pytest.mark.parametrize(("u", "target_m"), [([1.0] * 4, 0.083), ([-1.0] * 4, -0.063)])
def test_ride_height_change(run_cached, u, target_m):
    base = _settled(run_cached)
    moved = _settled(run_cached, "static", preset_u=u)
    assert moved.z_m - base.z_m == pytest.approx(target_m, rel=0.15)


@pytest.mark.parametrize(("action", "target_deg"), [("static", 3.5), ("nose_down", -3.6)])
def test_static_pitch(run_cached, action, target_deg):
    base = _settled(run_cached)
    moved = _settled(run_cached, action)
    assert math.degrees(moved.pitch_rad - base.pitch_rad) == pytest.approx(target_deg, rel=0.15)


def test_stroke_ratio_scales_authority(run_cached):
    pitches = [math.degrees(_settled(run_cached, "static",
                                     vehicle={"suspension": {"stroke_ratio": rho}}).pitch_rad)
               for rho in (0.10, 0.15, 0.20)]
    assert pitches[0] < pitches[1] < pitches[2]
    assert pitches[2] / pitches[0] == pytest.approx(2.0, rel=0.1)


@pytest.mark.parametrize("variant", [{"mass": {"scale": 0.8}}, {"mass": {"scale": 1.2}},
                                     {"geometry": {"cog_forward_m": 0.15}}])
def test_robustness_variants_keep_static_pitch(run_cached, variant):
    base = _settled(run_cached, vehicle=variant)
    moved = _settled(run_cached, "static", preset_u=[1.0, 1.0, -1.0, -1.0], vehicle=variant)
    assert math.degrees(moved.pitch_rad - base.pitch_rad) == pytest.approx(3.5, rel=0.15)


def test_variant_masses_and_inertia():
    from sim.vehicle import load_vehicle
    nominal = load_vehicle()
    assert nominal.total_mass == pytest.approx(1383.0)
    assert nominal.pitch_inertia == pytest.approx(2043.0)
    heavy = load_vehicle({"mass": {"scale": 1.2}})
    assert heavy.total_mass == pytest.approx(1243.0 * 1.2 + 140.0)
    forward = load_vehicle({"geometry": {"cog_forward_m": 0.15}})
    loads = forward.corner_sprung_loads()
    assert loads[0] > loads[2] and sum(loads) == pytest.approx(1243.0 * 9.81)
    with pytest.raises(ValueError, match=r"vehicle\.inertia"):
        load_vehicle({"mass": {"hub_kg": 45.0, "chassis_kg": 1123.0}})
