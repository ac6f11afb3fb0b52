"""One PyBullet world: ground, ramp mesh and vehicle in a given connection (docs/platform.md).

Settings measured to be required (docs/platform.md, physics settings): manual 1 ms
``stepSimulation`` (10 sub-steps per 10 ms control step), the spring-damper force recomputed every
sub-step and applied by TORQUE_CONTROL on the prismatic joint, zero link damping,
``maxJointVelocity`` 1000, the default velocity motors disabled (VELOCITY_CONTROL, force 0), sphere
wheels, friction 1 with rolling/spinning friction and restitution 0, and a wheel counted as touching
only at contact distance ≤ 0 or normal force > 0.  Contact ERP is lowered to 0.01 (our choice,
measured: time-step convergence of the takeoff state) and the bump stop is damped (sim.vehicle;
measured: roll symmetry after hard landings).

The declared physics options (protocol/vehicle.yaml ``physics:``, sim.physics) act every
sub-step: the motor envelope clips each wheel torque at the current spin, the spin-down
drag adds to it, the tyre force (when on, the wheel's rigid sphere is the rim, touching
only once the tyre has bottomed) acts on each wheel at its contact point, and the
aerodynamic force acts on the chassis at its centre of pressure.  A wheel touches when its
tyre carries load or its sphere is in contact by the rule above.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet as pb

from sim.physics.forces import ForceLaws, compiled
from sim.terrain import Terrain
from sim.vehicle import CORNERS, GRAVITY_MPS2, Vehicle, urdf_path

# Contact penetration recovery (Bullet default 0.2).  0.01 brings the 35°/13 m/s takeoff
# speed at 1 ms within 0.41 % of 0.5 ms (1.10 % at the default); docs/platform.md.
CONTACT_ERP = 0.01

FORCE_FORMS = {"compiled": compiled, "python": ForceLaws}
"""The two forms of the per-sub-step force laws (``World(forces=...)``)."""


def check_forces(forces: str) -> None:
    """Refuse a form of the force laws other than ``FORCE_FORMS``' (ValueError)."""
    if forces not in FORCE_FORMS:
        raise ValueError(f"forces: must be one of {sorted(FORCE_FORMS)}, got {forces!r}")


@dataclass(frozen=True)
class State:
    """Vehicle state at one control step.  Pose and velocity are the chassis COM's."""

    pos: tuple[float, float, float]
    vel: tuple[float, float, float]
    roll: float
    pitch: float                 # nose-up positive
    yaw: float
    roll_rate: float             # body-frame rates (rad/s); pitch rate nose-up positive
    pitch_rate: float
    yaw_rate: float
    stroke: tuple[float, ...]    # prismatic joint position q per corner (m, + extends)
    tyre_deflection: tuple[float, ...]   # radial tyre deflection δ per wheel (m; 0 if rigid)
    wheel_speed: tuple[float, ...]   # wheel spin relative to the hub (rad/s, + rolls forward)
    wheel_pos: tuple[tuple[float, float, float], ...]
    vz_massavg: float            # Σ m_i v_z,i / Σ m_i over all links (mass-aggregated)
    aero_dvz: float              # ∫ F_z,aero dt / Σ m_i since placing (m/s; 0 without aero)
    contact: tuple[bool, ...]    # per wheel: contact distance ≤ 0 or normal force > 0
    contact_body: bool           # chassis box touching

    @property
    def forward_speed(self) -> float:
        """Horizontal COM speed along the heading (m/s)."""
        return self.vel[0] * math.cos(self.yaw) + self.vel[1] * math.sin(self.yaw)

    @property
    def speed(self) -> float:
        return math.sqrt(sum(c * c for c in self.vel))

    def finite(self) -> bool:
        values = (*self.pos, *self.vel, self.pitch, self.pitch_rate, self.roll,
                  *self.wheel_speed, *self.stroke)
        return all(math.isfinite(v) for v in values)


