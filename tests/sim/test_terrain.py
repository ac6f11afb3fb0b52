"""Terrain profiles and meshes (paper Sec. IV, Fig. 2b; docs/platform.md, terrain)."""

import math

import numpy as np
import pytest

from sim.spec import parse_run_spec
from tests.sim.conftest import TABLETOP_35, jump_spec


def _terrain(**over):
    return parse_run_spec(jump_spec(terrain={**TABLETOP_35, **over})).terrain


def _slopes_deg(points):
    p = np.asarray(points)
    return np.degrees(np.arctan2(np.diff(p[:, 1]), np.diff(p[:, 0])))


def test_tabletop_profile():
    t = _terrain()
    slopes = _slopes_deg(t.points)
    assert t.points[0] == (0.0, 0.0) and t.points[-1][1] == pytest.approx(3.0)
    assert np.all(np.diff(slopes) >= -1e-9)                   # concave: slope rises
    assert np.abs(np.diff(slopes)).max() <= 0.5 + 1e-9        # facets ≤ 0.5°
    assert slopes[-1] == pytest.approx(35.0)
    assert t.face_start_x == pytest.approx(10.0 * math.sin(math.radians(35.0)))
    assert t.surface_height(t.lip_x + 0.01) == 0.0            # abrupt termination
    vertices, indices = t.mesh()
    assert len(indices) % 3 == 0 and max(indices) < len(vertices)


def test_kicker_lip_rolls_over():
    t = _terrain(profile="kicker", angle_deg=20.0, lip_radius_m=35.0, lip_arc_m=4.89)
    slopes = _slopes_deg(t.points)
    exit_deg = 20.0 - math.degrees(4.89 / 35.0)
    assert slopes[-1] == pytest.approx(exit_deg, abs=0.26)
    assert math.degrees(t.exit_angle) == pytest.approx(exit_deg)
    assert t.points[-1][1] == pytest.approx(3.0)
    arc = sum(math.dist(a, b) for a, b in zip(t.points[:-1], t.points[1:], strict=True)
              if math.degrees(math.atan2(b[1] - a[1], b[0] - a[0])) < 20.0 - 1e-6
              and a[0] > t.face_start_x)
    assert arc == pytest.approx(4.89, rel=0.01)


def test_washboard_bumps_before_the_fillet():
    t = _terrain(washboard={"amplitude_m": 0.04, "wavelength_m": 2.0, "count": 8})
    assert t.rough
    assert t.surface_height(-1.0) == pytest.approx(0.04)
    assert t.surface_height(-2.0) == pytest.approx(0.0, abs=1e-12)
    assert t.surface_height(-20.0) == 0.0


@pytest.mark.parametrize("rise", [3.0, 5.0, 7.0])
def test_rise_screening_profiles(rise):
    assert _terrain(rise_m=rise).points[-1][1] == pytest.approx(rise)


def test_signed_distance_past_the_lip_is_in_the_air():
    """Past the lip, at lip height, below the face's extended line: in the air (the
    nearest point is the lip vertex, where the face and the back face tie)."""
    t = _terrain(angle_deg=30.0)
    lip_z = t.points[-1][1]
    for dx, dz in ((1.1, 0.64), (0.5, 0.2), (0.05, 0.01)):
        px, pz, dist = t.nearest_point(t.lip_x + dx, lip_z + dz)
        assert (px, pz) == pytest.approx((t.lip_x, lip_z))
        assert dist == pytest.approx(math.hypot(dx, dz))
    assert t.nearest_point(t.lip_x + 0.3, 1.0)[2] == pytest.approx(0.3)    # beside the back face
    assert t.nearest_point(t.lip_x - 0.3, 1.0)[2] < 0.0                   # inside the ramp
    x_face = 0.5 * (t.face_start_x + t.lip_x)
    assert t.nearest_point(x_face, t.surface_height(x_face) - 0.05)[2] < 0.0
    assert t.nearest_point(x_face, t.surface_height(x_face) + 0.05)[2] > 0.0


@pytest.mark.parametrize("angle", [40.0, 45.0])
def test_slow_steep_jump_flies_its_ballistic_flight(angle, run_cached):
    """A slow jump off a steep tabletop (8 m/s) flies about a second, and once the wheels
    coast in the air (no torque, no contact) none spins up.  With the lip-vertex sign
    error the car 'landed' on the lip 0.3 s after liftoff and spun its wheels past
    400 rad/s."""
    terrain = {**TABLETOP_35, "angle_deg": angle}
    run = run_cached(jump_spec(angle, 8.0, terrain=terrain))
    ev, trace = run.events, run.trace
    assert ev["reason"] == "ok"
    assert ev["first_contact_t_s"] - ev["liftoff_t_s"] > 0.8
    corners = ("fl", "fr", "rl", "rr")
    coasting = trace[(trace["phase"] == "P1")
                     & (trace[[f"wheel_torque_nm_{c}" for c in corners]] == 0.0).all(axis=1)]
    assert len(coasting) > 50
    spin = coasting[[f"wheel_speed_radps_{c}" for c in corners]].abs()
    assert (spin.max() <= spin.iloc[0] + 1.0).all()


