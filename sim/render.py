"""Replays: re-simulate a recorded run and render side-view frames offscreen.

A replay runs the run spec exactly as the session did (same spec, same session nuisance,
so the same seed-drawn values) with a read-only per-step hook (``sim.run.StepHook``)
that records the car's pose at every control step; ``verify`` then compares the
re-simulated events with the recorded ones and refuses a replay that differs.

Frames are drawn with PyBullet's TinyRenderer (``ER_TINY_RENDERER``, CPU, no OpenGL) in
a *separate* DIRECT connection that holds only visual geometry: the ground plane, the
ramp (its top surface plus a solid side face, so it reads in a side view) and the car's
URDF, posed from the recorded base pose and joint positions.  The simulating connection
is only read, never changed.  The camera looks along +y from the car's left side and
follows its x; its height is halfway between the ground and the car (at least 1.5 m),
so the ramp stays in view.  ``strip`` composes the frames of one or more runs into one
PNG (matplotlib, Agg canvas), each frame labelled with its time and pitch in degrees.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pybullet as pb

from sim.run import Run
from sim.session import Session
from sim.spec import RunSpec, parse_run_spec
from sim.terrain import Terrain
from sim.vehicle import Vehicle, urdf_path
from sim.world import State, World

WIDTH, HEIGHT = 480, 300                 # default frame size (px)
CAMERA_DISTANCE_M = 16.0                 # camera to the car's plane (y = 0)
FOV_DEG = 40.0                           # vertical field of view
RAMP_RGBA = (0.55, 0.42, 0.30, 1.0)       # the ramp's side face
RAMP_TOP_RGBA = (0.78, 0.68, 0.52, 1.0)   # its riding surface
CHASSIS_RGBA = (0.80, 0.10, 0.10, 1.0)
WHEEL_RGBA = (0.10, 0.10, 0.10, 1.0)
POST_CONTACT_S = 0.5                     # the last default frame: first contact + 0.5 s


class ReplayMismatch(ValueError):
    """The re-simulated run differs from the recorded one."""


@dataclass(frozen=True)
class Pose:
    """The car at one control step: base pose and every joint position."""

    t_s: float
    pitch_rad: float
    base_pos: tuple[float, float, float]
    base_orn: tuple[float, float, float, float]
    joints: tuple[float, ...]


class PoseRecorder:
    """A ``sim.run.StepHook`` that records the car's pose at every step (reads only)."""

    def __init__(self) -> None:
        self.poses: list[Pose] = []

    def __call__(self, t: float, state: State, world: World) -> None:
        cid, body = world.client, world.body
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        n = pb.getNumJoints(body, physicsClientId=cid)
        joints = pb.getJointStates(body, list(range(n)), physicsClientId=cid)
        self.poses.append(Pose(t, state.pitch, tuple(pos), tuple(orn),
                               tuple(j[0] for j in joints)))


@dataclass(frozen=True)
class Frame:
    """One rendered frame: RGB image (h, w, 3 uint8), the car's pixel mask, the body id
    of every pixel (-1: background), its labels."""

    label: str
    t_s: float
    pitch_rad: float
    image: np.ndarray
    car_mask: np.ndarray
    bodies: np.ndarray | None = None


def replay(raw: Mapping, session_nuisance: Mapping | None = None) -> tuple[Run, list[Pose]]:
    """Re-simulate one run spec (as in a session spec) recording the pose at every step."""
    recorder = PoseRecorder()
    with Session(session_nuisance) as session:
        run = session.run(raw, on_step=recorder)
    return run, recorder.poses


def _missing(value) -> bool:
    return value is None or value is pd.NA or (isinstance(value, float | np.floating)
                                               and math.isnan(value))


def _same(a, b) -> bool:
    missing_a, missing_b = _missing(a), _missing(b)
    if missing_a or missing_b:
        return missing_a and missing_b
    if isinstance(a, bool | np.bool_) or isinstance(b, bool | np.bool_):
        return bool(a) == bool(b)
    if isinstance(a, int | float | np.number) and isinstance(b, int | float | np.number):
        return float(a) == float(b)
    return a == b


