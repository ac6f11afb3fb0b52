"""The DART-S vehicle: parameters from protocol/vehicle.yaml and the URDF built from them.

Quantities and sources (paper Sec. IV, Table I; docs/platform.md, vehicle): 1383 kg,
whole-vehicle pitch inertia 2043 kg·m², four independently driven wheels (I_w 1.2 kg·m², r
0.36 m), and a per-corner series-hydraulic element whose reference length is L0 (1 + u ρ).
At the wheel the element moves the spring's free position by w(u) = ρ L0 (m_r u + p u²), the
motion ratio (≈ 1.46) plus a progressive term, calibrated so that the static preset meets
the paper's static authority (+8.3 / −6.3 cm, Table I).

Frames: x forward, y left, z up.  The URDF base is the chassis with its inertial origin at
the link origin, so the base pose is the chassis COM.  Per corner a prismatic joint
(axis 0 0 −1, q > 0 extends) carries a hub; a continuous joint (axis 0 1 0) carries the
wheel, so positive wheel spin rolls the car forward.  q = 0 is the nominal static position.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import math
import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from sim.physics.aero import Aero
from sim.physics.motor import Motor
from sim.physics.tyre import Tyre
from sim.physics.tyre import rim_radius as tyre_rim_radius
from sim.physics.tyre import static_deflection as tyre_static_deflection
from sim.physics.wheel_drag import WheelDrag
from sim.protocol_files import PROTOCOL_DIR, read_yaml

CORNERS = ("fl", "fr", "rl", "rr")
GRAVITY_MPS2 = 9.81
VEHICLE_YAML = PROTOCOL_DIR / "vehicle.yaml"

# Optional ``suspension`` keys with code defaults (absent from protocol/vehicle.yaml; a run
# spec's ``vehicle:`` mapping may set them).  They are code defaults, not vehicle.yaml
# entries, because an edit to a protocol file changes the protocol hash, which seeds every
# run; each default is the force law without the option, so nominal records are unchanged.
#   damper_rebound_ratio  r > 0: rebound : compression damping at the same mean rate,
#                         c_compression = 2c/(1+r), c_rebound = 2rc/(1+r); real dampers
#                         run about 2–3 : 1 (1 is a symmetric damper).
#   stop_rebound_damping  in [0, 1]: the fraction of the bump-stop damping that acts while
#                         the corner extends (q̇ > 0); 0 is a hydraulic bump stop, which
#                         damps in compression only, 1 damps both ways.
OPTIONAL_SUSPENSION = {"damper_rebound_ratio": 1.0, "stop_rebound_damping": 1.0}


@functools.cache
def _parsed_protocol_vehicle() -> dict:
    return read_yaml(VEHICLE_YAML)


def load_protocol_vehicle() -> dict:
    """The vehicle mapping of protocol/vehicle.yaml (read once per process)."""
    return copy.deepcopy(_parsed_protocol_vehicle())


def merge_overrides(base: Mapping, overrides: Mapping, path: str) -> dict:
    """Deep-merge ``overrides`` over ``base``; a key unknown to ``base`` is a ValueError."""
    merged = copy.deepcopy(dict(base))
    for key, value in overrides.items():
        where = f"{path}.{key}"
        if key not in merged:
            raise ValueError(f"{where}: unknown key")
        if isinstance(merged[key], Mapping):
            if not isinstance(value, Mapping):
                raise ValueError(f"{where}: must be a mapping")
            merged[key] = merge_overrides(merged[key], value, where)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def _number(tree: Mapping, path: str, *, positive: bool = False, lo=None, hi=None) -> float:
    node = tree
    for part in path.split("."):
        node = node[part]
    where = f"vehicle.{path}"
    if isinstance(node, bool) or not isinstance(node, int | float) or not math.isfinite(node):
        raise ValueError(f"{where}: must be a finite number, got {node!r}")
    if positive and node <= 0:
        raise ValueError(f"{where}: must be > 0, got {node!r}")
    if lo is not None and node < lo:
        raise ValueError(f"{where}: must be >= {lo}, got {node!r}")
    if hi is not None and node > hi:
        raise ValueError(f"{where}: must be <= {hi}, got {node!r}")
    return float(node)


def _flag(tree: Mapping, path: str) -> bool:
    node = tree
    for part in path.split("."):
        node = node[part]
    if not isinstance(node, bool):
        raise ValueError(f"vehicle.{path}: must be true or false, got {node!r}")
    return node


@dataclass(frozen=True)
class Physics:
    """The declared physics options (protocol/vehicle.yaml ``physics:``; sim.physics)."""

    aero: Aero
    wheel_drag: WheelDrag
    motor: Motor
    tyre: Tyre


def _physics(n: Mapping) -> Physics:
    def num(path, **kw):
        return _number(n, f"physics.{path}", **kw)

    return Physics(
        aero=Aero(enabled=_flag(n, "physics.aero.enabled"),
                  air_density_kgpm3=num("aero.air_density_kgpm3", positive=True),
                  drag_area_x_m2=num("aero.drag_area_x_m2", lo=0.0),
                  drag_area_y_m2=num("aero.drag_area_y_m2", lo=0.0),
                  drag_area_z_m2=num("aero.drag_area_z_m2", lo=0.0),
                  centre_of_pressure_x_m=num("aero.centre_of_pressure_x_m", lo=-2.0, hi=2.0)),
        wheel_drag=WheelDrag(enabled=_flag(n, "physics.wheel_drag.enabled"),
                             coulomb_nm=num("wheel_drag.coulomb_nm", lo=0.0),
                             viscous_nms=num("wheel_drag.viscous_nms", lo=0.0),
                             smoothing_radps=num("wheel_drag.smoothing_radps", positive=True)),
        motor=Motor(enabled=_flag(n, "physics.motor.enabled"),
                    peak_torque_nm=num("motor.peak_torque_nm", positive=True),
                    peak_power_w=num("motor.peak_power_w", positive=True)),
        tyre=Tyre(enabled=_flag(n, "physics.tyre.enabled"),
                  stiffness_npm=num("tyre.stiffness_npm", positive=True),
                  progressive_npm2=num("tyre.progressive_npm2", lo=0.0),
                  damping_nspm=num("tyre.damping_nspm", lo=0.0),
                  bottoming_deflection_m=num("tyre.bottoming_deflection_m", positive=True),
                  longitudinal_stiffness_npm=num("tyre.longitudinal_stiffness_npm",
                                                 positive=True),
                  lateral_stiffness_npm=num("tyre.lateral_stiffness_npm", positive=True),
                  tangential_damping_nspm=num("tyre.tangential_damping_nspm", lo=0.0)),
    )


@dataclass(frozen=True)
class Vehicle:
    """Derived vehicle model used by the world builder and the controllers (SI units)."""

    chassis_mass: float
    hub_mass: float
    wheel_mass: float
    chassis_inertia: tuple[float, float, float]
    wheel_spin_inertia: float
    wheel_transverse_inertia: float
    hub_inertia: float
    wheelbase: float
    track: float
    wheel_radius: float
    corner_x: tuple[float, float, float, float]   # joint x in the chassis frame, fl fr rl rr
    corner_y: tuple[float, float, float, float]
    joint_drop: float          # chassis COM to prismatic-joint origin (m, downwards)
    chassis_box: tuple[float, float, float]
    chassis_box_offset_z: float
    spring_rate: float
    damper_rate: float
    free_extension: float      # joint position where the spring is unloaded at u = 0
    element_length: float
    stroke_ratio: float
    motion_ratio: float
    progressive_coeff: float
    slew_per_s: float
    travel_bump: float
    travel_droop: float
    stop_zone: float
    stop_coeff: float
    stop_damping: float
    limit_force: float
    drive_torque_max: float
    brake_torque_max: float
    airborne_torque_max: float
    spin_guard: float
    friction: float
    approach: dict
    run: dict
    controller_defaults: dict
    physics: Physics
    tyre_reference_deflection: float   # δ_ref: nominal static tyre deflection (m; 0 if rigid)
    damper_rebound_ratio: float = 1.0   # r: rebound : compression damping (OPTIONAL_SUSPENSION)
    stop_rebound_damping: float = 1.0   # bump-stop damping fraction while extending

    def damper_rates(self, damper_rate: float) -> tuple[float, float]:
        """(c_compression, c_rebound) = (2c/(1+r), 2rc/(1+r)) of the damper rate c (the
        mean is c; at r = 1 both are c exactly)."""
        r = self.damper_rebound_ratio
        return 2.0 * damper_rate / (1.0 + r), 2.0 * r * damper_rate / (1.0 + r)

    @property
    def total_mass(self) -> float:
        return self.chassis_mass + 4.0 * (self.hub_mass + self.wheel_mass)

    @property
    def pitch_inertia(self) -> float:
        """Whole-vehicle I_yy about the vehicle COM at static ride height (kg·m²)."""
        unsprung = self.hub_mass + self.wheel_mass
        m = self.total_mass
        x_com = unsprung * sum(self.corner_x) / m
        h_ch = self.joint_drop   # chassis COM above the wheel centres
        z_com = self.chassis_mass * h_ch / m
        total = self.chassis_inertia[1] + self.chassis_mass * (x_com ** 2 + (h_ch - z_com) ** 2)
        for x in self.corner_x:
            total += unsprung * ((x - x_com) ** 2 + z_com ** 2)
            total += self.hub_inertia + self.wheel_spin_inertia
        return total

    def wheel_offset(self, u: float) -> float:
        """Wheel-side free-position offset w(u) = ρ L0 (m_r u + p u²) of one element (m)."""
        return self.stroke_ratio * self.element_length * (
            self.motion_ratio * u + self.progressive_coeff * u * u)

    def corner_sprung_loads(self) -> tuple[float, float, float, float]:
        """Static spring force per corner (N): chassis weight split by the axle lever arms."""
        x_front, x_rear = self.corner_x[0], self.corner_x[2]
        weight = self.chassis_mass * GRAVITY_MPS2
        front = weight * (-x_rear) / (x_front - x_rear) / 2.0
        rear = weight * x_front / (x_front - x_rear) / 2.0
        return (front, front, rear, rear)

    def static_joint_positions(self) -> tuple[float, float, float, float]:
        """Joint position q per corner where the neutral spring carries the static load."""
        return tuple(self.free_extension - load / self.spring_rate
                     for load in self.corner_sprung_loads())

    def urdf(self) -> str:
        """URDF text generated from the parameters: chassis base with its inertial origin at the
        base origin; per corner a prismatic joint (axis 0 0 −1) to a hub and a continuous joint
        (axis 0 1 0) to the wheel (docs/platform.md, vehicle)."""
        return _urdf_text(self)


def load_vehicle(overrides: Mapping | None = None, mass_offset_kg: float = 0.0) -> Vehicle:
    """Vehicle from protocol/vehicle.yaml with ``overrides`` merged over it.

    The ``OPTIONAL_SUSPENSION`` keys join ``suspension`` at their code defaults before the
    merge, so ``overrides`` may set them although vehicle.yaml does not list them.

    ``mass_offset_kg`` is a session-level nuisance, drawn once per session (docs/protocol.md,
    seeds and nuisance): it is added to the chassis
    with its inertia scaled in proportion, like ``mass.scale`` (the ±20 % variant).
    """
    base = load_protocol_vehicle()
    for key, value in OPTIONAL_SUSPENSION.items():
        base["suspension"].setdefault(key, value)
    n = merge_overrides(base, overrides or {}, "vehicle")
    m_ch0 = _number(n, "mass.chassis_kg", positive=True)
    m_hub = _number(n, "mass.hub_kg", positive=True)
    m_wheel = _number(n, "mass.wheel_kg", positive=True)
    scale = _number(n, "mass.scale", lo=0.5, hi=1.5)
    i_pitch = _number(n, "inertia.pitch_total_kgm2", positive=True)
    i_roll = _number(n, "inertia.chassis_roll_kgm2", positive=True)
    i_yaw = _number(n, "inertia.chassis_yaw_kgm2", positive=True)
    i_w = _number(n, "inertia.wheel_spin_kgm2", positive=True)
    i_wt = _number(n, "inertia.wheel_transverse_kgm2", positive=True)
    i_hub = _number(n, "inertia.hub_kgm2", positive=True)
    wheelbase = _number(n, "geometry.wheelbase_m", positive=True)
    track = _number(n, "geometry.track_m", positive=True)
    radius = _number(n, "geometry.wheel_radius_m", positive=True)
    h_com = _number(n, "geometry.com_height_static_m", positive=True)
    cog_fwd = _number(n, "geometry.cog_forward_m", lo=-0.5, hi=0.5)
    box = n["geometry"]["chassis_box_m"]
    if not (isinstance(box, list) and len(box) == 3
            and all(isinstance(b, int | float) and b > 0 for b in box)):
        raise ValueError("vehicle.geometry.chassis_box_m: must be three positive numbers")
    box_dz = _number(n, "geometry.chassis_box_offset_z_m")
    k = _number(n, "suspension.spring_rate_npm", positive=True)
    c = _number(n, "suspension.damper_rate_nspm", lo=0.0)
    rho = _number(n, "suspension.stroke_ratio", positive=True, hi=0.25)
    travel_bump = _number(n, "suspension.travel_bump_m", hi=-0.01)
    travel_droop = _number(n, "suspension.travel_droop_m", lo=0.01)
    unsprung = m_hub + m_wheel
    # Nominal static geometry fixes the chassis pitch inertia (whole car = pitch_total).
    m_total0 = m_ch0 + 4.0 * unsprung
    h_chassis = (m_total0 * h_com - 4.0 * unsprung * radius) / m_ch0
    dz_corner = radius - h_com
    i_corners = 4.0 * (unsprung * ((wheelbase / 2.0) ** 2 + dz_corner ** 2) + i_hub + i_w)
    i_ch_pitch0 = i_pitch - i_corners - m_ch0 * (h_chassis - h_com) ** 2
    if i_ch_pitch0 <= 0:
        raise ValueError("vehicle.inertia.pitch_total_kgm2: too small for the corner masses")
    m_ch = m_ch0 * scale + mass_offset_kg
    if m_ch <= 0:
        raise ValueError("nuisance.mass_offset_kg: leaves a non-positive chassis mass")
    inertia_scale = m_ch / m_ch0
    principal = (i_roll, i_ch_pitch0, i_yaw)
    if 2.0 * max(principal) > sum(principal):
        raise ValueError("vehicle.inertia: the chassis inertia (roll, derived pitch "
                         f"{i_ch_pitch0:.1f}, yaw) violates the triangle inequality")
    free_extension = m_ch0 * GRAVITY_MPS2 / 4.0 / k   # the nominal car sits at q = 0
    xf, xr = wheelbase / 2.0 - cog_fwd, -wheelbase / 2.0 - cog_fwd
    physics = _physics(n)
    tyre_ref = 0.0
    if physics.tyre.enabled:   # like the springs: the nominal car sits at the loaded radius
        load = (m_ch0 / 4.0 + m_hub + m_wheel) * GRAVITY_MPS2
        tyre_ref = tyre_static_deflection(physics.tyre, load)
    return Vehicle(
        chassis_mass=m_ch, hub_mass=m_hub, wheel_mass=m_wheel,
        chassis_inertia=(i_roll * inertia_scale, i_ch_pitch0 * inertia_scale,
                         i_yaw * inertia_scale),
        wheel_spin_inertia=i_w, wheel_transverse_inertia=i_wt, hub_inertia=i_hub,
        wheelbase=wheelbase, track=track, wheel_radius=radius,
        corner_x=(xf, xf, xr, xr),
        corner_y=(track / 2.0, -track / 2.0, track / 2.0, -track / 2.0),
        joint_drop=h_chassis - radius,
        chassis_box=tuple(float(b) for b in box), chassis_box_offset_z=box_dz,
        spring_rate=k, damper_rate=c, free_extension=free_extension,
        element_length=_number(n, "suspension.element_length_m", positive=True),
        stroke_ratio=rho,
        motion_ratio=_number(n, "suspension.motion_ratio", positive=True),
        progressive_coeff=_number(n, "suspension.progressive_coeff"),
        slew_per_s=_number(n, "suspension.slew_per_s", positive=True),
        travel_bump=travel_bump, travel_droop=travel_droop,
        stop_zone=_number(n, "suspension.stop_zone_m", positive=True),
        stop_coeff=_number(n, "suspension.stop_coeff_npm2", lo=0.0),
        stop_damping=_number(n, "suspension.stop_damping_nspm", lo=0.0),
        limit_force=_number(n, "suspension.limit_force_n", positive=True),
        drive_torque_max=_number(n, "drivetrain.drive_torque_max_nm", positive=True),
        brake_torque_max=_number(n, "drivetrain.brake_torque_max_nm", positive=True),
        airborne_torque_max=_number(n, "drivetrain.airborne_torque_max_nm", positive=True),
        spin_guard=_number(n, "drivetrain.spin_guard_radps", positive=True),
        friction=_number(n, "contact.friction", positive=True),
        approach={key: _number(n, f"approach.{key}", lo=0.0) for key in n["approach"]},
        run={key: _number(n, f"run.{key}", positive=True) for key in n["run"]},
        controller_defaults=dict(n["controller_defaults"]),
        physics=physics,
        tyre_reference_deflection=tyre_ref,
        damper_rebound_ratio=_number(n, "suspension.damper_rebound_ratio", positive=True),
        stop_rebound_damping=_number(n, "suspension.stop_rebound_damping", lo=0.0, hi=1.0),
    )


def _inertial(mass: float, ixx: float, iyy: float, izz: float) -> str:
    return (f'<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{mass!r}"/>'
            f'<inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/>'
            f'</inertial>')


def _urdf_text(v: Vehicle) -> str:
    bx, by, bz = v.chassis_box
    parts = [
        '<?xml version="1.0"?>',
        '<robot name="dart_s_vehicle">',
        '<link name="chassis">',
        _inertial(v.chassis_mass, *v.chassis_inertia),
        f'<collision><origin xyz="0 0 {v.chassis_box_offset_z!r}" rpy="0 0 0"/>'
        f'<geometry><box size="{bx!r} {by!r} {bz!r}"/></geometry></collision>',
        '</link>',
    ]
    lower = v.travel_bump
    upper = v.travel_droop
    # With the tyre option sim.world applies the tyre force and the wheel's rigid sphere is
    # the rim (sim.physics.tyre.rim_radius): it touches only once the tyre has bottomed.
    sphere = v.wheel_radius
    if v.physics.tyre.enabled:
        sphere = tyre_rim_radius(v.physics.tyre, v.wheel_radius + v.tyre_reference_deflection)
    wheel_collision = (f'<collision><origin xyz="0 0 0" rpy="0 0 0"/>'
                       f'<geometry><sphere radius="{sphere!r}"/></geometry></collision>')
    for i, corner in enumerate(CORNERS):
        parts += [
            f'<link name="hub_{corner}">',
            _inertial(v.hub_mass, v.hub_inertia, v.hub_inertia, v.hub_inertia),
            '</link>',
            f'<joint name="susp_{corner}" type="prismatic">'
            f'<parent link="chassis"/><child link="hub_{corner}"/>'
            f'<origin xyz="{v.corner_x[i]!r} {v.corner_y[i]!r} {-v.joint_drop!r}" rpy="0 0 0"/>'
            f'<axis xyz="0 0 -1"/>'
            f'<limit lower="{lower!r}" upper="{upper!r}" effort="1e9" velocity="1000"/>'
            f'<dynamics damping="0" friction="0"/></joint>',
            f'<link name="wheel_{corner}">',
            _inertial(v.wheel_mass, v.wheel_transverse_inertia, v.wheel_spin_inertia,
                      v.wheel_transverse_inertia),
            wheel_collision,
            '</link>',
            f'<joint name="spin_{corner}" type="continuous">'
            f'<parent link="hub_{corner}"/><child link="wheel_{corner}"/>'
            f'<origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>'
            f'<limit effort="1e9" velocity="1000"/>'
            f'<dynamics damping="0" friction="0"/></joint>',
        ]
    parts.append('</robot>')
    return "\n".join(parts) + "\n"


def urdf_path(v: Vehicle) -> str:
    """Path of the generated URDF, cached in the temp directory under its content hash."""
    text = v.urdf()
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    cache = Path(tempfile.gettempdir()) / "dart_s_urdf"
    cache.mkdir(parents=True, exist_ok=True)
    path = cache / f"vehicle_{digest}.urdf"
    if not path.exists():
        fd, tmp = tempfile.mkstemp(dir=cache, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    return str(path)
