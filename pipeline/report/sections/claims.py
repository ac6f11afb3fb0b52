"""The claims table: each headline claim of the paper, its numbers, ours and a verdict.

The claims and their mapping to contrasts are preregistered in ``protocol/paper.yaml``
(schema ``workflow/schemas/paper.schema.yaml``). Verdict rule (:func:`verdict`), over the
effects rows of the claim's contrasts that this profile ran:

- none ran (or the claim lists none): "not run in this profile";
- at least one is confirmatory: "reproduced" if every confirmatory one has
  ``claim_passes`` (Holm p < alpha and every gate; ``analysis.contrasts``) and, when the
  claim gives ``expected_sign``, an effect of that sign; else "not reproduced";
- all descriptive: "descriptive only".

A claim with ``located_contrasts`` (stage 2 of boundary location, docs/protocol.md, located
conditions) is judged at the paper's condition (``contrasts``) and at the located one
separately: "reproduced at the paper's condition", "... at the located condition", "... at
the paper's and the located condition", else the verdict of the paper's condition ("not
reproduced", ...). A located contrast whose stage 1 found no point is present but did not
run.

A claim with a ``summary`` (static authority, hard-limit audit, selector execution,
branch fidelity) is "descriptive only" when the profile has the runs or the audit it
summarises (for selector execution: runs of a speed-gated arm,
``pipeline.report.execution``), else "not run in this profile".

A claim with ``relative_endpoints`` (the paper states the change as a percent, e.g. the
landing-end variants' peak deceleration, Table I) shows each two-arm row of those
endpoints also relative to the arm-B mean (:func:`relative_text`).
"""

import math
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from pipeline import protocol as protocol_loader
from pipeline.audits import branch_fidelity
from pipeline.protocol.errors import ProtocolError
from pipeline.report.render.document import Badge, Link, cell
from pipeline.report.sections.contrasts import (
    NOT_RUN_NOTE,
    arm_counts,
    contrast_text,
    display_scale,
    effect_text,
    not_run,
)
from pipeline.report.sections.execution import ours as execution_ours

PAPER_FILE = "paper.yaml"
REPRODUCED, NOT_REPRODUCED = "reproduced", "not reproduced"
DESCRIPTIVE, NOT_RUN = "descriptive only", "not run in this profile"
AT_PAPER = "reproduced at the paper's condition"
AT_LOCATED = "reproduced at the located condition"
AT_BOTH = "reproduced at the paper's and the located condition"
VERDICTS = (REPRODUCED, AT_PAPER, AT_LOCATED, AT_BOTH, NOT_REPRODUCED, DESCRIPTIVE, NOT_RUN)


def paper_claims(protocol) -> list[dict]:
    """The claims of ``protocol/paper.yaml`` (a shared, frozen protocol file)."""
    return protocol.paper["claims"]


def check_references(protocol) -> None:
    """Refuse a claim naming a contrast id that no claim family beside ``paper.yaml`` has
    (under ``claims/`` of the directory the file really lives in: the test protocol links
    protocol/'s shared files), since a typo would otherwise read as "not run in this
    profile"."""
    root = Path(protocol.path(PAPER_FILE)).resolve().parent
    known = {c["id"]: c for path in sorted((root / "claims").glob("*.yaml"))
             for c in protocol_loader.parse_file(root, f"claims/{path.name}")["contrasts"]}
    for i, claim in enumerate(paper_claims(protocol)):
        listed = []
        for key in ("contrasts", "located_contrasts"):
            for j, cid in enumerate(claim.get(key, [])):
                if cid not in known:
                    raise ProtocolError(protocol.path(PAPER_FILE), f"claims[{i}].{key}[{j}]",
                                        "unknown contrast",
                                        f"'{cid}' is in no file under {root / 'claims'}")
                listed.append(known[cid])
        two_arm = {c["endpoint"] for c in listed if "arm_a" in c and "weights" not in c
                   and "conditions" not in c}
        for j, endpoint in enumerate(claim.get("relative_endpoints", [])):
            if endpoint not in two_arm:
                raise ProtocolError(protocol.path(PAPER_FILE),
                                    f"claims[{i}].relative_endpoints[{j}]",
                                    "not the endpoint of a listed two-arm contrast",
                                    f"'{endpoint}': a relative change needs an arm-B mean")