def verify(events: Mapping, recorded: Mapping, run_id: str = "") -> None:
    """Raise ``ReplayMismatch`` unless every event equals its recorded value exactly
    (missing values — None, NaN — match each other only)."""
    missing = [k for k in events if k not in recorded]
    if missing:
        raise ReplayMismatch(f"replay of {run_id}: events not in the record: "
                             f"{', '.join(sorted(missing))}")
    differ = [f"{k}: replay {events[k]!r} != recorded {recorded[k]!r}"
              for k in sorted(events) if not _same(events[k], recorded[k])]
    if differ:
        raise ReplayMismatch(f"replay of {run_id} differs from the recorded run "
                             f"({len(differ)} event(s)): " + "; ".join(differ[:5]))


def event_times(events: Mapping, poses: Sequence[Pose]) -> list[tuple[str, float]]:
    """Default frame times from a jump run's events: takeoff, apex, first contact and
    first contact + 0.5 s (clipped to the last step); events that did not happen are
    left out; a run without any (flat ground) gets four evenly spaced times."""
    out = []
    for label, key, offset in (("takeoff", "takeoff_t_s", 0.0), ("apex", "apex_t_s", 0.0),
                               ("first contact", "first_contact_t_s", 0.0),
                               (f"contact + {POST_CONTACT_S:g} s", "first_contact_t_s",
                                POST_CONTACT_S)):
        t = events.get(key, math.nan)
        if t is not None and math.isfinite(t):
            out.append((label, min(t + offset, poses[-1].t_s)))
    if not out:
        end = poses[-1].t_s
        out = [(f"{f:.0%} of run", f * end) for f in (0.0, 1 / 3, 2 / 3, 1.0)]
    return out


class Scene:
    """A DIRECT connection with visual geometry only: ground plane, ramp, the car."""

    def __init__(self, vehicle: Vehicle, terrain: Terrain):
        self.client = cid = pb.connect(pb.DIRECT)
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
        pb.createMultiBody(0.0, plane, physicsClientId=cid)
        self.ramp_bodies: list[int] = []
        if terrain.lip_x is not None:
            for (vertices, indices), rgba in zip(ramp_visual_meshes(terrain),
                                                 (RAMP_TOP_RGBA, RAMP_RGBA), strict=True):
                shape = pb.createVisualShape(pb.GEOM_MESH, vertices=vertices,
                                             indices=indices, rgbaColor=list(rgba),
                                             physicsClientId=cid)
                self.ramp_bodies.append(pb.createMultiBody(0.0, -1, shape,
                                                           physicsClientId=cid))
        self.car = pb.loadURDF(urdf_path(vehicle), physicsClientId=cid)
        self.n_joints = pb.getNumJoints(self.car, physicsClientId=cid)
        for link in range(-1, self.n_joints):
            pb.changeVisualShape(self.car, link, rgbaColor=list(
                CHASSIS_RGBA if link == -1 else WHEEL_RGBA), physicsClientId=cid)

    def render(self, pose: Pose, width: int = WIDTH, height: int = HEIGHT,
               label: str = "") -> Frame:
        cid = self.client
        pb.resetBasePositionAndOrientation(self.car, pose.base_pos, pose.base_orn,
                                           physicsClientId=cid)
        for j, q in enumerate(pose.joints):
            pb.resetJointState(self.car, j, q, 0.0, physicsClientId=cid)
        x, _, z = pose.base_pos
        z_cam = max(1.5, 0.5 * z)
        view = pb.computeViewMatrix([x, -CAMERA_DISTANCE_M, z_cam], [x, 0.0, z_cam],
                                    [0.0, 0.0, 1.0])
        proj = pb.computeProjectionMatrixFOV(FOV_DEG, width / height, 0.1,
                                             4.0 * CAMERA_DISTANCE_M)
        w, h, rgba, _, seg = pb.getCameraImage(width, height, view, proj,
                                               renderer=pb.ER_TINY_RENDERER,
                                               physicsClientId=cid)
        image = np.reshape(np.asarray(rgba, dtype=np.uint8), (h, w, 4))[:, :, :3].copy()
        seg = np.reshape(np.asarray(seg), (h, w))
        bodies = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        return Frame(label, pose.t_s, pose.pitch_rad, image, bodies == self.car, bodies)

    def close(self) -> None:
        if self.client is not None:
            pb.disconnect(physicsClientId=self.client)
            self.client = None

    def __enter__(self) -> Scene:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _two_sided(indices: list[int]) -> list[int]:
    return indices + [indices[j + k] for j in range(0, len(indices), 3) for k in (0, 2, 1)]


