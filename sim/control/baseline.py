"""Per-profile baseline prediction table: the natural takeoff state (for the
DART speed gate and the reachability audit; docs/selector.md, baseline prediction table).

At the decision latch DART-S needs the *natural* takeoff state x̂₀ (neutral ground action)
of the condition ahead: pitch θ₀ (rad), pitch rate ω₀ (rad/s), per-wheel spins Ω_i
(rad/s, fl fr rl rr), the flight time T (s; the baseline estimate stored with the local
condition, paper Sec. III A) and the landing-surface pitch θ_surf (rad). The table holds,
per calibration point (profile class, designed ramp angle, designed entry speed), the
median of each quantity over the neutral-arm (neutral ground action + DART) calibration
runs; no pairing is needed because these are absolute states.

Prediction at (angle, speed): the nearest calibrated angle of the class must lie within
``angle_tol_deg`` (the angle estimate is at the calibration granularity; no interpolation
across ramp geometries, and two equidistant nearest angles are ambiguous); along that
angle's speeds the value is linear in speed between the bracketing calibration speeds,
held at the end value up to ``speed_tol_mps`` beyond the calibrated range, and
unsupported further out.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from sim.control.calmap import NEUTRAL, POINT_KEYS
from sim.control.selector import WHEELS, TakeoffState

if TYPE_CHECKING:
    import pandas as pd

VALUE_SOURCES = {
    "theta0_rad": "takeoff_pitch_rad",
    "omega0_radps": "takeoff_pitch_rate_radps",
    **{f"wheel_speed_radps_{c}": f"takeoff_wheel_speed_radps_{c}" for c in WHEELS},
    "flight_time_s": "flight_time_s",
    "theta_surf_rad": "theta_surf_rad",
}
"""Baseline value column ← run-table column (docs/interfaces.md, run table, run output)."""
VALUE_COLUMNS = tuple(VALUE_SOURCES)
TABLE_COLUMNS = (*POINT_KEYS, "n_runs", *VALUE_COLUMNS)
"""Columns of :meth:`BaselineTable.to_frame` (baseline.parquet) and of the embedded
records (``controller.params.selector.baseline``)."""
_TIE = 1e-9


@dataclass(frozen=True)
class BaselineParams:
    """Support of a prediction: ``angle_tol_deg`` (deg) between the queried angle and the
    nearest calibrated angle of the class (2.5°: half the 5° calibration grid);
    ``speed_tol_mps`` (m/s) beyond the calibrated speed range of that angle (0.25 m/s, the
    speed extent of the timing radius r_τ). Both are our defaults; the protocol declares
    them."""

    angle_tol_deg: float = 2.5
    speed_tol_mps: float = 0.25


@dataclass(frozen=True)
class BaselinePrediction:
    """Natural takeoff state predicted at (angle, speed), or why not.

    ``reason``: ``ok``, ``no_entry`` (class absent), ``angle_outside`` (nearest calibrated
    angle beyond the tolerance), ``angle_ambiguous`` (two calibrated angles equally near)
    or ``speed_outside``. ``angle_deg``: the calibrated angle used (NaN if none);
    ``state`` is None unless ``supported``."""

    supported: bool
    reason: str
    angle_deg: float
    state: TakeoffState | None


@dataclass(frozen=True, eq=False)
class BaselineTable:
    """Median natural takeoff state per calibration point (``table``, :data:`TABLE_COLUMNS`)
    and the prediction support (``params``)."""

    table: pd.DataFrame
    params: BaselineParams = field(default_factory=BaselineParams)

    def __post_init__(self) -> None:
        missing = [c for c in TABLE_COLUMNS if c not in self.table.columns]
        if missing:
            raise ValueError(f"baseline table lacks columns {missing}")
        if self.table.duplicated(list(POINT_KEYS)).any():
            raise ValueError("baseline table has duplicated calibration points")
        values = self.table[list(VALUE_COLUMNS)].to_numpy(dtype=float)
        if not np.isfinite(values).all():
            raise ValueError("baseline table values must be finite")
        if not (self.table["flight_time_s"] > 0).all():
            raise ValueError("baseline flight_time_s must be positive")

    @classmethod
    def from_calibration(cls, runs: pd.DataFrame,
                         params: BaselineParams | None = None) -> BaselineTable:
        """Median per calibration point over the neutral-arm runs of ``runs``.

        ``runs``: calibration run-table rows with :data:`calmap.POINT_KEYS` (the designed
        point: commanded entry speed, not the measured one), ``action`` (only ``neutral``
        rows are used: the DART arm, neutral ground action + DART airborne, whose flight
        time is the one DART-S flies on abstain) and the run-table columns of
        :data:`VALUE_SOURCES`. Runs with a non-finite value (incomplete, no liftoff or no
        first contact) are dropped before the median; ``n_runs`` counts the runs used.
        """
        need = [*POINT_KEYS, "action", *VALUE_SOURCES.values()]
        missing = [c for c in need if c not in runs.columns]
        if missing:
            raise ValueError(f"calibration runs lack columns {missing}")
        neutral = runs.loc[runs["action"] == NEUTRAL]
        rows = neutral[list(POINT_KEYS)].copy()
        for name, src in VALUE_SOURCES.items():
            rows[name] = neutral[src].astype(float)
        rows = rows[np.isfinite(rows[list(VALUE_COLUMNS)]).all(axis=1)]
        grouped = rows.groupby(list(POINT_KEYS), sort=True)
        table = grouped[list(VALUE_COLUMNS)].median()
        table.insert(0, "n_runs", grouped.size())
        return cls(table.reset_index()[list(TABLE_COLUMNS)], params or BaselineParams())

    @classmethod
    def from_records(cls, records: Sequence[Mapping],
                     params: BaselineParams | None = None) -> BaselineTable:
        """From the embedded list of row mappings (inverse of :meth:`to_records`)."""
        import pandas as pd  # deferred: 0.6 s of a session's start; only the selector needs it

        frame = pd.DataFrame(list(records), columns=list(TABLE_COLUMNS))
        return cls(frame, params or BaselineParams())

    def to_frame(self) -> pd.DataFrame:
        """One row per calibration point (baseline.parquet)."""
        return self.table[list(TABLE_COLUMNS)].copy()

    def to_records(self) -> list[dict]:
        """JSON-safe rows for ``controller.params.selector.baseline``."""
        return [{k: (v.item() if isinstance(v, np.generic) else v) for k, v in row.items()}
                for row in self.to_frame().to_dict(orient="records")]

    def predict(self, profile_class: str, angle_deg: float,
                speed_mps: float) -> BaselinePrediction:
        """The natural takeoff state at (angle_deg, speed_mps) for ``profile_class``."""
        rows = self._index.get(profile_class)
        if rows is None:
            return BaselinePrediction(False, "no_entry", math.nan, None)
        angles = np.array(sorted(rows))
        gap = np.abs(angles - angle_deg)
        nearest = angles[gap <= gap.min() + _TIE]
        if gap.min() > self.params.angle_tol_deg + _TIE:
            return BaselinePrediction(False, "angle_outside", math.nan, None)
        if len(nearest) > 1:
            return BaselinePrediction(False, "angle_ambiguous", math.nan, None)
        angle = float(nearest[0])
        speeds, values = rows[angle]
        tol = self.params.speed_tol_mps + _TIE
        if not speeds[0] - tol <= speed_mps <= speeds[-1] + tol:
            return BaselinePrediction(False, "speed_outside", angle, None)
        v = {name: float(np.interp(speed_mps, speeds, values[:, j]))
             for j, name in enumerate(VALUE_COLUMNS)}
        state = TakeoffState(theta0=v["theta0_rad"], omega0=v["omega0_radps"],
                             wheel_speeds=tuple(v[f"wheel_speed_radps_{c}"] for c in WHEELS),
                             flight_time=v["flight_time_s"], theta_surf=v["theta_surf_rad"])
        return BaselinePrediction(True, "ok", angle, state)

    @cached_property
    def _index(self) -> dict[str, dict[float, tuple[np.ndarray, np.ndarray]]]:
        """class → calibrated angle → (sorted speeds, (k, values) array)."""
        out: dict[str, dict[float, tuple[np.ndarray, np.ndarray]]] = {}
        ordered = self.table.sort_values(list(POINT_KEYS))
        for (cls, angle), g in ordered.groupby(["profile_class", "angle_deg"], sort=False):
            out.setdefault(cls, {})[float(angle)] = (
                g["speed_mps"].to_numpy(dtype=float),
                g[list(VALUE_COLUMNS)].to_numpy(dtype=float))
        return out
