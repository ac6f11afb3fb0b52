"""Outcome table: local paired preset+DART versus DART evidence (paper Sec. III C;
docs/selector.md, outcome table).

At each calibration point (profile class, angle, speed) and preset action, the table holds
k/n of the post-touchdown criterion for the forced-preset+DART arm and for the DART arm
(neutral ground action, DART airborne), counted over complete pairs only. A preset is
eligible at a query only if the nearest calibration point of its (class, action) lies
within the action's calibrated radius and that point passes the declared rule.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from sim.control.calmap import SupportScales, paired_with_neutral

if TYPE_CHECKING:
    import pandas as pd

ENDPOINT = "post_touchdown_ok"
"""Run-table endpoint the evidence counts (docs/interfaces.md, run table)."""
TABLE_COLUMNS = ("profile_class", "action", "angle_deg", "speed_mps",
                 "k_preset", "n_preset", "k_dart", "n_dart", "eligible",
                 "rule_min_success_difference", "rule_min_preset_rate")
"""Columns of :meth:`OutcomeTable.to_frame` (outcome.parquet); the rule travels with it."""
_TIE = 1e-12


@dataclass(frozen=True)
class OutcomeRule:
    """Eligibility at a calibration point: k_preset − k_dart ≥ ``min_success_difference``
    and k_preset / n_preset ≥ ``min_preset_rate``. The protocol declares both; the
    defaults (2 and 0.8) are our placeholders, not the paper's."""

    min_success_difference: int = 2
    min_preset_rate: float = 0.8

    def passes(self, k_preset, n_preset, k_dart):
        """Rule applied element-wise (numpy arrays or scalars)."""
        k_preset = np.asarray(k_preset)
        n_preset = np.asarray(n_preset)
        rate = np.divide(k_preset, n_preset, out=np.zeros(k_preset.shape), where=n_preset > 0)
        return ((k_preset - np.asarray(k_dart) >= self.min_success_difference)
                & (rate >= self.min_preset_rate) & (n_preset > 0))


@dataclass(frozen=True)
class OutcomeParams:
    """Lookup parameters: normalisation (shared with CalMap by default), calibrated radius
    per action in normalised units (timing r_τ = 0.25; static 0.5 is our choice), rule."""

    scales: SupportScales = field(default_factory=SupportScales)
    radius: dict[str, float] = field(default_factory=lambda: {"static": 0.5, "timed": 0.25})
    rule: OutcomeRule = field(default_factory=OutcomeRule)


@dataclass(frozen=True)
class OutcomeEvidence:
    """Result of an outcome lookup.

    ``reason``: ``eligible``, ``rule_not_met`` (nearest point within radius fails the
    rule), ``beyond_radius`` or ``no_entry`` (no point for the class and action; distance
    ∞). ``source`` names the evidence point (``outcome:<class>/<action>@<angle>deg/
    <speed>mps``) or is ``none``. Counts are those of the nearest point (−1 if none).
    With equidistant nearest points, the first (by angle, speed) is reported and
    ``eligible`` requires all of them to pass.
    """

    found: bool
    eligible: bool
    reason: str
    source: str
    distance: float
    radius: float
    angle_deg: float
    speed_mps: float
    k_preset: int
    n_preset: int
    k_dart: int
    n_dart: int


