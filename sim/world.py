"""One PyBullet world: ground, ramp mesh and vehicle in a given connection (SPEC §1).

Settings measured to be required (SPEC §1): manual 1 ms ``stepSimulation`` (10 sub-steps
per 10 ms control step), the spring-damper force recomputed every sub-step and applied by
TORQUE_CONTROL on the prismatic joint, zero link damping, ``maxJointVelocity`` 1000, the
default velocity motors disabled (VELOCITY_CONTROL, force 0), sphere wheels, friction 1
with rolling/spinning friction and restitution 0, and a wheel counted as touching only at
contact distance ≤ 0 or normal force > 0.  Contact ERP is lowered to 0.01 (our choice,
measured: time-step convergence of the takeoff state) and the bump stop is damped (sim.vehicle;
measured: roll symmetry after hard landings).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet as pb

from sim.terrain import Terrain
from sim.vehicle import GRAVITY_MPS2, Vehicle, urdf_path

SUSP_JOINTS = (0, 2, 4, 6)      # hub links / prismatic joints, corners fl fr rl rr
WHEEL_JOINTS = (1, 3, 5, 7)     # wheel links / continuous joints
ALL_JOINTS = SUSP_JOINTS + WHEEL_JOINTS
# Contact penetration recovery (Bullet default 0.2).  0.01 brings the 35°/13 m/s takeoff
# speed at 1 ms within 0.41 % of 0.5 ms (1.10 % at the default); docs/platform.md.
CONTACT_ERP = 0.01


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
    wheel_speed: tuple[float, ...]   # wheel spin relative to the hub (rad/s, + rolls forward)
    wheel_pos: tuple[tuple[float, float, float], ...]
    vz_massavg: float            # Σ m_i v_z,i / Σ m_i over all links (SPEC §3)
    contact: tuple[bool, ...]    # per wheel, by the SPEC §1 rule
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

    ``friction_scale`` and ``damper_scale`` are session-level nuisance (SPEC §7): they
    scale the wheel friction and the damper rate.  ``gravity`` is configurable so the
    momentum-exchange test can fly the car in zero g.
    """

    def __init__(self, client: int, vehicle: Vehicle, terrain: Terrain, physics_dt: float,
                 substeps: int, friction_scale: float = 1.0, damper_scale: float = 1.0,
                 gravity: float = GRAVITY_MPS2):
        self.client = client
        self.vehicle = vehicle
        self.terrain = terrain
        self.dt = physics_dt
        self.substeps = substeps
        self.damper = vehicle.damper_rate * damper_scale
        self.element_u = [0.0, 0.0, 0.0, 0.0]     # slewed element state per corner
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
        self.link_masses = [pb.getDynamicsInfo(self.body, j, physicsClientId=cid)[0]
                            for j in ALL_JOINTS]
        self.base_mass = pb.getDynamicsInfo(self.body, -1, physicsClientId=cid)[0]
        for link in (-1, *ALL_JOINTS):
            pb.changeDynamics(self.body, link, linearDamping=0.0, angularDamping=0.0,
                              maxJointVelocity=1000.0, restitution=0.0, rollingFriction=0.0,
                              spinningFriction=0.0, physicsClientId=cid)
        for j in WHEEL_JOINTS:
            pb.changeDynamics(self.body, j, lateralFriction=vehicle.friction * friction_scale,
                              physicsClientId=cid)
        for j in SUSP_JOINTS:
            pb.changeDynamics(self.body, j, jointLowerLimit=vehicle.travel_bump,
                              jointUpperLimit=vehicle.travel_droop,
                              jointLimitForce=vehicle.limit_force, physicsClientId=cid)
        pb.setJointMotorControlArray(self.body, list(ALL_JOINTS), pb.VELOCITY_CONTROL,
                                     forces=[0.0] * 8, physicsClientId=cid)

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
            pb.resetJointState(self.body, SUSP_JOINTS[i], q[i], 0.0,
                               physicsClientId=self.client)
            pb.resetJointState(self.body, WHEEL_JOINTS[i], 0.0, speed / v.wheel_radius,
                               physicsClientId=self.client)

    def step(self, wheel_torque: list[float], u_cmd: list[float]) -> None:
        """One control step: ``substeps`` physics steps, each with the element slewed toward
        ``u_cmd`` at the slew limit, the element force recomputed and the wheel torques held.

        Element force per corner (N, + extends): F = k (q_free + w(u) − q) − c q̇ + stop(q),
        with w(u) the element's wheel-side offset (``Vehicle.wheel_offset``) and
        stop(q) = c_stop · pen² over the last ``stop_zone`` of travel at either end
        (SPEC §1a); the bump stop also damps, − d_stop (pen / zone) q̇ (our choice).
        """
        v = self.vehicle
        torque = list(wheel_torque)
        du = v.slew_per_s * self.dt
        k, c, q_free = v.spring_rate, self.damper, v.free_extension
        bump_on, droop_on = v.travel_bump + v.stop_zone, v.travel_droop - v.stop_zone
        c_stop, d_stop = v.stop_coeff, v.stop_damping / v.stop_zone
        element = self.element_u
        offsets = [v.wheel_offset(e) for e in element]
        cid, body = self.client, self.body
        get_states, control, advance = pb.getJointStates, pb.setJointMotorControlArray, \
            pb.stepSimulation
        for _ in range(self.substeps):
            for i in range(4):
                e = u_cmd[i] - element[i]
                if e != 0.0:
                    element[i] += du if e > du else (-du if e < -du else e)
                    offsets[i] = v.wheel_offset(element[i])
            forces = []
            for i, (q, qd, _, _) in enumerate(get_states(body, SUSP_JOINTS,
                                                         physicsClientId=cid)):
                f = k * (q_free + offsets[i] - q) - c * qd
                if q < bump_on:
                    pen = bump_on - q
                    f += c_stop * pen * pen - d_stop * pen * qd
                elif q > droop_on:
                    pen = q - droop_on
                    f -= c_stop * pen * pen
                forces.append(f)
            control(body, ALL_JOINTS, pb.TORQUE_CONTROL, forces=forces + torque,
                    physicsClientId=cid)
            advance(physicsClientId=cid)

    def state(self) -> State:
        """Read the state after the last step (SPEC §3 quantities)."""
        cid, body = self.client, self.body
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        vel, ang = pb.getBaseVelocity(body, physicsClientId=cid)
        roll, pitch_y, yaw = pb.getEulerFromQuaternion(orn)
        r = pb.getMatrixFromQuaternion(orn)      # row-major body → world
        wx = r[0] * ang[0] + r[3] * ang[1] + r[6] * ang[2]
        wy = r[1] * ang[0] + r[4] * ang[1] + r[7] * ang[2]
        wz = r[2] * ang[0] + r[5] * ang[1] + r[8] * ang[2]
        joints = pb.getJointStates(body, ALL_JOINTS, physicsClientId=cid)
        links = pb.getLinkStates(body, ALL_JOINTS, computeLinkVelocity=1,
                                 computeForwardKinematics=1, physicsClientId=cid)
        vz_sum = self.base_mass * vel[2]
        for m, link in zip(self.link_masses, links, strict=True):
            vz_sum += m * link[6][2]
        total = self.base_mass + sum(self.link_masses)
        touching = set()
        for pt in pb.getContactPoints(bodyA=body, physicsClientId=cid):
            if pt[8] <= 0.0 or pt[9] > 0.0:
                touching.add(pt[3])
        return State(
            pos=pos, vel=vel, roll=roll, pitch=-pitch_y, yaw=yaw,
            roll_rate=wx, pitch_rate=-wy, yaw_rate=wz,
            stroke=tuple(joints[i][0] for i in range(4)),
            wheel_speed=tuple(joints[4 + i][1] for i in range(4)),
            wheel_pos=tuple(links[4 + i][0] for i in range(4)),
            vz_massavg=vz_sum / total,
            contact=tuple(j in touching for j in WHEEL_JOINTS),
            contact_body=-1 in touching,
        )
