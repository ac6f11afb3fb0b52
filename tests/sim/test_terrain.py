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
    terrain = {**TABLETOP_35, "angle_deg": angle, "runup_m": 10.0}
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
