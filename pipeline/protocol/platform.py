"""Resolve the platform engineer's files (vehicle.yaml, terrain.yaml) into run specs."""

import copy
from typing import Any


def deep_merge(base: dict, overrides: dict) -> dict:
    """``base`` with ``overrides`` merged in recursively (mappings merge, others replace)."""
    merged = copy.deepcopy(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = deep_merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def terrain_profiles(terrain_doc: dict) -> dict[str, dict]:
    """Named terrain profiles declared in protocol/terrain.yaml."""
    return terrain_doc["profiles"]


def resolve_terrain(terrain_doc: dict, name: str, overrides: dict | None) -> dict[str, Any]:
    """The fully resolved run-spec ``terrain`` mapping of a named profile."""
    return deep_merge(terrain_profiles(terrain_doc)[name], overrides or {})


def resolve_vehicle(vehicle_doc: dict, overrides: dict | None) -> dict[str, Any]:
    """The complete run-spec ``vehicle`` mapping: vehicle.yaml with study overrides."""
    return deep_merge(vehicle_doc, overrides or {})