def _scan_all_segments(t, x: np.ndarray, z: np.ndarray):
    """The reference search: every segment of ``t.segments``, in profile order, the first
    minimum winning; the side from the first segment spanning x.  The same floating-point
    operations as sim/native/forces.c, so the comparison is exact."""
    seg = np.asarray(t.segments)
    x0, z0, dx, dz, inv = (seg[:, k][:, None] for k in range(5))
    ex, ez = x[None, :] - x0, z[None, :] - z0
    tt = np.maximum(np.minimum((ex * dx + ez * dz) * inv, 1.0), 0.0)
    px, pz = x0 + tt * dx, z0 + tt * dz
    ddx, ddz = x[None, :] - px, z[None, :] - pz
    d2 = ddx * ddx + ddz * ddz
    best = np.argmin(d2, axis=0)
    cols = np.arange(x.size)
    spanning = (dx > 0.0) & (ex >= 0.0) & (ex <= dx)
    first = np.argmax(spanning, axis=0)
    side_known = spanning[first, cols]
    above = np.where(side_known, ez[first, cols] * dx[first, 0] >= dz[first, 0] * ex[first, cols],
                     True)
    dist = np.sqrt(d2[best, cols])
    return px[best, cols], pz[best, cols], np.where(above, dist, -dist)


@pytest.mark.parametrize("over", [
    {},                                                          # tabletop 35°, R_f 10 m
    {"fillet_radius_m": 3.0, "angle_deg": 40.0},
    {"profile": "kicker", "angle_deg": 20.0, "lip_radius_m": 22.0, "lip_arc_m": 4.89},
    {"washboard": {"amplitude_m": 0.04, "wavelength_m": 2.0, "count": 8}},
], ids=["tabletop", "fillet3", "kicker", "washboard"])
def test_nearest_point_equals_a_scan_of_every_segment(over):
    """The constant-time search returns, bit for bit, what a scan of every segment returns
    on a dense grid (1 cm near the surface, 4 cm elsewhere) within its reach of the
    surface, plus points a hair from every vertex (where neighbouring segments tie); the
    sign agrees everywhere in range; beyond the ends (2 m past the ramp) the profile is the
    plane z = 0."""
    t = _terrain(**over)
    x_first, reach = t.points[0][0], 1.0
    xs, zs = [], []
    for step, pad in ((0.04, 1.4), (0.01, 0.3)):
        gx = np.arange(x_first - 2.0 * reach - pad, t.lip_x + 2.0 * reach + pad, step)
        gz = np.arange(-1.2, t.rise + 1.2, step)
        X, Z = np.meshgrid(gx, gz)
        near = np.abs(Z - np.interp(X, *np.asarray(t.points).T, left=0.0, right=0.0)) <= pad
        if step > 0.02:
            near = np.ones_like(near)
        xs.append(X[near]), zs.append(Z[near])
    rng = np.random.default_rng(7)
    vx, vz = np.asarray(t.points).T
    for scale in (1e-9, 1e-6, 1e-3):
        xs.append(np.repeat(vx, 8) + rng.normal(0.0, scale, 8 * vx.size))
        zs.append(np.repeat(vz, 8) + rng.normal(0.0, scale, 8 * vz.size))
    x, z = np.concatenate(xs), np.concatenate(zs)
    inside = (x >= x_first - 2.0 * reach) & (x <= t.lip_x + 2.0 * reach)
    rpx, rpz, rd = _scan_all_segments(t, x[inside], z[inside])
    ours = np.array([t.nearest_point(a, b) for a, b in zip(x[inside], z[inside], strict=True)])
    within = np.abs(rd) <= reach
    assert within.sum() > 20_000
    np.testing.assert_array_equal(ours[within], np.column_stack([rpx, rpz, rd])[within])
    np.testing.assert_array_equal(np.signbit(ours[:, 2]), np.signbit(rd))
    outside = [t.nearest_point(a, b) for a, b in zip(x[~inside], z[~inside], strict=True)]
    assert outside == [(a, 0.0, b) for a, b in zip(x[~inside], z[~inside], strict=True)]
