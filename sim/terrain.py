"""Ramp profiles (paper Sec. IV and Fig. 2b; docs/platform.md, terrain) as (x, z) polylines
and meshes.

The ground, the gap floor and the flat landing are one plane at z = 0 (θ_surf = 0).  A
ramp is a static concave triangle mesh extruded across y from its (x, z) profile:

- tabletop: concave entry fillet (radius R_f, tangent to the ground at x = 0), straight
  face at α up to the rise, abrupt termination (vertical back face, no convex lip);
- kicker: as tabletop, but the face rolls over a convex exit lip of radius R and arc
  length s, so it leaves at α − s/R;
- washboard: sinusoidal bumps ending at the fillet start (roughness flag true).

Arcs are cut into facets of at most ``facet_deg`` (0.25–0.5°, docs/platform.md, terrain).
The landing zone starts ``gap_m`` beyond the back face; it is recorded, the surface there is
the plane.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from sim.native import load as load_native
from sim.protocol_files import PROTOCOL_DIR, read_yaml

TERRAIN_YAML = PROTOCOL_DIR / "terrain.yaml"
PROFILES = ("flat", "tabletop", "kicker")
_REACH_M = 1.0      # the nearest-point search is exact within this distance of the surface


@functools.cache
def _mesh_section() -> tuple:
    return tuple(read_yaml(TERRAIN_YAML)["mesh"].items())


def load_mesh_defaults() -> dict:
    """The ``mesh`` section of protocol/terrain.yaml (facet size, width, bump sampling),
    read once per process."""
    return dict(_mesh_section())


@dataclass(frozen=True)
class Terrain:
    """A resolved profile.  x = 0 is the fillet start (a run's start: ``sim.spec.start_x``)."""

    profile: str
    angle: float                     # face angle α (rad); 0 on flat
    rise: float
    fillet_radius: float
    lip_radius: float | None
    lip_arc: float | None
    gap: float
    washboard: tuple[float, float, int] | None   # amplitude (m), wavelength (m), count
    points: tuple[tuple[float, float], ...]      # surface polyline up to the lip top
    face_start_x: float              # end of the fillet, start of the straight face
    lip_x: float | None              # ramp termination (top of the back face); None on flat
    width: float
    theta_surf: float = 0.0          # landing-surface pitch (flat landing)
    washboard_points: int = 0        # points of ``points`` before the fillet
    fillet_facets: int = 0
    lip_facets: int = 0
    lip_centre: tuple[float, float] | None = None   # centre of the kicker lip's arc

    fillet_start_x: float = 0.0

    @property
    def landing_zone_x(self) -> float:
        return math.nan if self.lip_x is None else self.lip_x + self.gap

    @property
    def rough(self) -> bool:
        return self.washboard is not None

    @property
    def exit_angle(self) -> float:
        """Surface angle at the termination (α on a tabletop, α − s/R on a kicker)."""
        if self.lip_radius is None:
            return self.angle
        return self.angle - self.lip_arc / self.lip_radius

    def surface_height(self, x: float) -> float:
        """Height of the top surface at x (the plane outside the ramp)."""
        if self.lip_x is None or x <= self.points[0][0] or x > self.lip_x:
            return 0.0
        xs, zs = self._xz
        return float(np.interp(x, xs, zs))

    @functools.cached_property
    def _xz(self) -> tuple[np.ndarray, np.ndarray]:
        arr = np.asarray(self.points)
        return arr[:, 0], arr[:, 1]

    @functools.cached_property
    def search(self):
        """The nearest-point search: the compiled ``Profile`` of ``sim.native`` over
        ``segments``, with where to look for candidates."""
        if self.lip_x is None:
            return load_native().Profile((), (), (), None, 0.0, 0.0)
        segments = self.segments
        nw, nf, nl = self.washboard_points, self.fillet_facets, self.lip_facets
        face = nw + nf + 1
        arcs = [(nw + 1, nf, 0.0, self.fillet_radius, self.fillet_radius, 1.0, -1.0, 0.0,
                 self.angle / nf)]
        if nl:
            r, sweep = self.lip_radius, self.lip_arc / self.lip_radius
            arcs.append((face + 1, nl, *self.lip_centre, r, -1.0, 1.0, self.angle,
                         -sweep / nl))
        strip = None
        if nw:
            _, lam, count = self.washboard
            strip = (1, nw, -count * lam, lam * count / nw)
        singles = (0, face, len(segments) - 2, len(segments) - 1)
        return load_native().Profile(segments, singles, arcs, strip,
                                     self.points[0][0] - 2.0 * _REACH_M,
                                     self.lip_x + 2.0 * _REACH_M)

    @functools.cached_property
    def segments(self) -> tuple[tuple[float, float, float, float, float], ...]:
        """The profile as segments (x0, z0, dx, dz, 1/length²) in order: the ground before
        the ramp (``2 _REACH_M`` long), the washboard, the fillet facets, the face, the lip
        facets, the back face, the ground after it (``2 _REACH_M``).  Beyond them the
        profile is the plane z = 0, more than ``2 _REACH_M`` from the ramp."""
        if self.lip_x is None:
            return ()
        rows = [(self.points[0][0] - 2.0 * _REACH_M, 0.0), *self.points, (self.lip_x, 0.0),
                (self.lip_x + 2.0 * _REACH_M, 0.0)]
        out = []
        for (x0, z0), (x1, z1) in itertools.pairwise(rows):
            dx, dz = x1 - x0, z1 - z0
            out.append((x0, z0, dx, dz, 1.0 / (dx * dx + dz * dz)))
        return tuple(out)

    def nearest_point(self, x: float, z: float) -> tuple[float, float, float]:
        """Nearest profile point (px, pz) to (x, z) and the signed distance to it (m,
        negative inside the ramp), exact within ``_REACH_M`` of the surface (the tyre
        contact search); the plane z = 0 beyond the ends of ``segments``.

        Constant time (``sim/native/forces.c``): the candidates are the single segments
        (ground either side, face, back face), the fillet and lip facets about the point's
        angle from the arc's centre and their neighbours, and the washboard facets within
        the distance found so far; ties go to the earlier segment in profile order, so the
        result is that of a scan of every segment (tests/sim/test_terrain.py, on a dense
        grid).

        The ramp is the region under its top surface (a height field with a vertical back
        face), so the sign is that of z − h(x), h the height of the top surface at x (the
        first segment in profile order that spans x; the plane outside the ramp).  The
        side of the *nearest* segment is not the sign: where the nearest point is the lip
        vertex, the face segment and the back face tie, and a point past the lip below the
        face's extension lies to the face's right although it is in the air.  That misread
        once turned a wheel 1.3 m above the landing plane into a 1.3 m tyre deflection
        (docs/platform.md, "Terrain").
        """
        return self.search.nearest_point(x, z)

    def mesh(self) -> tuple[list[list[float]], list[int]]:
        """Vertices and triangle indices of the ramp (top surface and back face).

        Mirror-symmetric about y = 0: every profile point has vertices at y = −w/2, 0, +w/2
        and the two half-strips are split along mirrored diagonals, so a wheel at +y meets
        the mirror image of the triangles a wheel at −y meets (a single diagonal across the
        full width made the left and right contacts differ: roll symmetry, docs/platform.md).
        """
        half = self.width / 2.0
        vertices: list[list[float]] = []
        rows = [*self.points, (self.lip_x, 0.0)]
        for x, z in rows:
            vertices += [[x, -half, z], [x, 0.0, z], [x, half, z]]
        indices: list[int] = []
        for i in range(len(rows) - 1):
            r0, m0, l0 = 3 * i, 3 * i + 1, 3 * i + 2
            r1, m1, l1 = r0 + 3, m0 + 3, l0 + 3
            indices += [m0, r0, r1, m0, r1, m1]      # right half (y < 0)
            indices += [m0, m1, l1, m0, l1, l0]      # left half, mirrored diagonal m0–l1
        return vertices, indices

def _arc_steps(sweep: float, facet_deg: float) -> int:
    return max(1, math.ceil(math.degrees(sweep) / facet_deg - 1e-9))


def build_terrain(t: Mapping, mesh: Mapping) -> Terrain:
    """Profile geometry from a validated terrain mapping (see sim.spec)."""
    if t["profile"] == "flat":
        return Terrain(profile="flat", angle=0.0, rise=0.0, fillet_radius=0.0,
                       lip_radius=None, lip_arc=None, gap=0.0, washboard=None,
                       points=((0.0, 0.0),), face_start_x=math.nan, lip_x=None,
                       width=float(mesh["width_m"]))
    facet = float(mesh["facet_deg"])
    alpha = math.radians(t["angle_deg"])
    rise, r_f = float(t["rise_m"]), float(t["fillet_radius_m"])
    pts: list[tuple[float, float]] = []
    wb = t.get("washboard")
    washboard = None
    n_w = n_l = 0
    centre = None
    if wb:
        amp, lam, count = float(wb["amplitude_m"]), float(wb["wavelength_m"]), int(wb["count"])
        washboard = (amp, lam, count)
        n_w = int(mesh["washboard_points_per_wavelength"]) * count
        for k in range(n_w):
            x = -count * lam + k * lam * count / n_w
            pts.append((x, amp * 0.5 * (1.0 - math.cos(2.0 * math.pi * x / lam))))
    n_f = _arc_steps(alpha, facet)
    for k in range(n_f + 1):
        phi = alpha * k / n_f
        pts.append((r_f * math.sin(phi), r_f * (1.0 - math.cos(phi))))
    face_start_x, z_face0 = pts[-1]
    lip_rise = 0.0
    if t["profile"] == "kicker":
        r_l, arc = float(t["lip_radius_m"]), float(t["lip_arc_m"])
        sweep = arc / r_l
        lip_rise = r_l * (math.cos(alpha - sweep) - math.cos(alpha))
    z_face1 = rise - lip_rise
    x_face1 = face_start_x + (z_face1 - z_face0) / math.tan(alpha)
    pts.append((x_face1, z_face1))
    if t["profile"] == "kicker":
        cx, cz = centre = (x_face1 + r_l * math.sin(alpha), z_face1 - r_l * math.cos(alpha))
        n_l = _arc_steps(sweep, facet)
        for k in range(1, n_l + 1):
            phi = alpha - sweep * k / n_l
            pts.append((cx - r_l * math.sin(phi), cz + r_l * math.cos(phi)))
    return Terrain(
        profile=t["profile"], angle=alpha, rise=rise, fillet_radius=r_f,
        lip_radius=t.get("lip_radius_m"), lip_arc=t.get("lip_arc_m"),
        gap=float(t["gap_m"]), washboard=washboard,
        points=tuple(pts), face_start_x=face_start_x, lip_x=pts[-1][0],
        width=float(mesh["width_m"]), washboard_points=n_w, fillet_facets=n_f,
        lip_facets=n_l, lip_centre=centre)


def face_rise_m(t: Mapping) -> float:
    """Rise left for the straight face after fillet and lip; must be > 0: a profile with
    R_f (1 − cos α) ≥ rise has no straight face and is rejected (docs/platform.md, terrain)."""
    alpha = math.radians(t["angle_deg"])
    left = t["rise_m"] - t["fillet_radius_m"] * (1.0 - math.cos(alpha))
    if t["profile"] == "kicker":
        sweep = t["lip_arc_m"] / t["lip_radius_m"]
        left -= t["lip_radius_m"] * (math.cos(alpha - sweep) - math.cos(alpha))
    return left