def _passes(row: dict, expected_sign: int | None) -> bool:
    passed = row["claim_passes"]
    if passed is None or passed is pd.NA or not bool(passed):
        return False
    return expected_sign is None or math.copysign(1.0, row["effect"]) == expected_sign


def _ran(rows: pd.DataFrame) -> pd.DataFrame:
    """The rows of contrasts that ran (not those without data by design)."""
    if rows.empty or "note" not in rows.columns:
        return rows
    return rows[~rows["note"].fillna("").astype(str).str.startswith(NOT_RUN_NOTE)]


def located_verdict(paper_rows: pd.DataFrame, located_rows: pd.DataFrame,
                    expected_sign: int | None = None) -> str:
    """The verdict of a claim tested at the paper's and at a located condition."""
    at_paper = verdict(paper_rows, expected_sign) == REPRODUCED
    at_located = verdict(located_rows, expected_sign) == REPRODUCED
    if at_paper and at_located:
        return AT_BOTH
    if at_paper:
        return AT_PAPER
    if at_located:
        return AT_LOCATED
    if verdict(located_rows, expected_sign) == NOT_REPRODUCED:
        return NOT_REPRODUCED
    return verdict(paper_rows, expected_sign)


def verdict(rows: pd.DataFrame, expected_sign: int | None = None) -> str:
    """The verdict of a contrast claim from the effects rows of its contrasts that ran."""
    rows = _ran(rows)
    if rows.empty:
        return NOT_RUN
    confirmatory = rows[rows["status"] == "confirmatory"].to_dict("records")
    if not confirmatory:
        return DESCRIPTIVE
    ok = all(_passes(r, expected_sign) for r in confirmatory)
    return REPRODUCED if ok else NOT_REPRODUCED


def relative_text(r: dict) -> str:
    """The effect of a two-arm row relative to the arm-B (reference) mean, in percent:
    100 θ̂ / ȳ_B with the cluster interval scaled by the same ȳ_B (``mean_b``, the mean over
    the analysis pairs; its own sampling error is not in the interval), e.g.
    ``+2.1 % of the preset_takeoff mean 31.4 [-0.5 %, +4.6 %]``; empty without an arm B,
    an effect or a nonzero finite mean."""
    mean = r.get("mean_b")
    if (r.get("arm_b") is None or mean is None or pd.isna(mean) or mean == 0.0
            or pd.isna(r["effect"])):
        return ""
    pct = [100.0 * r[k] / mean for k in ("effect", "ci_low", "ci_high")]
    return (f"{pct[0]:+.3g} % of the {r['arm_b']} mean {mean:.3g} "
            f"[{pct[1]:+.3g} %, {pct[2]:+.3g} %]")


def describe_row(r: dict, relative: bool = False) -> str:
    """Our numbers of one effects row: the contrast, k/n per arm, effect [cluster CI]
    (with ``relative``, also :func:`relative_text`), Holm p, result; or why it did not
    run."""
    if not_run(r):
        return f"{r['id']} ({r['status']}): {r['note']}"
    factor, unit = display_scale(r["endpoint"])
    unit = f" {unit}" if unit else ""
    counts = arm_counts(r)
    counts = f"{counts}; " if counts else ""
    effect = (f"effect {r['effect'] * factor:+.3g}{unit} [{r['ci_low'] * factor:+.3g}, "
              f"{r['ci_high'] * factor:+.3g}]" if not pd.isna(r["effect"]) else "no effect")
    share = relative_text(r) if relative else ""
    effect = f"{effect}, {share}" if share else effect
    result = ("" if r["status"] != "confirmatory" else
              "; claim passes" if _passes(r, None) else "; claim fails")
    return (f"{r['id']} ({r['status']}, {contrast_text(r)}): {counts}{effect}, "
            f"Holm p = {cell(r['p_holm'])}{result}")


