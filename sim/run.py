"""One run: the 100 Hz control loop over 1 ms physics (paper Sec. III-A, III-C;
docs/platform.md, run phases).

Phases: P0 ground approach, P1 airborne, P2 landing window, STOP refusal standstill.

- The car starts ``approach.settle_s`` at its target speed before its latch point
  (``sim.spec.start_x``; plus the pair-level start offset), at static ride height and
  already rolling at the commanded target speed; the proportional speed law then holds
  that target (9–19.5 m/s, paper Sec. IV).
- Decision latch: once the COM is within d_latch = max(v t_act, v²/(2 a_brake,stop) +
  d_margin) of the lip (on flat: at t = 0) the speed gate (if on) decides and
  ``sim.control.latch.choose_ground_action`` picks the ground action, once.
- Liftoff: after the COM reaches the fillet, no wheel in contact for ``liftoff_steps``
  control steps; the takeoff state is the last step with a wheel in contact (and feeds
  ``sim.control.latch.liftoff_events``: the selector's realized audit).  Apex: first
  P1 step with mass-averaged v_z ≤ 0.  First contact: first step from the apex on with a
  wheel or the chassis touching.  The run ends ``post_contact_window_s`` after first
  contact, ``stop_hold_s`` after a refusal standstill, or at the timeout (a normal end on
  flat, ``timeout`` otherwise).
- In P1 the airborne law (DART or none: wheels coast) drives the wheels; in P2 the wheels
  coast.  The spin guard limits every command except in the ``dart_unguarded`` ablation.
- Element command: the ground action's schedule from the latch, ``airborne_u`` (if given)
  from liftoff, ``landing_u`` (if given) from the apex through P2 (the landing trigger,
  recorded as ``landing_cmd_t_s``; our choice, docs/platform.md: a command from first
  contact could not change first-contact pitch).
- NaN states, tunnelling (a wheel centre more than half a radius under the surface or the
  COM under it) and exceptions end the run incomplete with a reason; nothing is raised.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from sim.control.approach import SpeedController, distribute, latch_distance
from sim.control.dart import dart_torque, remaining_flight_time, spin_guard
from sim.control.gate import speed_gate
from sim.control.latch import (
    LatchState,
    MeasuredTakeoff,
    choose_ground_action,
    latch_events,
    liftoff_events,
)
from sim.control.presets import ElementSchedule
from sim.spec import CONTROL_DT_S, RunSpec
from sim.telemetry import Trace, new_events
from sim.vehicle import CORNERS, GRAVITY_MPS2
from sim.world import State, World

if TYPE_CHECKING:
    import pandas as pd


@dataclass
class Run:
    """Result of one run (docs/interfaces.md, run output): ``telemetry`` holds the trace
    rows as column lists, ``trace`` is them as a DataFrame (built on first use, so a
    session process that writes Arrow never imports pandas)."""

    run_id: str
    spec: dict
    telemetry: Trace
    events: dict

    @functools.cached_property
    def trace(self) -> pd.DataFrame:
        return self.telemetry.frame()


StepHook = Callable[[float, State, World], None]
"""Optional per-step observer ``on_step(t, state, world)``: called once per trace row,
after the row is recorded and before the world steps.  It may read the world (sim.render
records poses) but must not change it."""


def _tunnelling(s: State, spec: RunSpec) -> bool:
    terrain, r = spec.terrain, spec.vehicle.wheel_radius
    for x, _, z in s.wheel_pos:
        if z < terrain.surface_height(x) - 0.5 * r:
            return True
    return s.pos[2] < terrain.surface_height(s.pos[0])


def start_world(client: int, spec: RunSpec, forces: str = "compiled") -> World:
    """The run's world in connection ``client``, the car placed at its start, rolling at
    the target speed (what a run starts from; benchmarks/bench_sim.py replays from it)."""
    nz = spec.nuisance
    world = World(client, spec.vehicle, spec.terrain, spec.physics_dt_s, spec.substeps,
                  friction_scale=nz["friction_scale"], damper_scale=nz["damper_scale"],
                  forces=forces)
    world.place(spec.start_x_m + nz["start_offset_m"], spec.target_speed_mps)
    return world


class _Loop:
    """State of one run's control loop."""

    def __init__(self, client: int, spec: RunSpec, on_step: StepHook | None = None,
                 forces: str = "compiled"):
        self.spec = spec
        self.on_step = on_step
        veh, ter = spec.vehicle, spec.terrain
        self.veh, self.ter = veh, ter
        self.world = start_world(client, spec, forces)
        self.speed = SpeedController(veh, spec.target_speed_mps)
        self.events = new_events()
        self.trace = Trace()
        self.phase = "P0"
        self.action = None
        self.schedule: ElementSchedule | None = None
        self.refusing = False
        self.airborne_count = 0
        self.history: list[State] = []
        self.t_end = math.inf
        self.max_spin = 0.0
        ev = self.events
        ev["theta_surf_rad"] = ter.theta_surf
        if ter.lip_x is not None:
            ev.update(lip_x_m=ter.lip_x, face_start_x_m=ter.face_start_x,
                      fillet_start_x_m=ter.fillet_start_x, landing_zone_x_m=ter.landing_zone_x)

    # -- decisions ---------------------------------------------------------------------
    def _latch(self, t: float, s: State, v: float, d_lip: float, d_latch: float) -> None:
        spec, ap, ev, ter = self.spec, self.veh.approach, self.events, self.ter
        ev.update(latch_t_s=t, latch_x_m=s.pos[0], d_latch_m=d_latch, entry_speed_mps=v)
        planned = v
        if spec.speed_gate:
            runway = ter.fillet_start_x - s.pos[0]
            gate = speed_gate(spec.params["gate_table"], v, runway, ap["a_brake_shape_mps2"])
            ev["gate_decision"] = gate.decision
            if gate.decision == "reshape":
                ev["gate_target_mps"] = planned = gate.target_mps
                self.speed.brake(t, v, gate.target_mps, ap["a_brake_shape_mps2"])
            elif gate.decision == "refuse":
                ev["gate_target_mps"] = 0.0
                self.speed.brake(t, v, 0.0, ap["a_brake_stop_mps2"])
                self.refusing = True
                ev["action_executed"] = "refuse"
                return
        latch = LatchState(
            t_s=t, x_m=s.pos[0], speed_mps=v, planned_speed_mps=planned, pitch_rad=s.pitch,
            pitch_rate_radps=s.pitch_rate, wheel_speed_radps=s.wheel_speed,
            d_lip_m=d_lip, d_latch_m=d_latch, profile=ter.profile,
            angle_deg=math.degrees(ter.angle), rise_m=ter.rise, lip_radius_m=ter.lip_radius,
            lip_arc_m=ter.lip_arc, exit_angle_deg=math.degrees(ter.exit_angle),
            rough=ter.rough)
        self.action = choose_ground_action(spec.action, latch, spec.params)
        self.schedule = ElementSchedule(self.action)
        ev["action_executed"] = self.action.name
        ev.update(latch_events(spec.action, spec.params, self.action))

    def _liftoff(self, k: int) -> None:
        n = int(self.veh.run["liftoff_steps"])
        take = self.history[-(n + 1)]
        ev = self.events
        ev["liftoff_t_s"] = (k - n + 1) * CONTROL_DT_S
        ev["takeoff_t_s"] = (k - n) * CONTROL_DT_S
        ev.update(takeoff_v_mps=take.speed, takeoff_pitch_rad=take.pitch,
                  takeoff_pitch_rate_radps=take.pitch_rate)
        for i, c in enumerate(CORNERS):
            ev[f"takeoff_wheel_speed_radps_{c}"] = take.wheel_speed[i]
        if self.action is not None:
            ev.update(liftoff_events(self.spec.action, self.spec.params, self.action,
                                     MeasuredTakeoff(take.pitch, take.pitch_rate,
                                                     tuple(take.wheel_speed))))
        for row in range(k - n + 1, k):
            self.trace.set_phase(row, "P1")
        self.phase = "P1"

    def _transitions(self, k: int, t: float, s: State) -> str | None:
        """Advance the phase machine; return an end reason or None."""
        ev, ter, ap = self.events, self.ter, self.veh.approach
        if self.phase == "P0" and ter.lip_x is not None and s.pos[0] >= ter.fillet_start_x:
            self.airborne_count = 0 if any(s.contact) else self.airborne_count + 1
            if self.airborne_count >= self.veh.run["liftoff_steps"]:
                self._liftoff(k)
        if self.phase == "P1":
            if math.isnan(ev["apex_t_s"]) and s.vz_massavg <= 0.0:
                ev["apex_t_s"] = t
                if self.spec.params["landing_u"] is not None:
                    ev["landing_cmd_t_s"] = t
            if not math.isnan(ev["apex_t_s"]) and (any(s.contact) or s.contact_body):
                ev.update(first_contact_t_s=t, first_contact_pitch_rad=s.pitch,
                          first_contact_roll_rad=s.roll)
                self.phase = "P2"
                self.t_end = t + self.veh.run["post_contact_window_s"]
        if self.refusing and self.phase == "P0" and s.forward_speed < ap["stop_speed_mps"]:
            self.phase = "STOP"
            self.t_end = t + ap["stop_hold_s"]
            ev["stop_margin_m"] = ter.lip_x - s.pos[0]
        if t >= self.t_end - 1e-9:
            return "refused" if self.phase == "STOP" else "ok"
        if t >= self.spec.timeout_s - 1e-9:
            return "ok" if ter.lip_x is None else "timeout"
        return None

    # -- commands ----------------------------------------------------------------------
    def _element_command(self, t: float, v: float, d_lip: float):
        """The four-corner element command of this step: the ground action's schedule
        (zero before the latch; it is advanced every step, its pulse bookkeeping included),
        overridden by ``airborne_u`` after liftoff and by ``landing_u`` once the landing
        trigger (apex) has fired."""
        p = self.spec.params
        u = (0.0, 0.0, 0.0, 0.0)
        if self.schedule is not None:
            u = self.schedule.command(t, d_lip / max(v, 0.1))
        if self.phase in ("P1", "P2") and p["airborne_u"] is not None:
            u = p["airborne_u"]
        if not math.isnan(self.events["landing_cmd_t_s"]):
            u = p["landing_u"]
        return u

    def _commands(self, t: float, s: State, v: float, d_lip: float):
        spec, veh, p = self.spec, self.veh, self.spec.params
        u = self._element_command(t, v, d_lip)
        if self.phase in ("P0", "STOP"):
            tau_mean = self.speed.torque(t, v)
            if 0.0 < p["throttle_cut_m"] and d_lip <= p["throttle_cut_m"] and tau_mean > 0.0:
                tau_mean = 0.0
            split = None
            if (self.action is not None and self.action.torque_split_front is not None
                    and s.pos[0] >= self.ter.fillet_start_x):
                split = self.action.torque_split_front
            bound = veh.drive_torque_max if tau_mean >= 0.0 else veh.brake_torque_max
            torque = distribute(tau_mean, split, bound)
        elif self.phase == "P1" and spec.airborne in ("dart", "dart_unguarded"):
            clearance = min(z for _, _, z in s.wheel_pos) - veh.wheel_radius
            t_rem = remaining_flight_time(clearance, s.vz_massavg, GRAVITY_MPS2)
            tau = dart_torque(s.pitch, s.pitch_rate, self.ter.theta_surf, t_rem,
                              p["dart_gain_nm_per_radps"], p["dart_t_min_s"],
                              veh.airborne_torque_max)
            torque = [tau, tau, tau, tau]
        else:
            torque = [0.0, 0.0, 0.0, 0.0]
        if spec.airborne != "dart_unguarded":
            torque = spin_guard(torque, s.wheel_speed, veh.spin_guard, CONTROL_DT_S,
                                veh.wheel_spin_inertia, veh.pitch_inertia)
        return torque, u

    def _bookkeeping(self, t: float, s: State) -> None:
        ev = self.events
        self.max_spin = max(self.max_spin, *(abs(w) for w in s.wheel_speed))
        if (self.action is not None and math.isnan(ev["preset_done_t_s"])
                and all(abs(e - c) < 1e-9 for e, c in
                        zip(self.world.element_u, self.action.u, strict=True))):
            ev["preset_done_t_s"] = t
            ev["preset_done_before_fillet"] = bool(s.wheel_pos[0][0] < self.ter.fillet_start_x
                                                   or self.ter.lip_x is None)
        if self.schedule is not None and self.schedule.pulse_start is not None:
            ev["pulse_start_t_s"] = self.schedule.pulse_start
            ev["pulse_end_t_s"] = self.schedule.pulse_end

    # -- loop --------------------------------------------------------------------------
    def run(self) -> None:
        ev, ter, ap = self.events, self.ter, self.veh.approach
        k = 0
        while True:
            t = k * CONTROL_DT_S
            s = self.world.state()
            if not s.finite():
                ev["reason"] = "nan"
                return
            self.history = [*self.history[-int(self.veh.run['liftoff_steps']):], s]
            v = s.forward_speed
            d_lip = math.inf if ter.lip_x is None else ter.lip_x - s.pos[0]
            if ev["action_executed"] == "none" and self.phase == "P0":
                d_latch = latch_distance(v, self.spec.t_act_s, ap["a_brake_stop_mps2"],
                                         ap["d_margin_m"])
                if ter.lip_x is None or d_lip <= d_latch:
                    self._latch(t, s, v, d_lip, math.nan if ter.lip_x is None else d_latch)
            end = self._transitions(k, t, s)
            torque, u = self._commands(t, s, v, d_lip)
            self.trace.append(t, self.phase, s, torque, u, self.world.element_u)
            if self.on_step is not None:
                self.on_step(t, s, self.world)
            self._bookkeeping(t, s)
            if _tunnelling(s, self.spec):
                ev["reason"] = "tunnelling"
                return
            if end is not None:
                ev["reason"] = end
                ev["complete"] = end in ("ok", "refused")
                return
            self.world.step(torque, list(u))
            k += 1


def execute(client: int, spec: RunSpec, raw: dict, on_step: StepHook | None = None,
            forces: str = "compiled") -> Run:
    """Run ``spec`` in connection ``client``; blow-ups end the run, never the session.

    ``on_step`` (optional, read-only) observes every step; without it nothing changes.
    ``forces``: the form of the force laws (sim.world.World)."""
    loop = None
    try:
        loop = _Loop(client, spec, on_step, forces)
        loop.run()
        events = loop.events
    except Exception as exc:   # a run that blows up is recorded, never raised
        events = loop.events if loop is not None else new_events()
        events["complete"] = False
        events["reason"] = f"error:{type(exc).__name__}: {exc}"
    trace = loop.trace if loop is not None else Trace()
    events["n_steps"] = len(trace)
    events["max_abs_wheel_speed_radps"] = loop.max_spin if loop is not None else math.nan
    return Run(run_id=spec.run_id, spec=raw, telemetry=trace, events=events)