@dataclass(frozen=True, eq=False)
class OutcomeTable:
    """k/n per arm per (class, preset action, point) and the lookup parameters."""

    table: pd.DataFrame
    params: OutcomeParams

    def __post_init__(self) -> None:
        missing = [c for c in TABLE_COLUMNS[:8] if c not in self.table.columns]
        if missing:
            raise ValueError(f"outcome table lacks columns {missing}")
        no_radius = sorted(set(self.table["action"]) - set(self.params.radius))
        if no_radius:
            raise ValueError(f"no outcome radius declared for actions {no_radius}")

    @classmethod
    def from_calibration(cls, runs: pd.DataFrame,
                         params: OutcomeParams | None = None) -> OutcomeTable:
        """Count post-touchdown successes per arm over pairs that have both arms.

        ``runs``: calibration run rows with :data:`calmap.PAIR_KEYS`, ``action``
        (``neutral`` for the DART arm, the preset id for forced-preset+DART) and
        :data:`ENDPOINT`. A missing endpoint value raises: incomplete runs must arrive as
        failures (incomplete trajectories count as endpoint failures,
        docs/statistics.md, endpoints), never as gaps.
        """
        params = params or OutcomeParams()
        paired = paired_with_neutral(runs, [ENDPOINT])
        if paired[[ENDPOINT, f"{ENDPOINT}_neutral"]].isna().any(axis=None):
            raise ValueError(f"{ENDPOINT} is missing for some calibration runs")
        counts = paired.assign(
            k_preset=paired[ENDPOINT].astype(bool).astype(int),
            k_dart=paired[f"{ENDPOINT}_neutral"].astype(bool).astype(int),
        ).groupby(["profile_class", "action", "angle_deg", "speed_mps"], sort=True).agg(
            k_preset=("k_preset", "sum"), n_preset=("k_preset", "size"),
            k_dart=("k_dart", "sum"), n_dart=("k_dart", "size"))
        return cls(counts.reset_index(), params)

    @classmethod
    def from_frame(cls, frame: pd.DataFrame, params: OutcomeParams | None = None
                   ) -> OutcomeTable:
        """Inverse of :meth:`to_frame`; raises if the stored rule differs from ``params``."""
        params = params or OutcomeParams()
        rule = params.rule
        stored = frame[["rule_min_success_difference", "rule_min_preset_rate"]]
        if not ((stored["rule_min_success_difference"] == rule.min_success_difference).all()
                and np.allclose(stored["rule_min_preset_rate"], rule.min_preset_rate)):
            raise ValueError("outcome table was built under another eligibility rule")
        return cls(frame[list(TABLE_COLUMNS[:8])].reset_index(drop=True), params)

    def to_frame(self) -> pd.DataFrame:
        """One row per point with counts, the rule's verdict and the rule itself."""
        out = self.table[list(TABLE_COLUMNS[:8])].copy()
        rule = self.params.rule
        out["eligible"] = rule.passes(out["k_preset"], out["n_preset"], out["k_dart"])
        out["rule_min_success_difference"] = rule.min_success_difference
        out["rule_min_preset_rate"] = rule.min_preset_rate
        return out

    def lookup(self, profile_class: str, action: str, angle_deg: float,
               speed_mps: float) -> OutcomeEvidence:
        """Evidence for ``action`` at (angle_deg, speed_mps) in ``profile_class``."""
        radius = self.params.radius.get(action, math.nan)
        entry = self._index.get((profile_class, action))
        if entry is None:
            return OutcomeEvidence(False, False, "no_entry", "none", math.inf, radius,
                                   math.nan, math.nan, -1, -1, -1, -1)
        angles, speeds, counts = entry
        dist = self.params.scales.distance(angle_deg, speed_mps, angles, speeds)
        d_min = float(dist.min())
        nearest = dist <= d_min + _TIE
        k_p, n_p, k_d, n_d = (int(x) for x in counts[np.argmax(nearest)])
        passes = bool(np.all(self.params.rule.passes(*counts[nearest, :3].T)))
        within = d_min <= radius + _TIE
        eligible = within and passes
        reason = ("eligible" if eligible else "rule_not_met" if within else "beyond_radius")
        angle, speed = float(angles[np.argmax(nearest)]), float(speeds[np.argmax(nearest)])
        source = f"outcome:{profile_class}/{action}@{angle:g}deg/{speed:g}mps"
        return OutcomeEvidence(True, eligible, reason, source, d_min, radius, angle, speed,
                               k_p, n_p, k_d, n_d)

    @cached_property
    def _index(self) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """(class, action) → angles, speeds and the (k, 4) count array
        [k_preset, n_preset, k_dart, n_dart], sorted by (angle, speed)."""
        ordered = self.table.sort_values(["angle_deg", "speed_mps"])
        return {
            key: (g["angle_deg"].to_numpy(dtype=float), g["speed_mps"].to_numpy(dtype=float),
                  g[["k_preset", "n_preset", "k_dart", "n_dart"]].to_numpy(dtype=int))
            for key, g in ordered.groupby(["profile_class", "action"], sort=False)
        }
