"""Prespecified contrasts (SPEC §9; docs/interfaces.md §5; paper Sec. IV last paragraph
and Sec. V) and mechanism-ladder rows.

Pairs: rows of the run table (docs/interfaces.md §4) are paired by
``(condition, session, pair)``; within a contrast each pair must hold exactly one run of
``arm_a`` and one of ``arm_b``. A missing arm or a duplicated run is a ValueError naming
the pairs -- never a silent drop. The only exclusion is the time-base gate (SPEC §8):
a pair in which either run has ``timebase_ok == False`` is excluded from the analysis
set, and the excluded runs and pairs are counted in the row.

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

from ._checks import ALTERNATIVES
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

PAIR_KEYS = ("condition", "session", "pair")
STATUSES = ("confirmatory", "descriptive")
HARD_LIMIT_GATES = {
    "hard_limit_125_7": "wheel_over_125_7",
    "hard_limit_200": "wheel_over_200",
    "hard_limit_221_2": "wheel_over_221_2",
}
BOOL_GATES = ("timebase", "loso", "complete_window", *HARD_LIMIT_GATES)
GATE_KEYS = ("speed_match_tol_mps", *BOOL_GATES)
_OPTIONAL_TEXT = ("description", "note", "label")


# ------------------------------------------------------------------ specs
@dataclass(frozen=True)
class ContrastSpec:
    """One prespecified contrast (docs/interfaces.md §5).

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
        cid = m.get("id", "<no id>")
        required = ("id", "family", "status", "condition", "endpoint", "alternative")
        missing = [k for k in required if k not in m]
        two_arm = "arm_a" in m or "arm_b" in m
        if "weights" in m and two_arm:
            raise ValueError(f"contrast {cid}: give either arm_a/arm_b or weights, not both")
        if "weights" not in m:
            missing += [k for k in ("arm_a", "arm_b") if k not in m]
        if missing:
            raise ValueError(f"contrast {cid}: missing field(s) {missing}")
        unknown = sorted(set(m) - {*required, "arm_a", "arm_b", "weights", "gates",
                                   *_OPTIONAL_TEXT})
        if unknown:
            raise ValueError(f"contrast {cid}: unknown field(s) {unknown}")
        if m["status"] not in STATUSES:
            raise ValueError(f"contrast {cid}: status must be one of {STATUSES}, "
                             f"got {m['status']!r}")
        if m["alternative"] not in ALTERNATIVES:
            raise ValueError(f"contrast {cid}: alternative must be one of {ALTERNATIVES}, "
                             f"got {m['alternative']!r}")
        if two_arm:
            if m["arm_a"] == m["arm_b"]:
                raise ValueError(f"contrast {cid}: arm_a and arm_b are both {m['arm_a']!r}")
            weights = ((str(m["arm_a"]), 1.0), (str(m["arm_b"]), -1.0))
        else:
            w = m["weights"]
            if not isinstance(w, Mapping) or len(w) < 2:
                raise ValueError(f"contrast {cid}: weights must map at least two arms to "
                                 f"coefficients, got {w!r}")
            for arm, v in w.items():
                if isinstance(v, bool) or not isinstance(v, int | float) \
                        or not math.isfinite(v) or v == 0:
                    raise ValueError(f"contrast {cid}: weight of arm {arm!r} must be a "
                                     f"nonzero number, got {v!r}")
            if abs(math.fsum(w.values())) > 1e-12:
                raise ValueError(f"contrast {cid}: weights must sum to zero (a contrast), "
                                 f"got sum {math.fsum(w.values())}")
            weights = tuple((str(arm), float(v)) for arm, v in w.items())
        gates = dict(m.get("gates") or {})
        bad = sorted(set(gates) - set(GATE_KEYS))
        if bad:
            raise ValueError(f"contrast {cid}: unknown gate(s) {bad}; known: {list(GATE_KEYS)}")
        tol = gates.get("speed_match_tol_mps")
        if tol is not None and (isinstance(tol, bool) or not isinstance(tol, int | float)
                                or not tol >= 0):
            raise ValueError(f"contrast {cid}: gates.speed_match_tol_mps must be a "
                             f"non-negative number or null, got {tol!r}")
        for g in BOOL_GATES:
            if g in gates and not isinstance(gates[g], bool):
                raise ValueError(f"contrast {cid}: gates.{g} must be true or false, "
                                 f"got {gates[g]!r}")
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
        unknown = sorted(set(m) - set(required) - {"on_missing", "status", *_OPTIONAL_TEXT})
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


