"""protocol/vehicle.yaml and terrain.yaml against their JSON Schemas (workflow/schemas)."""

import copy
from pathlib import Path

import jsonschema
import pytest
import yaml

from sim.spec import parse_run_spec
from tests.sim.conftest import jump_spec

ROOT = Path(__file__).resolve().parents[2]


def _load(path):
    return yaml.safe_load((ROOT / path).read_text())


@pytest.mark.parametrize("name", ["vehicle", "terrain"])
def test_protocol_file_matches_schema(name):
    schema = _load(f"workflow/schemas/{name}.schema.yaml")
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.validate(_load(f"protocol/{name}.yaml"), schema)


def test_vehicle_schema_rejects_a_string_number():
    schema = _load("workflow/schemas/vehicle.schema.yaml")
    doc = copy.deepcopy(_load("protocol/vehicle.yaml"))
    doc["suspension"]["stop_coeff_npm2"] = "8.0e6"       # YAML 1.1 reads this as a string
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(doc, schema)


def test_every_declared_profile_is_a_valid_terrain():
    for name, terrain in _load("protocol/terrain.yaml")["profiles"].items():
        speed = 0.0 if terrain["profile"] == "flat" else 13.0
        parse_run_spec({**jump_spec(speed=speed), "terrain": terrain, "run_id": name})


def test_controller_params_schema_names_what_sim_accepts():
    """controllers.schema.yaml $defs.params: the keys of vehicle.yaml controller_defaults
    (sim.spec merges params over them and accepts no other), plus the selector's."""
    params = _load("workflow/schemas/controllers.schema.yaml")["$defs"]["params"]
    defaults = _load("protocol/vehicle.yaml")["controller_defaults"]
    assert set(params["properties"]) == set(defaults) | {"selector"}
    assert params["additionalProperties"] is False


@pytest.mark.parametrize("params", [
    {"warp": 9}, {"landing_u": "up"}, {"landing_u": [5, 0, 0, 0]}, {"preset_u": [1, 1, 1]},
    {"t_lead_s": -0.1}, {"t_act_s": 0}, {"preset_scale": 2.0}, {"torque_split_front": "half"},
    {"dart_gain_nm_per_radps": 0}, {"t_pulse_s": 0}, {"gamma_release": 1.5},
    {"throttle_cut_m": -1}, {"airborne_u": [0, 0, 0, 2]}, {"dart_t_min_s": 0},
])
def test_params_the_schema_refuses_sim_refuses(params):
    """Each value the controllers schema refuses would fail the run spec's validation."""
    controllers = _load("workflow/schemas/controllers.schema.yaml")
    schema = {"$defs": controllers["$defs"], "$ref": "#/$defs/params"}
    assert not jsonschema.Draft202012Validator(schema).is_valid(params)
    with pytest.raises(ValueError):
        parse_run_spec(jump_spec(controller={"action": "static", "airborne": "none",
                                             "params": params}))


@pytest.mark.parametrize("params", [
    {"preset_u": [-1, 1, -1, 1], "preset_scale": 0.0, "t_lead_s": 0.0, "t_act_s": None,
     "landing_u": None, "airborne_u": [0, 0, 0, 0], "gamma_release": 1.0,
     "torque_split_front": 0.0, "throttle_cut_m": 0.0},
    {"t_act_s": 0.8, "t_pulse_s": 0.01, "dart_gain_nm_per_radps": 1.0, "dart_t_min_s": 0.01},
])
def test_params_the_schema_accepts_sim_accepts(params):
    controllers = _load("workflow/schemas/controllers.schema.yaml")
    schema = {"$defs": controllers["$defs"], "$ref": "#/$defs/params"}
    jsonschema.validate(params, schema)
    parse_run_spec(jump_spec(controller={"action": "static", "airborne": "none",
                                         "params": params}))
