"""From a candidate's free-parameter values to the run-spec overrides of its platform
(docs/identification.md, free parameters).

Each free parameter of the method (``protocol/identification/<name>.yaml``) is one of
``PARAMETERS``. Fixed at the paper's values (Sec. IV, Table I): total mass 1383 kg,
whole-vehicle pitch inertia 2043 kg·m², wheel inertia and radius, torques and spin
limits, stroke ratio and slew, the DART law. So a heavier unsprung corner comes out of the
chassis mass, and ride frequency and damping ratio are converted to the at-wheel rates with
the candidate's sprung mass per corner m_s = m_chassis / 4:

- spring rate k = m_s (2π f)²;
- damper rate c = 2 ζ √(k m_s);
- front weight share s → chassis COM forward of mid-wheelbase by (s − 1/2) · wheelbase
  (the front axle carries (wheelbase/2 + x) / wheelbase of the sprung weight);
- the entry-fillet radius replaces the fillet of every ramp profile the candidate runs.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from math import pi, sqrt

PARAMETERS = ("stop_zone_m", "stop_coeff_npm2", "stop_damping_nspm", "stop_rebound_damping",
              "damping_ratio", "damper_rebound_ratio", "ride_frequency_hz", "com_height_m",
              "front_weight_share", "unsprung_kg", "wheelbase_m", "tyre_rate_npm",
              "entry_fillet_radius_m")
"""Every free parameter an identification method may declare."""


@dataclass(frozen=True)
class PlatformOverrides:
    """A candidate platform: the run spec's ``vehicle`` overrides (merged over
    protocol/vehicle.yaml by sim) and the entry-fillet radius of its ramps (m; None keeps
    each profile's own)."""

    vehicle: dict
    fillet_radius_m: float | None

    def terrain(self, resolved: Mapping) -> dict:
        """A resolved terrain mapping on this platform: ramps take its fillet radius."""
        out = dict(resolved)
        if self.fillet_radius_m is not None and out.get("profile") != "flat":
            out["fillet_radius_m"] = self.fillet_radius_m
        return out


def platform_overrides(values: Mapping[str, float], vehicle_doc: Mapping) -> PlatformOverrides:
    """The overrides of a candidate with ``values`` (a subset of ``PARAMETERS``; the others
    keep vehicle.yaml's values) over the nominal vehicle mapping ``vehicle_doc``."""
    unknown = sorted(set(values) - set(PARAMETERS))
    if unknown:
        raise ValueError(f"unknown identification parameter(s): {', '.join(unknown)}")
    mass, geometry, suspension = (vehicle_doc["mass"], vehicle_doc["geometry"],
                                  vehicle_doc["suspension"])
    total = mass["chassis_kg"] + 4.0 * (mass["hub_kg"] + mass["wheel_kg"])
    unsprung = values.get("unsprung_kg", mass["hub_kg"] + mass["wheel_kg"])
    chassis = total - 4.0 * unsprung
    sprung_corner = chassis / 4.0
    v: dict = {"mass": {}, "geometry": {}, "suspension": {}, "physics": {}}
    if "unsprung_kg" in values:
        v["mass"] = {"chassis_kg": chassis, "hub_kg": unsprung - mass["wheel_kg"]}
    spring = suspension["spring_rate_npm"]
    if "ride_frequency_hz" in values:
        spring = sprung_corner * (2.0 * pi * values["ride_frequency_hz"]) ** 2
        v["suspension"]["spring_rate_npm"] = spring
    if "damping_ratio" in values:
        v["suspension"]["damper_rate_nspm"] = 2.0 * values["damping_ratio"] * sqrt(
            spring * sprung_corner)
    for key in ("stop_zone_m", "stop_coeff_npm2", "stop_damping_nspm", "stop_rebound_damping",
                "damper_rebound_ratio"):   # suspension keys of the same name
        if key in values:
            v["suspension"][key] = float(values[key])
    wheelbase = values.get("wheelbase_m", geometry["wheelbase_m"])
    if "wheelbase_m" in values:
        v["geometry"]["wheelbase_m"] = float(wheelbase)
    if "com_height_m" in values:
        v["geometry"]["com_height_static_m"] = float(values["com_height_m"])
    if "front_weight_share" in values:
        v["geometry"]["cog_forward_m"] = (values["front_weight_share"] - 0.5) * wheelbase
    if "tyre_rate_npm" in values:
        v["physics"] = {"tyre": {"stiffness_npm": float(values["tyre_rate_npm"])}}
    fillet = values.get("entry_fillet_radius_m")
    return PlatformOverrides(vehicle={k: d for k, d in v.items() if d},
                             fillet_radius_m=None if fillet is None else float(fillet))


def nominal_values(vehicle_doc: Mapping, fillet_radius_m: float) -> dict[str, float]:
    """The nominal platform's value of every parameter, the inverse of the conversions of
    :func:`platform_overrides` (ride frequency and damping ratio from the at-wheel rates,
    front share from the COM offset); ``fillet_radius_m`` is the ramps' own fillet."""
    mass, geometry, suspension = (vehicle_doc["mass"], vehicle_doc["geometry"],
                                  vehicle_doc["suspension"])
    m_s = mass["chassis_kg"] / 4.0
    k, c = suspension["spring_rate_npm"], suspension["damper_rate_nspm"]
    wheelbase = geometry["wheelbase_m"]
    return {"stop_zone_m": suspension["stop_zone_m"],
            "stop_coeff_npm2": suspension["stop_coeff_npm2"],
            "stop_damping_nspm": suspension["stop_damping_nspm"],
            "stop_rebound_damping": suspension.get("stop_rebound_damping", 1.0),
            "damper_rebound_ratio": suspension.get("damper_rebound_ratio", 1.0),
            "damping_ratio": c / (2.0 * sqrt(k * m_s)),
            "ride_frequency_hz": sqrt(k / m_s) / (2.0 * pi),
            "com_height_m": geometry["com_height_static_m"],
            "front_weight_share": 0.5 + geometry["cog_forward_m"] / wheelbase,
            "unsprung_kg": mass["hub_kg"] + mass["wheel_kg"],
            "wheelbase_m": wheelbase,
            "tyre_rate_npm": vehicle_doc["physics"]["tyre"]["stiffness_npm"],
            "entry_fillet_radius_m": fillet_radius_m}
