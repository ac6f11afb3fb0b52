"""CalMap: the calibrated action-induced takeoff-state shift (paper Sec. III B;
docs/selector.md, CalMap).

CalMap(g, v, a_s) = (Δθ₀, Δω_θ0, ΔΩ̄): median paired action − neutral differences of the
takeoff pitch (rad), pitch rate (rad/s) and mean wheel speed (rad/s) per calibration point,
keyed by ramp-profile class and discrete action identity. A query inverse-distance
interpolates, within the (class, action), in normalised coordinates
(angle/angle_scale, speed/speed_scale); it is supported only inside the class's
axis-aligned support box (over all the class's points, every action) and within the
action's radius of its nearest point. Nose-down entries mirror nose-up (all three shifts
negated; diagnostic only).

The pairing helper :func:`paired_with_neutral` is shared with the outcome table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

NEUTRAL = "neutral"
"""Action id of the reference arm of a calibration pair."""
POINT_KEYS = ("profile_class", "angle_deg", "speed_mps")
"""A calibration point: ramp-profile class, designed ramp angle (deg), entry speed (m/s)."""
PAIR_KEYS = (*POINT_KEYS, "session", "pair")
"""One paired repetition at a calibration point; every arm of it shares these values."""
SHIFT_SOURCES = {
    "d_theta0_rad": "takeoff_pitch_rad",
    "d_omega0_radps": "takeoff_pitch_rate_radps",
    "d_wheel_mean_radps": "takeoff_wheel_speed_mean_radps",
}
"""CalMap shift column ← run-table takeoff-state column (docs/interfaces.md, run table)."""
TABLE_COLUMNS = ("profile_class", "action", "angle_deg", "speed_mps", "n_pairs",
                 *SHIFT_SOURCES)
"""Columns of :meth:`CalMap.to_frame` (calmap.parquet)."""
_TIE = 1e-12


@dataclass(frozen=True)
class SupportScales:
    """Normalisation of the (angle, speed) query plane: one unit = ``angle_deg`` degrees or
    ``speed_mps`` m/s. Defaults: the 5° angle grid and 1 m/s, so the paper's timing radius
    r_τ = 0.25 is ±0.25 m/s at a fixed angle (the paper does not state the scales: our choice)."""

    angle_deg: float = 5.0
    speed_mps: float = 1.0

    def distance(self, angle_deg, speed_mps, point_angle_deg, point_speed_mps) -> np.ndarray:
        """Euclidean distance in normalised coordinates (dimensionless), vectorised."""
        da = (np.asarray(point_angle_deg, dtype=float) - angle_deg) / self.angle_deg
        dv = (np.asarray(point_speed_mps, dtype=float) - speed_mps) / self.speed_mps
        return np.hypot(da, dv)


def paired_with_neutral(runs: pd.DataFrame, value_columns) -> pd.DataFrame:
    """Join every non-neutral calibration run to the neutral run of its pair.

    ``runs`` needs the columns of :data:`PAIR_KEYS`, ``action`` and ``value_columns``.
    Returns one row per (pair, non-neutral action) with ``<col>`` (the action's value) and
    ``<col>_neutral`` for each value column. Pairs without a neutral arm are dropped
    (they are not paired evidence); a duplicated (pair, action) raises ValueError.
    """
    missing = [c for c in (*PAIR_KEYS, "action", *value_columns) if c not in runs.columns]
    if missing:
        raise ValueError(f"calibration runs lack columns {missing}")
    keys = [*PAIR_KEYS, "action"]
    dup = runs.duplicated(keys, keep=False)
    if dup.any():
        raise ValueError(f"duplicated (pair, action) rows:\n{runs.loc[dup, keys]}")
    cols = [*keys, *value_columns]
    is_neutral = runs["action"] == NEUTRAL
    neutral = runs.loc[is_neutral, cols].drop(columns="action")
    others = runs.loc[~is_neutral, cols]
    return others.merge(neutral, on=list(PAIR_KEYS), how="inner", suffixes=("", "_neutral"))


@dataclass(frozen=True)
class CalMapParams:
    """Query parameters: inverse-distance interpolation inside the class's support box and
    within a radius of the nearest point, else unsupported (docs/selector.md, CalMap).
    ``radius``: support radius per action id in normalised units (timing entries r_τ = 0.25,
    paper Sec. IV; the static radius 0.5 is our choice: ±2.5° at a fixed speed); every
    action in the map must have one. ``power``: inverse-distance exponent. ``mirror``:
    action served by negating another action's entry."""

    scales: SupportScales = field(default_factory=SupportScales)
    radius: dict[str, float] = field(default_factory=lambda: {"static": 0.5, "timed": 0.25})
    power: float = 2.0
    mirror: dict[str, str] = field(default_factory=lambda: {"nose_down": "static"})


@dataclass(frozen=True)
class CalMapQuery:
    """Result of a CalMap query. Shifts are NaN unless ``supported``.

    ``reason``: ``ok``, ``no_entry`` (no calibration point for the class and action;
    distance ∞), ``outside_box`` (outside the class's support box) or ``beyond_radius``.
    ``distance``: normalised distance to the nearest point of the (class, action).
    ``mirrored``: served by negating ``source_action``'s entry.
    """

    supported: bool
    reason: str
    action: str
    source_action: str
    mirrored: bool
    distance: float
    radius: float
    nearest_angle_deg: float
    nearest_speed_mps: float
    d_theta0_rad: float
    d_omega0_radps: float
    d_wheel_mean_radps: float


@dataclass(frozen=True, eq=False)
class CalMap:
    """Per-point median paired shifts (``table``, columns :data:`TABLE_COLUMNS`) and the
    query parameters. Build with :meth:`from_calibration` or :meth:`from_frame`."""

    table: pd.DataFrame
    params: CalMapParams

    def __post_init__(self) -> None:
        missing = [c for c in TABLE_COLUMNS if c not in self.table.columns]
        if missing:
            raise ValueError(f"CalMap table lacks columns {missing}")
        no_radius = sorted(set(self.table["action"]) - set(self.params.radius))
        if no_radius:
            raise ValueError(f"no support radius declared for actions {no_radius}")
        if self.table.duplicated(["profile_class", "action", "angle_deg", "speed_mps"]).any():
            raise ValueError("CalMap table has duplicated calibration points")

    @classmethod
    def from_calibration(cls, runs: pd.DataFrame, params: CalMapParams | None = None) -> CalMap:
        """Median paired action − neutral differences per (class, action, point).

        Pairs with a non-finite difference (e.g. an incomplete run without a takeoff state)
        are dropped before the median; ``n_pairs`` counts the pairs used.
        """
        params = params or CalMapParams()
        paired = paired_with_neutral(runs, list(SHIFT_SOURCES.values()))
        diffs = paired[["profile_class", "action", "angle_deg", "speed_mps"]].copy()
        for name, src in SHIFT_SOURCES.items():
            diffs[name] = paired[src].astype(float) - paired[f"{src}_neutral"].astype(float)
        diffs = diffs[np.isfinite(diffs[list(SHIFT_SOURCES)]).all(axis=1)]
        grouped = diffs.groupby(["profile_class", "action", "angle_deg", "speed_mps"],
                                sort=True)
        table = grouped[list(SHIFT_SOURCES)].median()
        table.insert(0, "n_pairs", grouped.size())
        return cls(table.reset_index()[list(TABLE_COLUMNS)], params)

    @classmethod
    def from_frame(cls, frame: pd.DataFrame, params: CalMapParams | None = None) -> CalMap:
        """Inverse of :meth:`to_frame` (e.g. calmap.parquet read back)."""
        return cls(frame[list(TABLE_COLUMNS)].reset_index(drop=True), params or CalMapParams())

    def to_frame(self) -> pd.DataFrame:
        """The per-point table, one row per (class, action, angle, speed)."""
        return self.table[list(TABLE_COLUMNS)].copy()

    def query(self, profile_class: str, action: str, angle_deg: float,
              speed_mps: float) -> CalMapQuery:
        """CalMap(g, v, a_s) at (angle_deg, speed_mps) for the class and action."""
        source = self.params.mirror.get(action, action)
        mirrored = source != action
        sign = -1.0 if mirrored else 1.0
        radius = self.params.radius.get(source, math.nan)
        nan = math.nan
        entry = self._index.get((profile_class, source))
        if entry is None:
            return CalMapQuery(False, "no_entry", action, source, mirrored, math.inf, radius,
                               nan, nan, nan, nan, nan)
        angles, speeds, values = entry
        dist = self.params.scales.distance(angle_deg, speed_mps, angles, speeds)
        i_near = int(np.argmin(dist))
        d_min = float(dist[i_near])
        a_lo, a_hi, v_lo, v_hi = self._boxes[profile_class]
        in_box = (a_lo - _TIE <= angle_deg <= a_hi + _TIE
                  and v_lo - _TIE <= speed_mps <= v_hi + _TIE)
        reason = "ok" if in_box and d_min <= radius + _TIE else (
            "outside_box" if not in_box else "beyond_radius")
        near = (float(angles[i_near]), float(speeds[i_near]))
        if reason != "ok":
            return CalMapQuery(False, reason, action, source, mirrored, d_min, radius, *near,
                               nan, nan, nan)
        if d_min <= _TIE:
            shift = values[i_near]
        else:
            weights = dist ** (-self.params.power)
            shift = weights @ values / weights.sum()
        return CalMapQuery(True, "ok", action, source, mirrored, d_min, radius, *near,
                           *(sign * float(x) for x in shift))

    @cached_property
    def _index(self) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """(class, action) → point angles, speeds and the (k, 3) shift array."""
        return {
            key: (g["angle_deg"].to_numpy(dtype=float), g["speed_mps"].to_numpy(dtype=float),
                  g[list(SHIFT_SOURCES)].to_numpy(dtype=float))
            for key, g in self.table.groupby(["profile_class", "action"], sort=False)
        }

    @cached_property
    def _boxes(self) -> dict[str, tuple[float, float, float, float]]:
        """class → axis-aligned support box (angle min, max, speed min, max) over all of the
        class's points, every action."""
        return {
            cls: (float(g["angle_deg"].min()), float(g["angle_deg"].max()),
                  float(g["speed_mps"].min()), float(g["speed_mps"].max()))
            for cls, g in self.table.groupby("profile_class", sort=False)
        }
