"""The per-sub-step force laws of one run, in Python: the readable form of the compiled
kernel ``sim/native/forces.c`` (docs/platform.md, compiled force kernel).

``ForceLaws`` holds one run's force state (the slewed element per corner, the tyre
bristles, the aerodynamic impulse); its ``step`` runs the 1 ms sub-steps of one control
step, turning PyBullet's joint, link and base states into the efforts it applies:

- element force per corner (N, + extends): F = k (q_free + w(u) − q) − c± q̇ + stop(q),
  w(u) the element's wheel-side offset (``sim.vehicle.Vehicle.wheel_offset``), c± the
  damper rate in rebound (q̇ > 0: c₊ = 2rc/(1+r)) or compression (c₋ = 2c/(1+r)), r the
  ``damper_rebound_ratio``; stop(q) = c_stop · pen² over the last ``stop_zone`` of travel at
  either end, the bump stop also damped, − d_stop (pen / zone) q̇, times the
  ``stop_rebound_damping`` fraction while the corner extends (q̇ > 0);
- wheel torque: the command clipped to the motor envelope (``sim.physics.motor``) plus the
  spin-down drag (``sim.physics.wheel_drag``);
- tyre force on each wheel at its contact point (``sim.physics.tyre``);
- aerodynamic force on the chassis at its centre of pressure (``sim.physics.aero``).

The compiled kernel does the same floating-point operations in the same order (a run is
bit-identical with either; tests/sim/test_native.py), so this module is where to read and
change a law; a change here must be made in ``forces.c`` too.  Magnitudes are
√(a² + b²), not ``math.hypot`` (whose CPython algorithm C's libm does not share).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import pybullet as pb

from sim.native import load as load_native
from sim.physics import aero, motor, tyre, wheel_drag
from sim.terrain import Terrain
from sim.vehicle import Vehicle


class ForceLaws:
    """One run's force laws and state (``sim.native`` ``Forces`` is the compiled twin)."""

    def __init__(self, vehicle: Vehicle, terrain: Terrain, dt: float, damper_rate: float,
                 mu: float, total_mass: float):
        v = vehicle
        self.vehicle, self.terrain, self.dt = v, terrain, dt
        self.du = v.slew_per_s * dt
        self.k, self.q_free = v.spring_rate, v.free_extension
        self.c_compression, self.c_rebound = v.damper_rates(damper_rate)
        self.bump_on, self.droop_on = v.travel_bump + v.stop_zone, v.travel_droop - v.stop_zone
        self.c_stop, self.d_stop = v.stop_coeff, v.stop_damping / v.stop_zone
        self.d_stop_rebound = self.d_stop * v.stop_rebound_damping
        self.mu, self.total_mass = mu, total_mass
        self.r_free = v.wheel_radius + v.tyre_reference_deflection
        self.element_u = [0.0, 0.0, 0.0, 0.0]
        self.tyre_slide = [[0.0, 0.0] for _ in range(4)]
        self.tyre_contact = [False] * 4
        self.tyre_deflection = [0.0] * 4
        self.aero_dvz = 0.0

    def bind(self, pybullet, client: int, body: int, joints: Sequence[int],
             wheels: Sequence[int]) -> None:
        """The world ``step`` drives: PyBullet's functions (as the module holds them now),
        the connection, the car, its 8 joints (4 elements, 4 wheels) and the wheel links."""
        self.pb, self.client, self.body = pybullet, client, body
        self.joints, self.wheels = list(joints), list(wheels)

    def step(self, wheel_torque: Sequence[float], u_cmd: Sequence[float], substeps: int
             ) -> None:
        """The ``substeps`` 1 ms sub-steps of one control step, each: getJointStates, the
        joint efforts by setJointMotorControlArray (TORQUE_CONTROL); with tyres
        getLinkStates and applyExternalForce per loaded wheel; with aero
        getBasePositionAndOrientation, getBaseVelocity and applyExternalForce; then
        stepSimulation.  A reordered or dropped ``getLinkStates(...,
        computeForwardKinematics=1)`` changes the trajectory in the last bit."""
        p, cid, body, joints, wheels = self.pb, self.client, self.body, self.joints, self.wheels
        get_states, control, advance = p.getJointStates, p.setJointMotorControlArray, \
            p.stepSimulation
        get_links, push = p.getLinkStates, p.applyExternalForce
        torque, world = p.TORQUE_CONTROL, p.WORLD_FRAME
        ph = self.vehicle.physics
        for _ in range(substeps):
            states = get_states(body, joints, physicsClientId=cid)
            control(body, joints, torque, forces=self.joint_forces(u_cmd, wheel_torque, states),
                    physicsClientId=cid)
            if ph.tyre.enabled:
                links = get_links(body, wheels, computeLinkVelocity=1,
                                  computeForwardKinematics=1, physicsClientId=cid)
                for j, applied in zip(wheels, self.tyres(links), strict=True):
                    if applied is not None:
                        push(body, j, applied[0], applied[1], world, physicsClientId=cid)
            if ph.aero.enabled:
                pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
                vel, _ = p.getBaseVelocity(body, physicsClientId=cid)
                force, at = self.aero(pos, orn, vel)
                push(body, -1, force, at, world, physicsClientId=cid)
            advance(physicsClientId=cid)

    def place(self) -> None:
        """Reset the tyre bristles and the aerodynamic impulse (``World.place``)."""
        self.tyre_slide = [[0.0, 0.0] for _ in range(4)]
        self.aero_dvz = 0.0

    def joint_forces(self, u_cmd: Sequence[float], wheel_torque: Sequence[float],
                     joint_states: Sequence) -> list[float]:
        """The 8 joint efforts of one sub-step (4 elements in N, 4 wheels in N·m), with each
        element slewed toward ``u_cmd`` at the slew limit first."""
        v, element, du = self.vehicle, self.element_u, self.du
        ph = v.physics
        for i in range(4):
            e = u_cmd[i] - element[i]
            if e != 0.0:
                element[i] += du if e > du else (-du if e < -du else e)
        forces = []
        for i in range(4):
            q, qd = joint_states[i][0], joint_states[i][1]
            rebound = qd > 0.0
            c = self.c_rebound if rebound else self.c_compression
            f = self.k * (self.q_free + v.wheel_offset(element[i]) - q) - c * qd
            if q < self.bump_on:
                pen = self.bump_on - q
                d = self.d_stop_rebound if rebound else self.d_stop
                f += self.c_stop * pen * pen - d * pen * qd
            elif q > self.droop_on:
                pen = q - self.droop_on
                f -= self.c_stop * pen * pen
            forces.append(f)
        for i in range(4):
            spin = joint_states[4 + i][1]
            tau = wheel_torque[i]
            if ph.motor.enabled:
                tau = motor.limit(ph.motor, tau, spin)
            if ph.wheel_drag.enabled:
                tau += wheel_drag.drag_torque(ph.wheel_drag, spin)
            forces.append(tau)
        return forces

    def tyres(self, link_states: Sequence) -> list:
        """Per wheel: None (off the ground) or the tyre force and its point of application
        (world frame), from the wheel links' states (getLinkStates with velocities)."""
        p, r_free = self.vehicle.physics.tyre, self.r_free
        out = []
        for i, lk in enumerate(link_states):
            c, vel, ang = lk[0], lk[6], lk[7]
            px, pz, dist = self.terrain.nearest_point(c[0], c[2])
            deflection = r_free - dist
            self.tyre_deflection[i] = max(0.0, deflection)
            if deflection <= 0.0:
                self.tyre_contact[i] = False
                self.tyre_slide[i] = [0.0, 0.0]
                out.append(None)
                continue
            ex, ez = c[0] - px, c[2] - pz
            norm = math.sqrt(ex * ex + ez * ez)
            sign = 1.0 if dist >= 0.0 else -1.0
            nx, nz = sign * ex / norm, sign * ez / norm
            f_n = tyre.normal_force(p, deflection, -(vel[0] * nx + vel[2] * nz))
            self.tyre_contact[i] = f_n > 0.0
            # rim point at the contact: r = −n (r_free − δ); v_P = v_c + ω × r
            arm = r_free - deflection
            rx, rz = -nx * arm, -nz * arm
            vpx = vel[0] + ang[1] * rz
            vpy = vel[1] + ang[2] * rx - ang[0] * rz
            vpz = vel[2] - ang[1] * rx
            m = pb.getMatrixFromQuaternion(lk[1])
            ax, ay, az = m[1], m[4], m[7]                  # spin axis (link y) in world
            lx, ly, lz = ay * nz, az * nx - ax * nz, -ay * nx      # a × n
            ln = math.sqrt(lx * lx + ly * ly + lz * lz)
            lx, ly, lz = lx / ln, ly / ln, lz / ln
            tx, ty, tz = -nz * ly, nz * lx - nx * lz, nx * ly      # n × t_long
            slip = (vpx * lx + vpy * ly + vpz * lz, vpx * tx + vpy * ty + vpz * tz)
            f_long, f_lat = tyre.tangential_force(p, self.tyre_slide[i], slip, self.dt,
                                                  self.mu * f_n)
            force = (f_n * nx + f_long * lx + f_lat * tx, f_long * ly + f_lat * ty,
                     f_n * nz + f_long * lz + f_lat * tz)
            out.append((force, (c[0] + rx, c[1], c[2] + rz)))
        return out

    def aero(self, pos: Sequence[float], orn: Sequence[float],
             vel: Sequence[float]) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Aerodynamic force on the chassis and its point (the centre of pressure; world
        frame) from the base pose and velocity; adds F_z dt / m_total to ``aero_dvz``."""
        p = self.vehicle.physics.aero
        r = pb.getMatrixFromQuaternion(orn)      # row-major body → world
        vb = (r[0] * vel[0] + r[3] * vel[1] + r[6] * vel[2],
              r[1] * vel[0] + r[4] * vel[1] + r[7] * vel[2],
              r[2] * vel[0] + r[5] * vel[1] + r[8] * vel[2])
        fb = aero.body_force(p, vb)
        fw = (r[0] * fb[0] + r[1] * fb[1] + r[2] * fb[2],
              r[3] * fb[0] + r[4] * fb[1] + r[5] * fb[2],
              r[6] * fb[0] + r[7] * fb[1] + r[8] * fb[2])
        x_cp = p.centre_of_pressure_x_m
        self.aero_dvz += fw[2] * self.dt / self.total_mass
        return fw, (pos[0] + r[0] * x_cp, pos[1] + r[3] * x_cp, pos[2] + r[6] * x_cp)


def compiled(vehicle: Vehicle, terrain: Terrain, dt: float, damper_rate: float, mu: float,
             total_mass: float):
    """The compiled ``Forces`` of ``sim.native`` with the parameters ``ForceLaws`` takes."""
    v, ph = vehicle, vehicle.physics
    c_compression, c_rebound = v.damper_rates(damper_rate)
    d_stop = v.stop_damping / v.stop_zone
    return load_native().Forces(
        terrain.search, dt=dt, slew_per_s=v.slew_per_s, spring_rate=v.spring_rate,
        damper_compression=c_compression, damper_rebound=c_rebound,
        free_extension=v.free_extension,
        bump_on=v.travel_bump + v.stop_zone, droop_on=v.travel_droop - v.stop_zone,
        stop_coeff=v.stop_coeff, stop_damping_per_zone=d_stop,
        stop_rebound_damping_per_zone=d_stop * v.stop_rebound_damping,
        offset_scale=v.stroke_ratio * v.element_length, motion_ratio=v.motion_ratio,
        progressive_coeff=v.progressive_coeff,
        motor_on=ph.motor.enabled, peak_torque=ph.motor.peak_torque_nm,
        peak_power=ph.motor.peak_power_w,
        drag_on=ph.wheel_drag.enabled, coulomb=ph.wheel_drag.coulomb_nm,
        viscous=ph.wheel_drag.viscous_nms, smoothing=ph.wheel_drag.smoothing_radps,
        tyre_on=ph.tyre.enabled, tyre_k=ph.tyre.stiffness_npm,
        tyre_k2=ph.tyre.progressive_npm2, tyre_c=ph.tyre.damping_nspm,
        tyre_k_long=ph.tyre.longitudinal_stiffness_npm,
        tyre_k_lat=ph.tyre.lateral_stiffness_npm, tyre_c_t=ph.tyre.tangential_damping_nspm,
        free_radius=v.wheel_radius + v.tyre_reference_deflection, mu=mu,
        aero_on=ph.aero.enabled, air_density=ph.aero.air_density_kgpm3,
        cda_x=ph.aero.drag_area_x_m2, cda_y=ph.aero.drag_area_y_m2,
        cda_z=ph.aero.drag_area_z_m2, x_cp=ph.aero.centre_of_pressure_x_m,
        total_mass=total_mass)
