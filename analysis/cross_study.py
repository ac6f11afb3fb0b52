"""Cross-study contrasts: a weighted sum over (study, condition) terms of each term's arm
difference (paper Sec. V-C, Table I: stroke-scaling monotonicity and robustness versus
nominal, where each variant is its own study; docs/interfaces.md, contrast spec;
docs/statistics.md, contrasts across conditions and studies).

A spec gives ``terms``, each ``{study, condition, arm_a, arm_b, weight}`` (at least two
terms over at least two studies, one per (study, condition), nonzero weights summing to
zero) and one ``endpoint``: within every term the pairs of its study's run table are
paired as in :mod:`analysis.contrasts` (``analysis._pairing``, time-base exclusion
counted), d = y_A − y_B per pair with that term's arms, and the row's effect is
L̂ = Σ_t w_t θ̂_t with the interval, test and LOSO of
:func:`analysis.across.across_contrast` and the gates of :mod:`analysis._across_rows`.
The terms' sessions are independent draws (seeds per study, condition and session), as
the conditions of a condition-weighted contrast are.

Row columns as :func:`analysis.contrasts.contrast_table`: ``condition``, ``arm_a`` and
``arm_b`` None, ``arms``/``weights``/``k_by_arm`` empty (the arms differ by term);
``conditions``, ``condition_weights``, ``condition_effects`` the terms' conditions, w_t
and θ̂_t; ``term_studies``, ``term_arms_a``, ``term_arms_b`` the terms' studies and arms.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import pandas as pd

from ._across_rows import across_row
from ._checks import check_weights
from ._gates import check_spec_fields, check_status_alternative, parse_gates
from ._pairing import pair_runs

TERM_FIELDS = ("study", "condition", "arm_a", "arm_b", "weight")


@dataclass(frozen=True)
class Term:
    """One term of a cross-study contrast: w_t × (arm_a − arm_b effect at condition of
    study)."""

    study: str
    condition: str
    arm_a: str
    arm_b: str
    weight: float

    @property
    def key(self) -> str:
        """``study/condition``: the term's name in the statistics and notes."""
        return f"{self.study}/{self.condition}"


@dataclass(frozen=True)
class CrossStudySpec:
    """One prespecified cross-study contrast (docs/interfaces.md, contrast spec); ``terms`` in spec
    order."""

    id: str
    family: str
    status: str
    endpoint: str
    alternative: str
    terms: tuple
    gates: Mapping = field(default_factory=dict)

    @property
    def studies(self) -> tuple[str, ...]:
        """The terms' studies, first appearance order, each once."""
        return tuple(dict.fromkeys(t.study for t in self.terms))

    @classmethod
    def from_mapping(cls, m: Mapping) -> CrossStudySpec:
        """Validate one spec mapping; every problem is a ValueError naming the field."""
        if isinstance(m, cls):
            return m
        cid = check_spec_fields(
            m, ("id", "family", "status", "terms", "endpoint", "alternative"),
            hint="a cross-study contrast gives study, condition and arms in each term")
        check_status_alternative(m, cid)
        terms = _parse_terms(m["terms"], cid)
        return cls(str(m["id"]), str(m["family"]), m["status"], str(m["endpoint"]),
                   m["alternative"], terms, parse_gates(cid, m.get("gates")))


def _parse_terms(raw, cid: str) -> tuple[Term, ...]:
    """The terms of a spec: mappings with exactly :data:`TERM_FIELDS`, two different arms,
    one per (study, condition), nonzero weights summing to zero, over at least two
    studies."""
    if not isinstance(raw, list | tuple):
        raise ValueError(f"contrast {cid}: terms must be a list of mappings, got {raw!r}")
    terms = []
    for k, t in enumerate(raw):
        if not isinstance(t, Mapping) or set(t) != set(TERM_FIELDS):
            raise ValueError(f"contrast {cid}: terms[{k}] must have exactly the fields "
                             f"{list(TERM_FIELDS)}, got {t!r}")
        if t["arm_a"] == t["arm_b"]:
            raise ValueError(f"contrast {cid}: terms[{k}]: arm_a and arm_b are both "
                             f"{t['arm_a']!r}")
        terms.append(Term(str(t["study"]), str(t["condition"]), str(t["arm_a"]),
                          str(t["arm_b"]), t["weight"]))
    keys = [t.key for t in terms]
    duplicated = sorted({k for k in keys if keys.count(k) > 1})
    if duplicated:
        raise ValueError(f"contrast {cid}: terms: (study, condition) {duplicated} more than "
                         "once")
    try:
        weights = check_weights({t.key: t.weight for t in terms}, "term")
    except ValueError as exc:
        raise ValueError(f"contrast {cid}: terms: {exc}") from None
    if len({t.study for t in terms}) < 2:
        raise ValueError(f"contrast {cid}: terms must span at least two studies, got "
                         f"{sorted({t.study for t in terms})}")
    return tuple(Term(t.study, t.condition, t.arm_a, t.arm_b, weights[t.key]) for t in terms)


def evaluate(runs: Mapping[str, pd.DataFrame], spec: CrossStudySpec, n_resamples: int,
             seed) -> dict:
    """The effects row of one cross-study contrast from the run tables of its studies
    (``runs``: study → run table, docs/interfaces.md, run table; module docstring)."""
    missing = [s for s in spec.studies if s not in runs]
    if missing:
        raise ValueError(f"contrast {spec.id}: no run table for study/studies {missing}")
    paired = {}
    for t in spec.terms:
        try:
            paired[t.key] = pair_runs(runs[t.study], spec.id, t.condition, (t.arm_a, t.arm_b))
        except ValueError as exc:
            raise ValueError(f"{exc} (study {t.study!r})") from None
    head = {
        "id": spec.id, "family": spec.family, "status": spec.status, "condition": None,
        "arm_a": None, "arm_b": None, "endpoint": spec.endpoint,
        "alternative": spec.alternative, "arms": [], "weights": [],
        "conditions": [t.condition for t in spec.terms],
        "condition_weights": [t.weight for t in spec.terms],
        "term_studies": [t.study for t in spec.terms],
        "term_arms_a": [t.arm_a for t in spec.terms],
        "term_arms_b": [t.arm_b for t in spec.terms],
    }
    return head | across_row(paired, {t.key: t.weight for t in spec.terms}, spec.endpoint,
                             spec.alternative, spec.gates, spec.id, "term", n_resamples, seed)