def static_ours(summary: dict, static: dict[str, pd.DataFrame]) -> str | None:
    """Per arm with a summary controller: the paired mean change (and range) per study."""
    parts = []
    unit = " cm" if summary["quantity"].endswith("_cm") else " deg"
    base = summary["quantity"].removesuffix("_cm").removesuffix("_deg")
    suffix = summary["quantity"][len(base):]
    for study_id, frame in static.items():
        for r in frame[frame["controller"].isin(summary["controllers"])].to_dict("records"):
            parts.append(f"{study_id}/{r['arm']}: {r[summary['quantity']]:+.2f}{unit} "
                         f"(range {r[f'{base}_min{suffix}']:+.2f} .. "
                         f"{r[f'{base}_max{suffix}']:+.2f}, {r['pairs']} pairs)")
    return "; ".join(parts) or None


def hard_limit_ours(summary: dict, runs: dict[str, pd.DataFrame]) -> str | None:
    """Runs of the given airborne laws beyond 221.2 and 200 rad/s on any wheel."""
    frames = [r[r["controller_airborne"].isin(summary["airborne"])] for r in runs.values()]
    pooled = pd.concat(frames) if frames else pd.DataFrame()
    if pooled.empty:
        return None
    n = len(pooled)
    over = {k: int(pooled[f"wheel_over_{k}"].fillna(False).astype(bool).sum())
            for k in ("221_2", "200")}
    return (f"{over['221_2']}/{n} runs beyond 221.2 rad/s, {over['200']}/{n} beyond "
            f"200 rad/s ({', '.join(summary['airborne'])} airborne law)")


def branch_fidelity_ours(fidelity: Mapping) -> str | None:
    """Per audited calibration study: matched/queries of each branch category
    (``branch_fidelity.categories``) and the undecided queries."""
    parts = []
    for study_id, data in fidelity.items():
        cats = ", ".join(f"{c.name} {c.matched}/{c.queries}"
                         for c in branch_fidelity.categories(data.frame))
        undecided = int((~data.frame["decided"]).sum())
        parts.append(f"{study_id}: {cats} as specified ({undecided} undecided)")
    return "; ".join(parts) or None


def summary_ours(summary: dict, runs: dict[str, pd.DataFrame],
                 static: dict[str, pd.DataFrame], fidelity: Mapping) -> str | None:
    """Our numbers of a ``summary`` claim, by its kind (None: the profile lacks its runs
    or its audit)."""
    if summary["kind"] == "static_authority":
        return static_ours(summary, static)
    if summary["kind"] == "hard_limit_audit":
        return hard_limit_ours(summary, runs)
    if summary["kind"] == "branch_fidelity":
        return branch_fidelity_ours(fidelity)
    return execution_ours(runs)


def _rows_of(effects: pd.DataFrame, ids: list[str]) -> pd.DataFrame:
    """The effects rows of the listed contrasts present in this profile."""
    return effects[effects["id"].isin(ids)] if not effects.empty else effects


