"""Condition-weighted contrasts: a weighted sum over conditions of one arm difference
(speed-ladder valley contrasts; paper Sec. V-C, Fig. 4; docs/interfaces.md, contrast spec;
docs/statistics.md, contrasts across conditions).

A spec gives ``conditions: {condition: w_c}`` (nonzero, summing to zero) and
``arm_a``/``arm_b``: within every condition the pairs are paired as in
:mod:`analysis.contrasts` (``analysis._pairing``, time-base exclusion counted), d =
y_A − y_B per pair, and the row's effect is L̂ = Σ_c w_c θ̂_c with the interval, test and
LOSO of :func:`analysis.across.across_contrast` (the conditions are its terms). This is
not a ``weights`` contrast (:class:`analysis.contrasts.ContrastSpec`), which weights arms
of the pairs of one condition; here the weights are across conditions whose sessions are
independent.

Statistics and gates over the weighted conditions: :mod:`analysis._across_rows` (shared
with the cross-study rows of :mod:`analysis.cross_study`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import pandas as pd

from ._across_rows import across_row
from ._checks import check_weights
from ._gates import check_spec_fields, check_status_alternative, parse_gates
from ._pairing import pair_runs


@dataclass(frozen=True)
class ConditionContrastSpec:
    """One prespecified condition-weighted contrast (docs/interfaces.md, contrast spec).

    ``conditions`` is a tuple of (condition, w_c) in spec order; the within-pair
    difference is ``arm_a`` − ``arm_b``. ``condition`` is None (there is no single one);
    ``weights`` and ``arms`` describe the arm difference as in
    :class:`analysis.contrasts.ContrastSpec`, so both kinds share the row columns.
    """

    id: str
    family: str
    status: str
    arm_a: str
    arm_b: str
    endpoint: str
    alternative: str
    conditions: tuple
    gates: Mapping = field(default_factory=dict)

    condition = None

    @property
    def weights(self) -> tuple:
        """The arm difference as arm weights: ((arm_a, 1), (arm_b, −1))."""
        return ((self.arm_a, 1.0), (self.arm_b, -1.0))

    @property
    def arms(self) -> tuple[str, str]:
        """(arm_a, arm_b)."""
        return (self.arm_a, self.arm_b)

    @classmethod
    def from_mapping(cls, m: Mapping) -> ConditionContrastSpec:
        """Validate one spec mapping; every problem is a ValueError naming the field."""
        if isinstance(m, cls):
            return m
        cid = check_spec_fields(
            m, ("id", "family", "status", "conditions", "arm_a", "arm_b", "endpoint",
                "alternative"),
            hint="a condition-weighted contrast takes conditions with arm_a/arm_b")
        check_status_alternative(m, cid)
        if m["arm_a"] == m["arm_b"]:
            raise ValueError(f"contrast {cid}: arm_a and arm_b are both {m['arm_a']!r}")
        try:
            conditions = tuple(check_weights(m["conditions"], "condition").items())
        except ValueError as exc:
            raise ValueError(f"contrast {cid}: conditions: {exc}") from None
        return cls(str(m["id"]), str(m["family"]), m["status"], str(m["arm_a"]),
                   str(m["arm_b"]), str(m["endpoint"]), m["alternative"], conditions,
                   parse_gates(cid, m.get("gates")))


def evaluate(runs: pd.DataFrame, spec: ConditionContrastSpec, n_resamples: int,
             seed) -> dict:
    """The effects row of one condition-weighted contrast (columns as
    :func:`analysis.contrasts.contrast_table`; module docstring)."""
    paired = {c: pair_runs(runs, spec.id, c, spec.arms) for c, _ in spec.conditions}
    head = {
        "id": spec.id, "family": spec.family, "status": spec.status, "condition": None,
        "arm_a": spec.arm_a, "arm_b": spec.arm_b, "endpoint": spec.endpoint,
        "alternative": spec.alternative, "arms": list(spec.arms),
        "weights": [w for _, w in spec.weights],
        "conditions": [c for c, _ in spec.conditions],
        "condition_weights": [w for _, w in spec.conditions],
        "term_studies": [], "term_arms_a": [], "term_arms_b": [],
    }
    return head | across_row(paired, dict(spec.conditions), spec.endpoint, spec.alternative,
                             spec.gates, spec.id, "condition", n_resamples, seed)


def is_condition_contrast(m) -> bool:
    """Whether a spec (mapping or parsed) is condition-weighted (has ``conditions``)."""
    return isinstance(m, ConditionContrastSpec) or (isinstance(m, Mapping)
                                                    and "conditions" in m)