# ------------------------------------------------------------------ pairing
@dataclass(frozen=True, eq=False)
class PairedRuns:
    """Runs of the arms of one condition, one row per pair (index: session, pair).

    ``arms`` maps each arm to its run rows (all run-table columns, the same sorted
    (session, pair) index for every arm), restricted to the analysis set;
    ``n_timebase_excluded_runs``/``_pairs`` count what the time-base exclusion removed.
    """

    arms: dict
    n_timebase_excluded_runs: int
    n_timebase_excluded_pairs: int

    @property
    def index(self) -> pd.MultiIndex:
        """(session, pair) of the analysis set."""
        return next(iter(self.arms.values())).index

    def column(self, col: str) -> np.ndarray:
        """(n_pairs, n_arms) float matrix of a run-table column, arms in spec order."""
        return np.column_stack([df[col].astype(float).to_numpy()
                                for df in self.arms.values()])


def _flags(df: pd.DataFrame, col: str, cid: str) -> pd.Series:
    """A boolean run-table column as bools; a missing value is an error, not a False."""
    if col not in df.columns:
        raise ValueError(f"contrast {cid}: run table is missing column {col!r}")
    values = df[col]
    if values.isna().any():
        keys = list(values.index[values.isna()])[:5]
        raise ValueError(f"contrast {cid}: column {col!r} is missing (NA) in "
                         f"(session, pair) {keys}")
    return values.astype(bool)


def pair_runs(runs: pd.DataFrame, cid: str, condition: str, arms) -> PairedRuns:
    """Pair the runs of ``arms`` in ``condition`` by (session, pair).

    Raises ValueError for missing columns, an arm without runs, duplicated runs and pairs
    missing an arm. Pairs in which any run failed the time-base check are excluded and
    counted.
    """
    arms = list(arms)
    need = [*PAIR_KEYS, "arm", "timebase_ok"]
    missing = [c for c in need if c not in runs.columns]
    if missing:
        raise ValueError(f"contrast {cid}: run table is missing column(s) {missing}")
    sub = runs[(runs["condition"].astype(str) == condition) & runs["arm"].isin(arms)]
    for arm in arms:
        if not (sub["arm"] == arm).any():
            raise ValueError(f"contrast {cid}: no runs of arm {arm!r} in condition "
                             f"{condition!r}")
    dup = sub.duplicated(["session", "pair", "arm"], keep=False)
    if dup.any():
        keys = sub.loc[dup, ["session", "pair", "arm"]].drop_duplicates()
        raise ValueError(f"contrast {cid}: duplicated runs for (session, pair, arm) "
                         f"{list(keys.itertuples(index=False, name=None))[:5]}")
    frames = {arm: sub[sub["arm"] == arm].set_index(["session", "pair"]).sort_index()
              for arm in arms}
    union = frames[arms[0]].index
    for df in frames.values():
        union = union.union(df.index)
    msg = [f"arm {arm!r} missing in (session, pair) {list(union.difference(df.index))[:5]}"
           for arm, df in frames.items() if len(union.difference(df.index))]
    if msg:
        raise ValueError(f"contrast {cid} (condition {condition!r}): incomplete pairs: "
                         + "; ".join(msg))
    ok = pd.DataFrame({arm: _flags(df, "timebase_ok", cid) for arm, df in frames.items()})
    keep = ok.all(axis=1)
    n_runs = int((~ok).to_numpy().sum())
    return PairedRuns({arm: df[keep] for arm, df in frames.items()}, n_runs,
                      int((~keep).sum()))


def _endpoint_matrix(p: PairedRuns, endpoint: str, cid: str):
    first = next(iter(p.arms.values()))
    if endpoint not in first.columns:
        raise ValueError(f"contrast {cid}: endpoint {endpoint!r} is not a run-table column")
    binary = all(pd.api.types.is_bool_dtype(df[endpoint]) for df in p.arms.values())
    return p.column(endpoint), binary


# ------------------------------------------------------------------ contrasts
_ROW_NAN_STATS = ("effect", "ci_low", "ci_high", "p_raw")


def _speed_match(p: PairedRuns, session: np.ndarray, n_sessions: int):
    """Speed-match statistic: session-equal mean paired entry-speed difference.

    Two arms: θ̂(v_a − v_b). More arms: of all arm pairs (i before j in spec order) the
    θ̂(v_i − v_j) of largest magnitude. Also the largest |v_i − v_j| within any pair.
    NaN when any entry speed is missing or fewer than two sessions remain.
    """
    v = p.column("entry_speed_mps")
    if v.shape[0] == 0 or not np.all(np.isfinite(v)) or n_sessions < 2:
        return math.nan, math.nan
    diffs = [session_equal_effect(v[:, i], v[:, j], session).effect
             for i in range(v.shape[1]) for j in range(i + 1, v.shape[1])]
    best = max(diffs, key=abs)          # the first of largest magnitude
    spread = float(np.max(v.max(axis=1) - v.min(axis=1)))
    return float(best), spread


