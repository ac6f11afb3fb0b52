"""Where a condition sits in the design: its designed ramp angle and entry speed.

A condition names a terrain profile of ``terrain.yaml`` (with overrides) and a commanded
entry speed; its *design point* is the resolved profile's ``angle_deg`` (the designed
ramp angle; None on flat ground) and that speed. A calibration point adds the ramp-profile
class the calibration study gives the terrain (paper Sec. III-C: the selector's tables are
keyed by class, angle and speed). The boundary scans, the calibration tables, the speed
gate and the rules that check them all read points from here.
"""

from typing import Any

from pipeline.protocol import platform
from pipeline.protocol.model import Condition

POINT_COLUMNS = ("profile_class", "angle_deg", "speed_mps")
"""The fields of a calibration point, in table order."""


def design_point(protocol, condition: Condition) -> tuple[float | None, float]:
    """(designed ramp angle in degrees or None, entry speed in m/s) of a condition."""
    terrain = platform.resolve_terrain(protocol.terrain, condition.terrain,
                                       condition.terrain_overrides)
    return terrain["angle_deg"], float(condition.entry_speed_mps)


def calibration_point(protocol, classes: dict[str, str], condition: Condition
                      ) -> dict[str, Any]:
    """The calibration point of a condition: its terrain's class in ``classes`` (None if
    it has none), designed angle and entry speed."""
    angle, speed = design_point(protocol, condition)
    return {"profile_class": classes.get(condition.terrain), "angle_deg": angle,
            "speed_mps": speed}


def calibration_points(protocol, study_id: str) -> dict[str, dict[str, Any]]:
    """Condition id -> calibration point, for every condition of a calibration study."""
    study = protocol.studies[study_id]
    classes = study.calibration.profile_classes
    return {c.id: calibration_point(protocol, classes, c) for c in study.conditions}


def scan_points(protocol, study_id: str) -> dict[str, tuple[float | None, float]]:
    """Condition id -> design point of every condition of a scan study."""
    return {c.id: design_point(protocol, c) for c in protocol.studies[study_id].conditions}
