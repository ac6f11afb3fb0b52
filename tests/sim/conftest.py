"""Shared run specs for the sim tests; runs are cached per test session (sim is
deterministic, so a cached run is the run)."""

from __future__ import annotations

import contextlib
import copy
import json

import pybullet as pb
import pytest

import sim
from sim.terrain import build_terrain, load_mesh_defaults
from sim.vehicle import Vehicle
from sim.world import World

TABLETOP_35 = {"profile": "tabletop", "angle_deg": 35.0, "rise_m": 3.0,
               "fillet_radius_m": 10.0, "lip_radius_m": None, "lip_arc_m": None,
               "gap_m": 15.0, "washboard": None}


def jump_spec(angle=35.0, speed=13.0, action="neutral", airborne="none", **extra) -> dict:
    spec = {"run_id": f"t{angle}_{speed}_{action}_{airborne}",
            "terrain": {**TABLETOP_35, "angle_deg": float(angle)},
            "entry_speed_mps": float(speed),
            "controller": {"action": action, "airborne": airborne},
            "timeout_s": 12.0}
    spec.update(copy.deepcopy(extra))
    return spec


def flat_spec(action="neutral", **extra) -> dict:
    spec = {"run_id": f"flat_{action}", "terrain": {"profile": "flat"},
            "entry_speed_mps": 0.0, "controller": {"action": action, "airborne": "none"},
            "timeout_s": 2.5}
    spec.update(copy.deepcopy(extra))
    return spec


_CACHE: dict[str, sim.Run] = {}


@pytest.fixture(scope="session")
def run_cached():
    def _run(spec: dict) -> sim.Run:
        key = json.dumps(spec, sort_keys=True)
        if key not in _CACHE:
            _CACHE[key] = sim.simulate(spec)
        return _CACHE[key]
    return _run


@contextlib.contextmanager
def zero_g_world(vehicle: Vehicle):
    """A world without gravity, the car placed 5 m above flat ground, rolling at 0: in
    flight for as long as a test steps it (momentum exchange, motor envelope, spin-down)."""
    client = pb.connect(pb.DIRECT)
    try:
        world = World(client, vehicle,
                      build_terrain({"profile": "flat"}, load_mesh_defaults()), 0.001, 10,
                      gravity=0.0)
        world.place(0.0, 0.0, height=5.0)
        yield world
    finally:
        pb.disconnect(physicsClientId=client)