def _evaluate_contrast(runs, spec: ContrastSpec, n_resamples: int, seed) -> dict:
    p = pair_runs(runs, spec.id, spec.condition, spec.arms)
    y, binary = _endpoint_matrix(p, spec.endpoint, spec.id)
    bad = ~np.all(np.isfinite(y), axis=1)
    if bad.any():
        keys = list(p.index[bad])[:5]
        raise ValueError(f"contrast {spec.id}: endpoint {spec.endpoint!r} is missing (NaN) "
                         f"in (session, pair) {keys}")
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

    # integrity counts over the analysis set (every run of every arm)
    allruns = pd.concat(list(p.arms.values()))
    row["n_incomplete_window"] = int((~(_flags(allruns, "complete", spec.id)
                                        & _flags(allruns, "window_complete", spec.id))).sum())
    for gate, col in HARD_LIMIT_GATES.items():
        if col in allruns.columns:
            row[f"n_{col[len('wheel_'):]}"] = int(_flags(allruns, col, spec.id).sum())
        elif spec.gates.get(gate):
            raise ValueError(f"contrast {spec.id}: gate {gate} needs run-table column {col!r}")
        else:
            row[f"n_{col[len('wheel_'):]}"] = pd.NA

    tol = spec.gates.get("speed_match_tol_mps")
    if "entry_speed_mps" in allruns.columns:
        row["speed_diff_mps"], row["speed_diff_max_abs_mps"] = _speed_match(
            p, session, n_sessions)
    elif tol is not None:
        raise ValueError(f"contrast {spec.id}: speed-match gate needs column "
                         f"'entry_speed_mps'")
    else:
        row["speed_diff_mps"] = row["speed_diff_max_abs_mps"] = math.nan

    # gates (only those the spec asks for; NA otherwise). NaN statistics fail a gate.
    g = spec.gates
    gates = {
        "gate_speed_match": (None if tol is None
                             else bool(abs(row["speed_diff_mps"]) <= tol)),
        "gate_timebase": (p.n_timebase_excluded_runs == 0) if g.get("timebase") else None,
        "gate_loso": bool(row["loso"]) if g.get("loso") else None,
        "gate_complete_window": (row["n_incomplete_window"] == 0
                                 if g.get("complete_window") else None),
    }
    for gate, col in HARD_LIMIT_GATES.items():
        gates[f"gate_{gate}"] = (row[f"n_{col[len('wheel_'):]}"] == 0) if g.get(gate) else None
    row |= gates
    row["gates_pass"] = bool(all(v for v in gates.values() if v is not None))
    return row


def _not_run_row(spec: ContrastSpec, reason: str) -> dict:
    """The row of a prespecified contrast that has no data by design (a located condition
    whose stage 1 chose no point): no pairs, no statistics, no gate passes."""
    row = {"id": spec.id, "family": spec.family, "status": spec.status,
           "condition": spec.condition, "arm_a": spec.arm_a, "arm_b": spec.arm_b,
           "endpoint": spec.endpoint, "alternative": spec.alternative, "binary": False,
           "n_pairs": 0, "n_sessions": 0, "arms": list(spec.arms),
           "weights": [w for _, w in spec.weights], "k_by_arm": [],
           "n_timebase_excluded_runs": 0, "n_timebase_excluded_pairs": 0,
           "loso": False, "sessions": [], "session_effects": [],
           "n_incomplete_window": 0, "gates_pass": False, "note": f"not run: {reason}"}
    row |= dict.fromkeys(("k_a", "n_a", "k_b", "n_b", "n_over_125_7", "n_over_200",
                          "n_over_221_2"), pd.NA)
    row |= dict.fromkeys((*_ROW_NAN_STATS, "mean_a", "mean_b", "wilson_a_low",
                          "wilson_a_high", "wilson_b_low", "wilson_b_high", "speed_diff_mps",
                          "speed_diff_max_abs_mps"), math.nan)
    row |= dict.fromkeys(("gate_speed_match", "gate_timebase", "gate_loso",
                          "gate_complete_window", *(f"gate_{g}" for g in HARD_LIMIT_GATES)))
    return row