class World:
    """Builds one run's world in connection ``client`` and advances it.

    ``friction_scale`` and ``damper_scale`` are session-level nuisance (drawn once per
    session; docs/protocol.md, seeds and nuisance): they
    scale the wheel friction and the damper rate.  ``gravity`` is configurable so the
    momentum-exchange test can fly the car in zero g.  ``forces`` picks the form of the
    per-sub-step force laws: ``"compiled"`` (sim.native, the default) or ``"python"``
    (sim.physics.forces.ForceLaws); a run is bit-identical with either.
    """

    def __init__(self, client: int, vehicle: Vehicle, terrain: Terrain, physics_dt: float,
                 substeps: int, friction_scale: float = 1.0, damper_scale: float = 1.0,
                 gravity: float = GRAVITY_MPS2, forces: str = "compiled"):
        self.client = client
        self.vehicle = vehicle
        self.terrain = terrain
        self.dt = physics_dt
        self.substeps = substeps
        self.damper = vehicle.damper_rate * damper_scale
        cid = client
        pb.resetSimulation(physicsClientId=cid)
        pb.setGravity(0.0, 0.0, -gravity, physicsClientId=cid)
        pb.setPhysicsEngineParameter(fixedTimeStep=physics_dt, numSubSteps=0,
                                     deterministicOverlappingPairs=1, contactERP=CONTACT_ERP,
                                     physicsClientId=cid)
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
        ground = [pb.createMultiBody(0.0, plane, physicsClientId=cid)]
        if terrain.lip_x is not None:
            vertices, indices = terrain.mesh()
            shape = pb.createCollisionShape(pb.GEOM_MESH, vertices=vertices, indices=indices,
                                            flags=pb.GEOM_FORCE_CONCAVE_TRIMESH,
                                            physicsClientId=cid)
            ground.append(pb.createMultiBody(0.0, shape, physicsClientId=cid))
        for body in ground:
            pb.changeDynamics(body, -1, lateralFriction=vehicle.friction, rollingFriction=0.0,
                              spinningFriction=0.0, restitution=0.0, physicsClientId=cid)
        self.body = pb.loadURDF(urdf_path(vehicle), flags=pb.URDF_USE_INERTIA_FROM_FILE,
                                physicsClientId=cid)
        names = {pb.getJointInfo(self.body, j, physicsClientId=cid)[1].decode(): j
                 for j in range(pb.getNumJoints(self.body, physicsClientId=cid))}
        self.susp_joints = tuple(names[f"susp_{c}"] for c in CORNERS)
        self.wheel_joints = tuple(names[f"spin_{c}"] for c in CORNERS)
        self.all_joints = self.susp_joints + self.wheel_joints
        self.mu = vehicle.friction * vehicle.friction * friction_scale   # Bullet's product
        self.link_masses = [pb.getDynamicsInfo(self.body, j, physicsClientId=cid)[0]
                            for j in self.all_joints]
        self.base_mass = pb.getDynamicsInfo(self.body, -1, physicsClientId=cid)[0]
        self.total_mass = self.base_mass + sum(self.link_masses)
        check_forces(forces)
        self.forces = FORCE_FORMS[forces](vehicle, terrain, physics_dt, self.damper, self.mu,
                                          self.total_mass)
        self.forces.bind(pb, cid, self.body, self.all_joints, self.wheel_joints)
        for link in (-1, *self.all_joints):
            pb.changeDynamics(self.body, link, linearDamping=0.0, angularDamping=0.0,
                              maxJointVelocity=1000.0, restitution=0.0, rollingFriction=0.0,
                              spinningFriction=0.0, physicsClientId=cid)
        for j in self.wheel_joints:
            pb.changeDynamics(self.body, j, lateralFriction=vehicle.friction * friction_scale,
                              physicsClientId=cid)
        for j in self.susp_joints:
            pb.changeDynamics(self.body, j, jointLowerLimit=vehicle.travel_bump,
                              jointUpperLimit=vehicle.travel_droop,
                              jointLimitForce=vehicle.limit_force, physicsClientId=cid)
        pb.setJointMotorControlArray(self.body, list(self.all_joints), pb.VELOCITY_CONTROL,
                                     forces=[0.0] * len(self.all_joints), physicsClientId=cid)

    def place(self, x: float, speed: float, height: float = 0.0) -> None:
        """Put the car at static ride height with all wheels on z = ``height``, rolling.

        The per-corner static joint positions come from the axle loads; the body is
        pitched so that front and rear wheels both touch (tan θ = (q_f − q_r) / L).
        """
        v = self.vehicle
        q = v.static_joint_positions()
        pitch = math.atan2(q[0] - q[2], v.corner_x[0] - v.corner_x[2])
        z = (height + v.wheel_radius - v.corner_x[0] * math.sin(pitch)
             + (v.joint_drop + q[0]) * math.cos(pitch))
        orn = pb.getQuaternionFromEuler((0.0, -pitch, 0.0))
        pb.resetBasePositionAndOrientation(self.body, (x, 0.0, z), orn,
                                           physicsClientId=self.client)
        vx, vz = speed * math.cos(pitch), speed * math.sin(pitch)
        pb.resetBaseVelocity(self.body, (vx, 0.0, vz), (0.0, 0.0, 0.0),
                             physicsClientId=self.client)
        for i in range(4):
            pb.resetJointState(self.body, self.susp_joints[i], q[i], 0.0,
                               physicsClientId=self.client)
            pb.resetJointState(self.body, self.wheel_joints[i], 0.0, speed / v.wheel_radius,
                               physicsClientId=self.client)
        self.forces.place()

    @property
    def element_u(self) -> tuple[float, ...]:
        """Slewed element state per corner (the command follows at the slew limit)."""
        return tuple(self.forces.element_u)

    def step(self, wheel_torque: list[float], u_cmd: list[float]) -> None:
        """One control step: ``substeps`` physics steps, each with the element slewed toward
        ``u_cmd`` at the slew limit, the element force recomputed and the wheel torques held
        (the laws and the PyBullet calls of a sub-step: sim.physics.forces.ForceLaws.step)."""
        self.forces.step(wheel_torque, u_cmd, self.substeps)

    def state(self) -> State:
        """Read the state after the last step: COM pose and velocity, body rates, strokes, wheel
        spins, contacts and the mass-aggregated vertical velocity (docs/platform.md, run phases)."""
        cid, body = self.client, self.body
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        vel, ang = pb.getBaseVelocity(body, physicsClientId=cid)
        roll, pitch_y, yaw = pb.getEulerFromQuaternion(orn)
        r = pb.getMatrixFromQuaternion(orn)      # row-major body → world
        wx = r[0] * ang[0] + r[3] * ang[1] + r[6] * ang[2]
        wy = r[1] * ang[0] + r[4] * ang[1] + r[7] * ang[2]
        wz = r[2] * ang[0] + r[5] * ang[1] + r[8] * ang[2]
        joints = pb.getJointStates(body, self.all_joints, physicsClientId=cid)
        links = pb.getLinkStates(body, self.all_joints, computeLinkVelocity=1,
                                 computeForwardKinematics=1, physicsClientId=cid)
        vz_sum = self.base_mass * vel[2]
        for m, link in zip(self.link_masses, links, strict=True):
            vz_sum += m * link[6][2]
        total = self.total_mass
        tyre_contact = self.forces.tyre_contact
        touching = set()
        for pt in pb.getContactPoints(bodyA=body, physicsClientId=cid):
            if pt[8] <= 0.0 or pt[9] > 0.0:
                touching.add(pt[3])
        return State(
            pos=pos, vel=vel, roll=roll, pitch=-pitch_y, yaw=yaw,
            roll_rate=wx, pitch_rate=-wy, yaw_rate=wz,
            stroke=tuple(joints[i][0] for i in range(4)),
            tyre_deflection=tuple(self.forces.tyre_deflection),
            wheel_speed=tuple(joints[4 + i][1] for i in range(4)),
            wheel_pos=tuple(links[4 + i][0] for i in range(4)),
            vz_massavg=vz_sum / total,
            aero_dvz=self.forces.aero_dvz,
            contact=tuple(self.wheel_joints[i] in touching or tyre_contact[i]
                          for i in range(4)),
            contact_body=-1 in touching,
        )