def ramp_visual_meshes(terrain: Terrain) -> tuple[tuple[list, list], tuple[list, list]]:
    """The ramp's riding surface (``Terrain.mesh``) and its side face at y = −w/2 (the
    camera's side), each with both windings so the TinyRenderer shows either side."""
    top_vertices, top_indices = terrain.mesh()
    rows = [*terrain.points, (terrain.lip_x, 0.0)]
    half = terrain.width / 2.0
    side_vertices = [v for x, z in rows for v in ([x, -half, z], [x, -half, 0.0])]
    side_indices = []
    for i in range(len(rows) - 1):
        a, b, c, d = (2 * i + k for k in range(4))
        side_indices += [a, b, c, c, b, d]
    return ((top_vertices, _two_sided(list(top_indices))),
            (side_vertices, _two_sided(side_indices)))


def _pose_at(poses: Sequence[Pose], t: float) -> Pose:
    return min(poses, key=lambda p: abs(p.t_s - t))


def render_run(spec: RunSpec, poses: Sequence[Pose], times: Sequence[tuple[str, float]],
               width: int = WIDTH, height: int = HEIGHT) -> list[Frame]:
    """Frames of a recorded pose sequence at ``times`` ((label, t) pairs; the nearest
    step is drawn)."""
    with Scene(spec.vehicle, spec.terrain) as scene:
        return [scene.render(_pose_at(poses, t), width, height, label) for label, t in times]


def replay_frames(raw: Mapping, session_nuisance: Mapping | None = None,
                  recorded: Mapping | None = None,
                  times: Sequence[tuple[str, float]] | None = None,
                  width: int = WIDTH, height: int = HEIGHT) -> tuple[Run, list[Frame]]:
    """Re-simulate ``raw``, verify it against ``recorded`` events (if given) and render
    frames at ``times`` (default: ``event_times``)."""
    run, poses = replay(raw, session_nuisance)
    if recorded is not None:
        verify(run.events, recorded, run.run_id)
    if not poses:
        raise ReplayMismatch(f"replay of {run.run_id}: no step recorded "
                             f"({run.events.get('reason')})")
    return run, render_run(parse_run_spec(raw, session_nuisance), poses,
                           times or event_times(run.events, poses), width, height)


def strip(rows: Sequence[tuple[str, Sequence[Frame]]], path: str | Path,
          title: str = "") -> None:
    """One PNG: a row of frames per run (``(row label, frames)``), each frame titled
    with its event, time and pitch in degrees."""
    # deferred: matplotlib costs ~0.7 s; replay() and verify() do not draw
    from matplotlib.figure import Figure

    n_cols = max(len(frames) for _, frames in rows)
    h, w = rows[0][1][0].image.shape[:2]
    scale = 3.2 / w
    fig = Figure(figsize=(n_cols * w * scale, len(rows) * (h * scale + 0.45) + 0.4))
    axes = fig.subplots(len(rows), n_cols, squeeze=False)
    for r, (row_label, frames) in enumerate(rows):
        for c in range(n_cols):
            ax = axes[r][c]
            ax.set_xticks([])
            ax.set_yticks([])
            if c >= len(frames):
                ax.set_visible(False)
                continue
            f = frames[c]
            ax.imshow(f.image, interpolation="nearest")
            ax.set_title(f"{f.label}\nt = {f.t_s:.2f} s, pitch {math.degrees(f.pitch_rad):+.1f}°",
                         fontsize=8)
            if c == 0:
                ax.set_ylabel(row_label, fontsize=9)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})