def contrast_table(runs: pd.DataFrame, contrasts: Iterable, alpha: float = 0.05,
                   n_resamples: int = 10_000, seed: int | None = 0,
                   not_run: Mapping[str, str] | None = None) -> pd.DataFrame:
    """One effects row per prespecified contrast (docs/interfaces.md §5; SPEC §9).

    Columns: the spec fields (``arm_a``/``arm_b`` None for a ``weights`` contrast);
    ``binary``; ``n_pairs``, ``n_sessions``; ``arms``, ``weights`` and, for binary
    endpoints, ``k_by_arm``; for two-arm binary contrasts ``k_a``/``n_a``/``k_b``/``n_b``
    and Wilson 95 % bounds ``wilson_{a,b}_{low,high}``; ``mean_a``/``mean_b``; the
    session-equal ``effect`` θ̂ of d = Σ w y (arm A − arm B for two arms) with
    per-session ``sessions``/``session_effects``; the two-level cluster-bootstrap 95 %
    percentile interval ``ci_low``/``ci_high``; exact sign-flip ``p_raw`` (the spec's
    alternative) and ``p_holm`` (plain Holm over all contrasts of the same ``family``,
    whatever their status); ``loso``; integrity counts (``n_timebase_excluded_runs``/
    ``_pairs``, ``n_incomplete_window``, ``n_over_125_7``, ``n_over_200``,
    ``n_over_221_2``); ``speed_diff_mps`` (see :func:`_speed_match`) and
    ``speed_diff_max_abs_mps``; one ``gate_*`` column per gate (NA when the spec does not
    apply it); ``gates_pass`` (all applied gates); ``claim_passes`` (confirmatory rows:
    p_holm < alpha and gates_pass; NA for descriptive rows); ``note``.

    The bootstrap of every row uses ``seed`` (rows do not depend on each other or on
    their order). A row without a p-value (fewer than two sessions left) enters its
    family's Holm adjustment with p = 1 (conservative) and gets ``p_holm`` NaN.

    ``not_run`` maps contrast ids to the reason they have no data by design (a located
    condition whose stage 1 found no point, docs/pipeline.md §6b): such a contrast is not
    evaluated; its row has no statistics, ``gates_pass`` False, ``note`` "not run:
    <reason>", and it counts in its family's Holm adjustment with p = 1, so the family
    size stays the prespecified one.
    """
    specs = _parse_specs(contrasts, ContrastSpec.from_mapping)
    alpha = float(alpha)
    if not 0 < alpha < 1:
        raise ValueError(f"alpha must lie in (0, 1), got {alpha}")
    if not isinstance(runs, pd.DataFrame):
        raise ValueError("runs must be a pandas DataFrame (docs/interfaces.md §4)")
    not_run = dict(not_run or {})
    unknown = sorted(set(not_run) - {s.id for s in specs})
    if unknown:
        raise ValueError(f"not_run names contrast(s) not in the specs: {unknown}")
    rows = [_not_run_row(s, not_run[s.id]) if s.id in not_run
            else _evaluate_contrast(runs, s, n_resamples, seed) for s in specs]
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
    for c in ("k_a", "n_a", "k_b", "n_b", "n_over_125_7", "n_over_200", "n_over_221_2"):
        table[c] = pd.array([pd.NA if v is pd.NA else int(v) for v in table[c]],
                            dtype="Int64")
    for c in [c for c in table.columns if c.startswith("gate_")]:
        table[c] = pd.array([pd.NA if v is None else bool(v) for v in table[c]],
                            dtype="boolean")
    first = ["id", "family", "status", "condition", "arm_a", "arm_b", "endpoint",
             "alternative", "binary", "n_pairs", "n_sessions", "k_a", "n_a", "k_b", "n_b",
             "wilson_a_low", "wilson_a_high", "wilson_b_low", "wilson_b_high", "mean_a",
             "mean_b", "effect", "ci_low", "ci_high", "p_raw", "p_holm", "loso"]
    rest = [c for c in table.columns if c not in first and c not in ("claim_passes", "note")]
    return table[[*first, *rest, "claim_passes", "note"]]


# ------------------------------------------------------------------ ladders
def ladder_table(runs: pd.DataFrame, ladders: Iterable, n_resamples: int = 10_000,
                 seed: int | None = 0, confidence: float = 0.95) -> pd.DataFrame:
    """Mechanism-ladder rows (SPEC §9; paper Sec. V speed ladders and kicker ladders).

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
        y, _ = _endpoint_matrix(p, s.endpoint, s.id)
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
