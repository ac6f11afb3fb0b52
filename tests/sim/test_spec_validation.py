"""Bad input raises ValueError naming the field path (docs/interfaces.md, run spec)."""

import copy
import re

import pytest

from sim.protocol_files import PROTOCOL_DIR, read_yaml
from sim.spec import parse_run_spec
from sim.vehicle import OPTIONAL_SUSPENSION, load_vehicle
from tests.sim.conftest import flat_spec, jump_spec


def _with(spec, path, value):
    spec = copy.deepcopy(spec)
    node = spec
    keys = path.split(".")
    for key in keys[:-1]:
        node = node.setdefault(key, {})
    node[keys[-1]] = value
    return spec


CASES = [
    ("controller.action", "selector_typo", "controller.action"),
    ("controller.airborne", "dart2", "controller.airborne"),
    ("controller.params.preset_u", [1.0, 1.0, -1.5, -1.0], "controller.params.preset_u[2]"),
    ("controller.params.airborne_u", [0.0, 2.0, 0.0, 0.0],
     "controller.params.airborne_u[1]"),
    ("controller.params.landing_u", [1.0, 1.0, 1.0, -1.5],
     "controller.params.landing_u[3]"),
    ("controller.params.landing_u", [1.0, 1.0], "controller.params.landing_u"),
    ("controller.params.gamma_release", 1.5, "controller.params.gamma_release"),
    ("controller.params.t_act_s", 0.0, "controller.params.t_act_s"),
    ("controller.params.not_a_param", 1.0, "controller.params.not_a_param"),
    ("controller.speed_gate", True, "controller.params.gate_table"),
    ("terrain.rise_m", -3.0, "terrain.rise_m"),
    ("terrain.rise_m", 1.5, "terrain.rise_m"),        # R_f (1 - cos 35°) = 1.81 m ≥ rise
    ("terrain.profile", "halfpipe", "terrain.profile"),
    ("terrain.angle_deg", "35", "terrain.angle_deg"),
    ("terrain.lip_radius_m", 35.0, "terrain.lip_radius_m"),   # tabletop has no lip
    ("terrain.washboard", {"amplitude_m": 0.04, "wavelength_m": 2.0, "count": 0},
     "terrain.washboard.count"),
    ("terrain.facet_deg", 1.0, "terrain.facet_deg"),
    ("vehicle.suspension.stroke_ratio", 0.5, "vehicle.suspension.stroke_ratio"),
    ("vehicle.suspension.spring_rate", 1.0, "vehicle.suspension.spring_rate"),
    ("vehicle.suspension.damper_rebound_ratio", 0.0, "vehicle.suspension.damper_rebound_ratio"),
    ("vehicle.suspension.stop_rebound_damping", 1.5, "vehicle.suspension.stop_rebound_damping"),
    ("nuisance.friction_scale", 0.0, "nuisance.friction_scale"),
    ("nuisance.wind", 1.0, "nuisance.wind"),
    ("physics_dt_s", 0.003, "physics_dt_s"),
    ("timeout_s", -1.0, "timeout_s"),
    ("entry_speed_mps", -2.0, "entry_speed_mps"),
    ("unknown_top", 1, "unknown_top"),
]


@pytest.mark.parametrize(("path", "value", "field"), CASES)
def test_bad_input_names_the_field(path, value, field):
    with pytest.raises(ValueError, match=re.escape(field)):
        parse_run_spec(_with(jump_spec(), path, value))


@pytest.mark.parametrize(("key", "value", "rule"), [
    ("damper_rebound_ratio", 0.0, "must be > 0"),
    ("damper_rebound_ratio", -2.5, "must be > 0"),
    ("damper_rebound_ratio", "2.5", "must be a finite number"),
    ("stop_rebound_damping", -0.1, "must be >= 0"),
    ("stop_rebound_damping", 1.1, "must be <= 1"),
    ("stop_rebound_damping", True, "must be a finite number"),
])
def test_load_vehicle_refuses_a_bad_optional_suspension_value(key, value, rule):
    with pytest.raises(ValueError, match=re.escape(f"vehicle.suspension.{key}: {rule}")):
        load_vehicle({"suspension": {key: value}})


def test_the_optional_suspension_keys_are_code_defaults():
    """Absent from protocol/vehicle.yaml (whose hash seeds every run), default to today's
    law (a symmetric damper, a bump stop damped both ways), and a run spec may set them."""
    suspension = read_yaml(PROTOCOL_DIR / "vehicle.yaml")["suspension"]
    assert not set(OPTIONAL_SUSPENSION) & set(suspension)
    nominal = load_vehicle()
    assert (nominal.damper_rebound_ratio, nominal.stop_rebound_damping) == (1.0, 1.0)
    assert nominal.damper_rates(nominal.damper_rate) == (nominal.damper_rate,) * 2
    assert nominal.damper_rates(0.9 * nominal.damper_rate) == (0.9 * nominal.damper_rate,) * 2
    veh = parse_run_spec(jump_spec(vehicle={"suspension": {
        "damper_rebound_ratio": 3, "stop_rebound_damping": 0}})).vehicle
    assert (veh.damper_rebound_ratio, veh.stop_rebound_damping) == (3.0, 0.0)
    compression, rebound = veh.damper_rates(2000.0)
    assert (compression, rebound) == pytest.approx((1000.0, 3000.0))
    assert (compression + rebound) / 2.0 == pytest.approx(2000.0)


def test_kicker_needs_lip_geometry():
    spec = _with(jump_spec(), "terrain.profile", "kicker")
    with pytest.raises(ValueError, match=re.escape("terrain.lip_radius_m")):
        parse_run_spec(spec)


def test_valid_specs_parse():
    assert parse_run_spec(jump_spec()).substeps == 10
    assert parse_run_spec(jump_spec(physics_dt_s=0.0005)).substeps == 20
    assert parse_run_spec(flat_spec()).terrain.lip_x is None


def test_a_run_starts_settle_s_before_its_latch_point():
    """The start (sim.spec.start_x): approach.settle_s at the target speed before the latch
    point d_latch(target, t_act) before the lip, and at least 5 m before a washboard's first
    bump; an arm's own t_act_s moves it with the latch point."""
    from sim.control.approach import latch_distance
    from tests.sim.conftest import TABLETOP_35

    spec = parse_run_spec(jump_spec(speed=13.0, nuisance={"entry_speed_offset_mps": 0.1}))
    ap = spec.vehicle.approach
    target = 13.1
    assert spec.target_speed_mps == pytest.approx(target)
    d_latch = latch_distance(target, ap["t_act_s"], ap["a_brake_stop_mps2"], ap["d_margin_m"])
    assert spec.start_x_m == pytest.approx(spec.terrain.lip_x - d_latch - target * 1.5)
    base = parse_run_spec(jump_spec(speed=13.0))
    lead = parse_run_spec(jump_spec(speed=13.0, controller={
        "action": "static", "airborne": "none", "params": {"t_act_s": 0.8}}))
    assert lead.start_x_m - base.start_x_m == pytest.approx(
        latch_distance(13.0, 2.0, ap["a_brake_stop_mps2"], ap["d_margin_m"])
        - latch_distance(13.0, 0.8, ap["a_brake_stop_mps2"], ap["d_margin_m"]))
    slow = parse_run_spec(jump_spec(speed=6.0, terrain={
        **TABLETOP_35, "washboard": {"amplitude_m": 0.04, "wavelength_m": 2.0, "count": 8}}))
    assert slow.start_x_m == pytest.approx(-16.0 - 5.0)
    assert parse_run_spec(flat_spec()).start_x_m == 0.0
