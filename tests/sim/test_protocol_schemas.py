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