def claims_table(protocol, effects: pd.DataFrame, runs: dict[str, pd.DataFrame],
                 static: dict[str, pd.DataFrame], fidelity: Mapping | None = None
                 ) -> pd.DataFrame:
    """One row per paper claim: section, claim, paper, contrasts, ours, verdict
    (``fidelity``: the branch-fidelity audits, ``inputs.load_branch_fidelity``)."""
    rows = []
    for claim in paper_claims(protocol):
        summary = claim.get("summary")
        if summary:
            ours = summary_ours(summary, runs, static, fidelity or {})
            result = DESCRIPTIVE if ours else NOT_RUN
        else:
            paper_rows = _rows_of(effects, claim["contrasts"])
            located_rows = _rows_of(effects, claim.get("located_contrasts", []))
            sign = claim.get("expected_sign")
            result = (located_verdict(paper_rows, located_rows, sign) if len(located_rows)
                      else verdict(paper_rows, sign))
            relative = set(claim.get("relative_endpoints", []))
            ours = "; ".join(describe_row(r, r["endpoint"] in relative)
                             for frame in (paper_rows, located_rows)
                             for r in frame.to_dict("records")) or None
        listed = [*claim["contrasts"], *claim.get("located_contrasts", [])]
        rows.append({"claim": claim["id"], "section": claim["section"],
                     "statement": claim["claim"], "paper": claim["paper"],
                     "contrasts": ", ".join(listed) or "none",
                     "ours": ours or "", "verdict": result})
    return pd.DataFrame(rows)


VERDICT_TONES = {REPRODUCED: "pass", AT_PAPER: "pass", AT_LOCATED: "pass", AT_BOTH: "pass",
                 NOT_REPRODUCED: "fail", DESCRIPTIVE: "info", NOT_RUN: "none"}
"""The badge tone of each verdict."""
VERDICT_GROUPS = (("reproduced", "pass"), ("not reproduced", "fail"),
                  ("descriptive", "info"), ("not run", "none"))
"""The verdict counts of the report's first screen: every "reproduced ..." verdict counts
as reproduced."""


def claim_anchor(claim_id: str) -> str:
    """The anchor of a claim's detail section."""
    return f"claim-{claim_id}"


def verdict_badge(verdict_text: str) -> Badge:
    return Badge(verdict_text, VERDICT_TONES[verdict_text])


def verdict_counts(table: pd.DataFrame) -> dict[str, int]:
    """How many claims of ``claims_table`` have each verdict group (``VERDICT_GROUPS``)."""
    tones = table["verdict"].map(VERDICT_TONES)
    return {name: int((tones == tone).sum()) for name, tone in VERDICT_GROUPS}


def short_ours(claim_row: dict, effects: pd.DataFrame) -> str:
    """Our headline number of a claim for the first screen: its first confirmatory
    contrast (else its first contrast that ran) as effect [cluster CI] in display units
    with k/n, and how many more contrasts the claim has; a summary claim's first clause."""
    rows = _ran(claim_effects(claim_row, effects))
    if rows.empty:
        text = claim_row["ours"]
        return text.split("; ")[0] + (" …" if "; " in text else "")
    ordered = sorted(rows.to_dict("records"), key=lambda r: r["status"] != "confirmatory")
    first = ordered[0]
    counts = arm_counts(first)
    more = f" (+{len(ordered) - 1} more)" if len(ordered) > 1 else ""
    return f"{first['id']}: {effect_text(first)}{'; ' + counts if counts else ''}{more}"


def first_screen_view(table: pd.DataFrame, effects: pd.DataFrame) -> pd.DataFrame:
    """The claims table of the report's first screen: the claim (a link to its detail
    section), the paper's section and number, ours in short, the verdict as a badge."""
    rows = []
    for r in table.to_dict("records"):
        rows.append({"claim": Link(r["claim"], f"#{claim_anchor(r['claim'])}"),
                     "section": r["section"], "paper": r["paper"],
                     "ours": short_ours(r, effects), "verdict": verdict_badge(r["verdict"])})
    return pd.DataFrame(rows, columns=["claim", "section", "paper", "ours", "verdict"])


def claim_effects(claim_row: dict, effects: pd.DataFrame) -> pd.DataFrame:
    """The effects rows of a claim's listed contrasts present in the profile."""
    ids = [c for c in claim_row["contrasts"].split(", ") if c != "none"]
    return _rows_of(effects, ids) if ids else effects.iloc[0:0]
