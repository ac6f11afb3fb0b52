"""Prespecified contrasts (docs/statistics.md; docs/interfaces.md, contrast spec; paper
Sec. IV last paragraph and Sec. V) and mechanism-ladder rows.

Two kinds of contrast spec share one study's effects table and Holm within each family
(:func:`contrast_table`): a contrast at one condition (:class:`ContrastSpec`: two arms,
or ``weights`` over arms of the same pairs; exact session-level sign-flip test) and a
condition-weighted contrast (``conditions``; :mod:`analysis.condition_contrasts`: a
weighted sum of one arm difference across conditions; exact Wilcoxon over session
tuples). A cross-study family (``terms``; :mod:`analysis.cross_study`: a weighted sum of
per-term arm differences across studies, the same Wilcoxon) has its own effects table
with the same columns (:func:`cross_study_table`, :data:`EFFECTS_COLUMNS`). Pairing and
the time-base exclusion are :mod:`analysis._pairing`'s, the gates :mod:`analysis._gates`';
:func:`pair_runs` is public here, for pairing runs outside the package as the contrasts do.

Everything that is a protocol decision -- families, status, alternative, which gates
apply and their tolerances -- comes from the contrast specs; the code has no defaults
for them. Definitions (gates, Holm handling of rows without a p-value) are in
docs/statistics.md.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ._across_rows import TEST
from ._checks import ALTERNATIVES, check_weights
from ._gates import (
    COUNT_COLUMNS,
    GATE_COLUMNS,
    OPTIONAL_TEXT,
    check_spec_fields,
    check_speed_column,
    check_status_alternative,
    gate_results,
    integrity_counts,
    nan_speed,
    parse_gates,
)
from ._pairing import endpoint_matrix, finite_endpoint_matrix, pair_runs, speed_match
from .condition_contrasts import ConditionContrastSpec, is_condition_contrast
from .condition_contrasts import evaluate as evaluate_across
from .cross_study import CrossStudySpec
from .cross_study import evaluate as evaluate_cross_study
from .stats import (
    cluster_bootstrap,
    holm,
    loso_consistent,
    median_bootstrap,
    session_equal_effect,
    sign_flip_test,
    sign_test,
    wilcoxon_exact,
    wilson_interval,
)


# ------------------------------------------------------------------ specs
@dataclass(frozen=True)
class ContrastSpec:
    """One prespecified contrast (docs/interfaces.md, contrast spec).

    Either two arms (``arm_a`` − ``arm_b``) or ``weights``, a mapping arm → coefficient
    summing to zero, for contrasts of more than two arms of one condition (the paper's
    factorial interaction joint − preset_only − dart + neutral). Internally both forms
    are ``weights`` (``{arm_a: 1, arm_b: −1}`` for two arms): the paired difference of a
    pair is d = Σ_arm w_arm y_arm.

    ``gates`` maps gate names (:data:`GATE_KEYS`) to their setting: a tolerance in m/s
    for ``speed_match_tol_mps`` (None = not applied), True/False for the others. Gates not
    listed are not applied.
    """

    id: str
    family: str
    status: str
    condition: str
    arm_a: str | None
    arm_b: str | None
    endpoint: str
    alternative: str
    gates: Mapping = field(default_factory=dict)
    weights: tuple = ()

    @property
    def arms(self) -> tuple[str, ...]:
        """Arms in spec order."""
        return tuple(a for a, _ in self.weights)

    @classmethod
    def from_mapping(cls, m: Mapping) -> ContrastSpec:
        """Validate one spec mapping; every problem is a ValueError naming the field."""
        if isinstance(m, cls):
            return m
        if not isinstance(m, Mapping):
            raise ValueError(f"contrast spec must be a mapping, got {type(m).__name__}")
        two_arm = "arm_a" in m or "arm_b" in m
        if "weights" in m and two_arm:
            raise ValueError(f"contrast {m.get('id', '<no id>')}: give either arm_a/arm_b "
                             "or weights, not both")
        arms = () if "weights" in m else ("arm_a", "arm_b")
        cid = check_spec_fields(
            m, ("id", "family", "status", "condition", "endpoint", "alternative", *arms),
            allowed=("arm_a", "arm_b", "weights"))
        check_status_alternative(m, cid)
        if two_arm:
            if m["arm_a"] == m["arm_b"]:
                raise ValueError(f"contrast {cid}: arm_a and arm_b are both {m['arm_a']!r}")
            weights = ((str(m["arm_a"]), 1.0), (str(m["arm_b"]), -1.0))
        else:
            try:
                weights = tuple(check_weights(m["weights"], "arm").items())
            except ValueError as exc:
                raise ValueError(f"contrast {cid}: {exc}") from None
        gates = parse_gates(cid, m.get("gates"))
        return cls(str(m["id"]), str(m["family"]), m["status"], str(m["condition"]),
                   str(m["arm_a"]) if two_arm else None,
                   str(m["arm_b"]) if two_arm else None,
                   str(m["endpoint"]), m["alternative"], gates, weights)


@dataclass(frozen=True)
class LadderSpec:
    """One mechanism-ladder row: median paired difference of a continuous endpoint.

    ``on_missing``: ``"error"`` (default) raises on a NaN endpoint value;
    ``"drop_pair"`` drops such pairs and counts them (a protocol decision).
    """

    id: str
    family: str
    condition: str
    arm_a: str
    arm_b: str
    endpoint: str
    alternative: str
    on_missing: str = "error"

    @classmethod
    def from_mapping(cls, m: Mapping) -> LadderSpec:
        """Validate one ladder spec mapping."""
        if isinstance(m, cls):
            return m
        if not isinstance(m, Mapping):
            raise ValueError(f"ladder spec must be a mapping, got {type(m).__name__}")
        lid = m.get("id", "<no id>")
        required = ("id", "family", "condition", "arm_a", "arm_b", "endpoint", "alternative")
        missing = [k for k in required if k not in m]
        if missing:
            raise ValueError(f"ladder {lid}: missing field(s) {missing}")
        unknown = sorted(set(m) - set(required) - {"on_missing", "status", *OPTIONAL_TEXT})
        if unknown:
            raise ValueError(f"ladder {lid}: unknown field(s) {unknown}")
        if m["alternative"] not in ALTERNATIVES:
            raise ValueError(f"ladder {lid}: alternative must be one of {ALTERNATIVES}")
        if m["arm_a"] == m["arm_b"]:
            raise ValueError(f"ladder {lid}: arm_a and arm_b are both {m['arm_a']!r}")
        on_missing = m.get("on_missing", "error")
        if on_missing not in ("error", "drop_pair"):
            raise ValueError(f"ladder {lid}: on_missing must be 'error' or 'drop_pair'")
        return cls(str(m["id"]), str(m["family"]), str(m["condition"]), str(m["arm_a"]),
                   str(m["arm_b"]), str(m["endpoint"]), m["alternative"], on_missing)


def _parse_specs(specs: Iterable, parser) -> list:
    out = [parser(s) for s in specs]
    if not out:
        raise ValueError("no contrast specs given")
    ids = [s.id for s in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"duplicate contrast id(s) {dup}")
    return out


def _parse_contrast(m):
    """A condition-weighted spec (``conditions``) or a one-condition spec."""
    if isinstance(m, CrossStudySpec) or (isinstance(m, Mapping) and "terms" in m):
        raise ValueError(f"contrast {getattr(m, 'id', None) or m.get('id')}: a cross-study "
                         "contrast (terms) needs the run tables of its studies: "
                         "cross_study_table")
    if is_condition_contrast(m):
        return ConditionContrastSpec.from_mapping(m)
    return ContrastSpec.from_mapping(m)


# ------------------------------------------------------------------ contrasts
_ROW_NAN_STATS = ("effect", "ci_low", "ci_high", "p_raw")
SIGN_FLIP = "sign-flip"
"""``test`` column of a one-condition row: exact session-level sign-flip test."""


def _evaluate_contrast(runs, spec: ContrastSpec, n_resamples: int, seed) -> dict:
    p = pair_runs(runs, spec.id, spec.condition, spec.arms)
    y, binary = finite_endpoint_matrix(p, spec.endpoint, spec.id)
    w = np.array([wt for _, wt in spec.weights])
    d = y @ w if y.shape[0] else np.zeros(0)
    session = p.index.get_level_values("session").to_numpy()
    n, n_sessions = int(y.shape[0]), int(pd.unique(session).size)
    two_arm = spec.arm_a is not None
    row: dict = {
        "id": spec.id, "family": spec.family, "status": spec.status,
        "condition": spec.condition, "arm_a": spec.arm_a, "arm_b": spec.arm_b,
        "endpoint": spec.endpoint, "alternative": spec.alternative, "binary": binary,
        "n_pairs": n, "n_sessions": n_sessions,
        "arms": list(spec.arms), "weights": w.tolist(),
        "k_by_arm": [int(k) for k in y.sum(axis=0)] if binary else [],
        "conditions": [], "condition_weights": [], "condition_effects": [],
        "term_studies": [], "term_arms_a": [], "term_arms_b": [], "test": SIGN_FLIP,
        "n_timebase_excluded_runs": p.n_timebase_excluded_runs,
        "n_timebase_excluded_pairs": p.n_timebase_excluded_pairs,
        "note": "",
    }
    row["mean_a"] = float(y[:, 0].mean()) if n and two_arm else math.nan
    row["mean_b"] = float(y[:, 1].mean()) if n and two_arm else math.nan
    for j, arm in enumerate(("a", "b")):
        if binary and n and two_arm:
            k = int(y[:, j].sum())
            lo, hi = wilson_interval(k, n)
            row |= {f"k_{arm}": k, f"n_{arm}": n, f"wilson_{arm}_low": lo,
                    f"wilson_{arm}_high": hi}
        else:
            row |= {f"k_{arm}": pd.NA, f"n_{arm}": pd.NA,
                    f"wilson_{arm}_low": math.nan, f"wilson_{arm}_high": math.nan}

    if n_sessions >= 2:
        zeros = np.zeros_like(d)
        se = session_equal_effect(d, zeros, session)
        boot = cluster_bootstrap(d, zeros, session, n_resamples, 0.95, seed)
        row |= {"effect": se.effect, "ci_low": boot.low, "ci_high": boot.high,
                "p_raw": sign_flip_test(se.by_session.to_numpy(), spec.alternative),
                "loso": loso_consistent(se.by_session.to_numpy()),
                "sessions": [str(s) for s in se.by_session.index],
                "session_effects": se.by_session.to_list()}
    else:
        row |= dict.fromkeys(_ROW_NAN_STATS, math.nan)
        row |= {"loso": False, "sessions": [], "session_effects": []}
        row["note"] = (f"fewer than 2 sessions in the analysis set "
                       f"(S = {n_sessions}); no inference")

    allruns = pd.concat(list(p.arms.values()))
    row |= integrity_counts(allruns, spec.gates, spec.id)
    if check_speed_column(allruns, spec.gates, spec.id):
        row["speed_diff_mps"], row["speed_diff_max_abs_mps"] = speed_match(
            p, session, n_sessions)
    else:
        row |= nan_speed()
    row |= gate_results(spec.gates, row)
    return row


def _not_run_row(spec, reason: str) -> dict:
    """The row of a prespecified contrast that has no data by design (a located condition
    whose stage 1 chose no point): no pairs, no statistics, no gate passes."""
    across = is_condition_contrast(spec)
    row = {"id": spec.id, "family": spec.family, "status": spec.status,
           "condition": spec.condition, "arm_a": spec.arm_a, "arm_b": spec.arm_b,
           "endpoint": spec.endpoint, "alternative": spec.alternative, "binary": False,
           "n_pairs": 0, "n_sessions": 0, "arms": list(spec.arms),
           "weights": [w for _, w in spec.weights], "k_by_arm": [],
           "conditions": [c for c, _ in spec.conditions] if across else [],
           "condition_weights": [w for _, w in spec.conditions] if across else [],
           "condition_effects": [], "term_studies": [], "term_arms_a": [],
           "term_arms_b": [], "test": TEST if across else SIGN_FLIP,
           "n_timebase_excluded_runs": 0, "n_timebase_excluded_pairs": 0,
           "loso": False, "sessions": [], "session_effects": [],
           "n_incomplete_window": 0, "gates_pass": False, "note": f"not run: {reason}"}
    row |= dict.fromkeys(("k_a", "n_a", "k_b", "n_b", *COUNT_COLUMNS), pd.NA)
    row |= dict.fromkeys((*_ROW_NAN_STATS, "mean_a", "mean_b", "wilson_a_low",
                          "wilson_a_high", "wilson_b_low", "wilson_b_high", "speed_diff_mps",
                          "speed_diff_max_abs_mps"), math.nan)
    row |= dict.fromkeys(GATE_COLUMNS)
    return row


def contrast_table(runs: pd.DataFrame, contrasts: Iterable, alpha: float = 0.05,
                   n_resamples: int = 10_000, seed: int | None = 0,
                   not_run: Mapping[str, str] | None = None) -> pd.DataFrame:
    """One effects row per prespecified contrast (docs/interfaces.md,
    effects row; docs/statistics.md, contrasts).

    Columns: the spec fields (``arm_a``/``arm_b`` None for a ``weights`` contrast,
    ``condition`` None for a condition-weighted one); ``binary``; ``n_pairs``,
    ``n_sessions``; ``arms``, ``weights`` and, for binary endpoints at one condition,
    ``k_by_arm``; for two-arm binary contrasts at one condition ``k_a``/``n_a``/``k_b``/
    ``n_b`` and Wilson 95 % bounds ``wilson_{a,b}_{low,high}``; ``mean_a``/``mean_b``;
    ``conditions``/``condition_weights``/``condition_effects`` (condition-weighted rows:
    the conditions, their w_c and θ̂_c; cross-study rows the terms'; empty lists
    otherwise); ``term_studies``/``term_arms_a``/``term_arms_b`` (cross-study rows,
    :func:`cross_study_table`: each term's study and arms; empty lists here); ``test``
    (``"sign-flip"`` or ``"wilcoxon-session-tuples"``); the ``effect`` -- θ̂ of
    d = Σ w y (arm A − arm B for two arms) at one condition, L̂ = Σ_c w_c θ̂_c across
    conditions -- with ``sessions``/``session_effects`` (d̄_s per session, or D_j per
    session tuple); the two-level cluster-bootstrap 95 % percentile interval
    ``ci_low``/``ci_high``; ``p_raw`` of the row's test (the spec's alternative) and
    ``p_holm`` (plain Holm over all contrasts of the same ``family``, whatever their
    status and kind); ``loso``; integrity counts (``n_timebase_excluded_runs``/
    ``_pairs``, ``n_incomplete_window``, ``n_over_125_7``, ``n_over_200``,
    ``n_over_221_2``); ``speed_diff_mps`` (:func:`analysis._pairing.speed_match`; across
    conditions the per-condition value of largest magnitude) and
    ``speed_diff_max_abs_mps``; one ``gate_*`` column per gate (NA when the spec does not
    apply it); ``gates_pass`` (all applied gates); ``claim_passes`` (confirmatory rows:
    p_holm < alpha and gates_pass; NA for descriptive rows); ``note``.

    The bootstrap of every row uses ``seed`` (rows do not depend on each other or on
    their order). A row without a p-value (fewer than two sessions left) enters its
    family's Holm adjustment with p = 1 (conservative) and gets ``p_holm`` NaN; so does a
    condition-weighted row with a condition of fewer than two sessions or fewer than two
    session tuples.

    ``not_run`` maps contrast ids to the reason they have no data by design (a located
    condition whose stage 1 found no point, docs/protocol.md, located conditions): such a
    contrast is not evaluated; its row has no statistics, ``gates_pass`` False, ``note``
    "not run: <reason>", and it counts in its family's Holm adjustment with p = 1, so the
    family size stays the prespecified one.
    """
    specs = _parse_specs(contrasts, _parse_contrast)
    alpha = _check_alpha(alpha)
    if not isinstance(runs, pd.DataFrame):
        raise ValueError("runs must be a pandas DataFrame (docs/interfaces.md §4)")
    not_run = dict(not_run or {})
    unknown = sorted(set(not_run) - {s.id for s in specs})
    if unknown:
        raise ValueError(f"not_run names contrast(s) not in the specs: {unknown}")
    rows = [_not_run_row(s, not_run[s.id]) if s.id in not_run
            else evaluate_across(runs, s, n_resamples, seed) if is_condition_contrast(s)
            else _evaluate_contrast(runs, s, n_resamples, seed) for s in specs]
    return _table(rows, alpha)


def cross_study_table(runs: Mapping[str, pd.DataFrame], contrasts: Iterable,
                      alpha: float = 0.05, n_resamples: int = 10_000,
                      seed: int | None = 0) -> pd.DataFrame:
    """One effects row per prespecified cross-study contrast (``terms``;
    :mod:`analysis.cross_study`), from the run tables of the studies its terms name
    (``runs``: study → run table). Columns, Holm within ``family``, ``claim_passes`` and
    the bootstrap seed as :func:`contrast_table`."""
    specs = _parse_specs(contrasts, CrossStudySpec.from_mapping)
    alpha = _check_alpha(alpha)
    if not isinstance(runs, Mapping) or not all(isinstance(r, pd.DataFrame)
                                                for r in runs.values()):
        raise ValueError("runs must map study ids to run tables (pandas DataFrames, "
                         "docs/interfaces.md §4)")
    return _table([evaluate_cross_study(runs, s, n_resamples, seed) for s in specs], alpha)


def _check_alpha(alpha) -> float:
    alpha = float(alpha)
    if not 0 < alpha < 1:
        raise ValueError(f"alpha must lie in (0, 1), got {alpha}")
    return alpha


EFFECTS_COLUMNS = (
    "id", "family", "status", "condition", "arm_a", "arm_b", "endpoint", "alternative",
    "binary", "n_pairs", "n_sessions", "k_a", "n_a", "k_b", "n_b", "wilson_a_low",
    "wilson_a_high", "wilson_b_low", "wilson_b_high", "mean_a", "mean_b", "effect",
    "ci_low", "ci_high", "p_raw", "p_holm", "loso", "arms", "weights", "k_by_arm",
    "conditions", "condition_weights", "condition_effects", "term_studies", "term_arms_a",
    "term_arms_b", "test", "n_timebase_excluded_runs", "n_timebase_excluded_pairs",
    "sessions", "session_effects", "n_incomplete_window", *COUNT_COLUMNS, "speed_diff_mps",
    "speed_diff_max_abs_mps", *GATE_COLUMNS, "gates_pass", "claim_passes", "note")
"""The columns of every effects table, in order (:func:`contrast_table`,
:func:`cross_study_table`)."""


def _table(rows: list[dict], alpha: float) -> pd.DataFrame:
    """The effects table of evaluated rows: Holm within each family, ``claim_passes``,
    column types, :data:`EFFECTS_COLUMNS` in order."""
    table = pd.DataFrame(rows)
    table["p_holm"] = math.nan
    for _, idx in table.groupby("family", sort=False).groups.items():
        raw = table.loc[idx, "p_raw"].to_numpy(dtype=float)
        adj = holm(np.where(np.isfinite(raw), raw, 1.0))
        table.loc[idx, "p_holm"] = np.where(np.isfinite(raw), adj, math.nan)
    claim = []
    for r in table.itertuples():
        if r.status != "confirmatory":
            claim.append(pd.NA)
        else:
            claim.append(bool(np.isfinite(r.p_holm) and r.p_holm < alpha and r.gates_pass))
    table["claim_passes"] = pd.array(claim, dtype="boolean")
    for c in ("k_a", "n_a", "k_b", "n_b", *COUNT_COLUMNS):
        table[c] = pd.array([pd.NA if v is pd.NA else int(v) for v in table[c]],
                            dtype="Int64")
    for c in [c for c in table.columns if c.startswith("gate_")]:
        table[c] = pd.array([pd.NA if v is None else bool(v) for v in table[c]],
                            dtype="boolean")
    return table[list(EFFECTS_COLUMNS)]


# ------------------------------------------------------------------ ladders
def ladder_table(runs: pd.DataFrame, ladders: Iterable, n_resamples: int = 10_000,
                 seed: int | None = 0, confidence: float = 0.95) -> pd.DataFrame:
    """Mechanism-ladder rows (paper Sec. V speed ladders and kicker ladders).

    Per spec: paired differences d = y_A − y_B over the pairs of the condition (paired
    as in :func:`contrast_table`, time-base failures excluded and counted); the median
    of d with a percentile bootstrap interval (pairs resampled, ``confidence``); the
    exact one-sample Wilcoxon signed-rank test (statistic W+, zeros dropped, exact
    under ties) and the exact sign test, both with the spec's alternative; Holm within
    ``family`` separately for the Wilcoxon (``p_wilcoxon_holm``) and sign-test
    (``p_sign_holm``) p-values.
    """
    specs = _parse_specs(ladders, LadderSpec.from_mapping)
    rows = []
    for s in specs:
        p = pair_runs(runs, s.id, s.condition, (s.arm_a, s.arm_b))
        y, _ = endpoint_matrix(p, s.endpoint, s.id)
        d = y[:, 0] - y[:, 1]
        bad = ~np.isfinite(d)
        if bad.any() and s.on_missing == "error":
            raise ValueError(f"ladder {s.id}: endpoint {s.endpoint!r} is missing (NaN) in "
                             f"(session, pair) {list(p.index[bad])[:5]}")
        d = d[~bad]
        if d.size < 2:
            raise ValueError(f"ladder {s.id}: needs at least 2 pairs, got {d.size}")
        boot = median_bootstrap(d, n_resamples, confidence, seed)
        w = wilcoxon_exact(d, s.alternative)
        st = sign_test(d, s.alternative)
        rows.append({
            "id": s.id, "family": s.family, "condition": s.condition, "arm_a": s.arm_a,
            "arm_b": s.arm_b, "endpoint": s.endpoint, "alternative": s.alternative,
            "n_pairs": int(d.size), "n_missing_pairs_dropped": int(bad.sum()),
            "n_timebase_excluded_runs": p.n_timebase_excluded_runs,
            "n_timebase_excluded_pairs": p.n_timebase_excluded_pairs,
            "median_diff": boot.estimate, "ci_low": boot.low, "ci_high": boot.high,
            "wilcoxon_w_plus": w.statistic, "wilcoxon_method": w.method,
            "p_wilcoxon": w.pvalue, "n_positive": st.k_positive, "n_nonzero": st.n_nonzero,
            "p_sign": st.pvalue,
        })
    table = pd.DataFrame(rows)
    for col in ("p_wilcoxon", "p_sign"):
        table[f"{col}_holm"] = math.nan
        for _, idx in table.groupby("family", sort=False).groups.items():
            table.loc[idx, f"{col}_holm"] = holm(table.loc[idx, col].to_numpy(dtype=float))
    return table
