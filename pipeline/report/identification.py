"""The identification's report (results/identify/report.md, search.png, records.json):
the answer first (identified or not, and why), then the check of the best candidates,
the chosen (or best) set against its ranges, the search figure, the conflicting
targets, and the method's provenance. Rendered with the main report's block model
(``pipeline.report.render``)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

import provenance
from pipeline import layout
from pipeline.identify import search
from pipeline.identify.job import method_of, read_tables
from pipeline.identify.parameters import nominal_values
from pipeline.protocol import freeze
from pipeline.protocol.identification import Identification
from pipeline.records import chain
from pipeline.report.render import markdown
from pipeline.report.render.document import Badge, Figure, Heading, Table, Text

FIGURE = "search.png"
NOMINAL_FILLET_PROFILE = "tabletop_35"
"""A ramp of the nominal terrain whose entry fillet is the one every ramp shares (10 m)."""


def search_figure(method: Identification, candidates: pd.DataFrame, checked: pd.DataFrame,
                  chosen: str | None, path: Path) -> None:
    """The search: loss of every candidate in evaluation order with the best so far, and
    loss against each parameter (unit-cube position), checked candidates ringed."""
    import matplotlib  # deferred: only the report job draws

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # deferred: after the backend is chosen

    params = method.parameters
    cols = 4
    rows = 1 + -(-len(params) // cols)
    fig = plt.figure(figsize=(12, 2.4 * rows), constrained_layout=True)
    grid = fig.add_gridspec(rows, cols)
    ax = fig.add_subplot(grid[0, :])
    loss = candidates["loss"].to_numpy(dtype=float)
    order = np.arange(1, len(loss) + 1)
    floor = max(1e-3, float(np.nanmin(loss[loss > 0])) / 2) if (loss > 0).any() else 1e-3
    shown = np.maximum(loss, floor)
    sobol = (candidates["stage"] == "sobol").to_numpy()
    refused = candidates["refused"].astype(bool).to_numpy()
    kinds = (("Sobol", sobol & ~refused, dict(s=8, color="#7f7f7f")),
             ("refinement", ~sobol & ~refused, dict(s=10, color="#1f77b4")),
             ("refused by sim", refused, dict(s=10, color="#bbbbbb", marker="x")))
    for label, mask, style in kinds:
        ax.scatter(order[mask], shown[mask], label=label, **style)
    ax.plot(order, np.maximum(np.minimum.accumulate(loss), floor), color="#d62728",
            label="best so far")
    ax.set_yscale("log")
    ax.set_xlabel("candidate (evaluation order)")
    ax.set_ylabel("loss (nuisance-free)")
    ax.legend(loc="upper right", fontsize=8)
    ids = set(checked["candidate_id"])
    ringed = candidates["candidate_id"].isin(ids).to_numpy()
    for i, p in enumerate(params):
        a = fig.add_subplot(grid[1 + i // cols, i % cols])
        u = candidates[f"{search.UNIT_PREFIX}{p.id}"].to_numpy(dtype=float)
        for _, mask, style in kinds:
            a.scatter(u[mask], shown[mask], **{**style, "s": 4})
        a.scatter(u[ringed], shown[ringed], s=30, facecolors="none", edgecolors="#d62728")
        if chosen is not None:
            pick = (candidates["candidate_id"] == chosen).to_numpy()
            a.scatter(u[pick], shown[pick], s=60, marker="*", color="#2ca02c")
        a.set_yscale("log")
        a.set_xlim(-0.02, 1.02)
        a.set_title(f"{p.id} [{p.low:g}, {p.high:g}]", fontsize=8)
        a.tick_params(labelsize=7)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _checks_frame(checks: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for (cid, rank), group in checks.groupby(["candidate_id", "rank"], sort=False):
        row = {"rank": int(rank), "candidate": cid}
        for _, r in group.iterrows():
            span = (f"{r['successes']}/{r['n']} runs pass the criterion; rule {r['rule']}"
                    if "successes" in r["rule"] else f"{r['low']:.3g} … {r['high']:.3g}")
            row[r["target"]] = Badge("pass" if r["passed"] else "fail",
                                     "pass" if r["passed"] else "fail", span)
        row["at edge"] = group["at_edge"].iloc[0] or "—"
        rows.append(row)
    return pd.DataFrame(rows).sort_values("rank")


def _ranges_frame(method: Identification, row: pd.Series, nominal: dict) -> pd.DataFrame:
    e = method.design.edge
    out = []
    for p in method.parameters:
        u = float(row[f"{search.UNIT_PREFIX}{p.id}"])
        edge = (not p.physical_bounds) and not e <= u <= 1 - e
        out.append({"parameter": p.id, "low": p.low, "high": p.high,
                    "value": float(row[p.id]), "nominal": nominal.get(p.id, "—"),
                    "position in range": round(u, 3),
                    "at edge": Badge("edge", "fail") if edge else Badge("inside", "pass"),
                    "source": p.source})
    return pd.DataFrame(out)


def _targets_frame(method: Identification, best: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for t in method.targets:
        bounds = " … ".join([f"{t.lower:g}" if t.lower is not None else "−∞",
                             f"{t.upper:g}" if t.upper is not None else "∞"])
        row = {"target": t.id, "kind": "hard" if t.hard else "soft", "bounds": bounds}
        for _, b in best.iterrows():
            term = float(b[f"term_{t.id}"])
            row[str(b["candidate_id"])] = Badge(f"{float(b[f'value_{t.id}']):.3g}",
                                                "pass" if term == 0 else "fail",
                                                f"term {term:.3g}")
        rows.append(row)
    return pd.DataFrame(rows)


def document(protocol, out: Path) -> list:
    """The report's blocks; writes the figure and records.json under ``out``."""
    method = method_of(protocol)
    result_chain = chain.verify(protocol)
    provenance.write_json(Path(out) / Path(layout.IDENTIFY_RECORDS).name,
                          {"root_sha256": result_chain.root_sha256,
                           "files": result_chain.files})
    candidates, _ = read_tables(protocol, layout.identify_search_paths(
        method.design, "candidates"))
    result = provenance.read_frame(Path(layout.IDENTIFY_RESULT))[0].iloc[0]
    checks = provenance.read_frame(Path(layout.IDENTIFY_CHECKS))[0]
    conflicts = provenance.read_frame(Path(layout.IDENTIFY_CONFLICTS))[0]
    checked = search.check_candidates(method, candidates)
    chosen = result["chosen"] if isinstance(result["chosen"], str) else None
    search_figure(method, candidates, checked, chosen, Path(out) / FIGURE)
    entry = freeze.frozen_entry(protocol)
    stopped = [provenance.read_provenance(Path(p)).get("stopped", "")
               for p in layout.identify_search_paths(method.design, "candidates")]
    stopped = sorted({s for s in stopped if s})
    best_row = candidates.sort_values(["loss", "candidate_id"], kind="mergesort").iloc[0]
    shown = (candidates[candidates["candidate_id"] == chosen].iloc[0] if chosen
             else best_row)
    n_sobol = int((candidates["stage"] == "sobol").sum())
    blocks = [
        Heading(1, "Platform identification"),
        Text(f"Profile `{protocol.profile}`, method `{method.id}`, protocol "
             f"`{protocol.sha256[:12]}`" + (f" (frozen {entry['frozen_at_utc']})"
                                            if entry else "")
             + f"; verified result set root `{result_chain.root_sha256[:12]}`."),
        Text(("**Identified: " + chosen + ".** " if chosen else "**Not identified.** ")
             + str(result["reason"])),
        Text(f"{len(candidates)} candidates evaluated nuisance-free ({n_sobol} Sobol, "
             f"{len(candidates) - n_sobol} refinement; "
             f"{int(candidates['refused'].astype(bool).sum())} refused by sim as not a "
             "physical car, kept as failures); best search loss "
             f"{best_row['loss']:.4g} ({best_row['candidate_id']}). "
             + (f"The refinement stopped: {'; '.join(stopped)}." if stopped else
                "The refinement ran every round.")),
        Heading(2, "Check of the best candidates under nuisance"),
        Table(_checks_frame(checks), f"Hard targets over {method.design.check_sessions} "
              f"sessions × {method.design.check_pairs} pairs per condition; the badge says "
              "whether the target's rule holds, its note how many runs passed the "
              "post-touchdown criterion, or the range of the quantity.", anchor="checks",
              wide=True),
        Heading(2, "The chosen set against its ranges" if chosen else
                "The best candidate against its ranges"),
        Table(_ranges_frame(method, shown, nominal_values(
            protocol.vehicle, protocol.terrain["profiles"][NOMINAL_FILLET_PROFILE][
                "fillet_radius_m"])),
              f"Candidate {shown['candidate_id']}: each parameter's value, the nominal "
              "platform's, and its position in the range (0 = low, 1 = high).",
              anchor="ranges"),
        Heading(2, "Targets of the best search candidates"),
        Table(_targets_frame(method, checked), "Each target's quantity (nuisance-free "
              "search run) and loss term for the checked candidates.", anchor="targets",
              wide=True),
        Heading(2, "The search"),
        Figure(FIGURE, "Loss of every candidate in evaluation order (top) and against each "
               "parameter's position in its range (grey: Sobol, blue: refinement, crosses: "
               "refused by sim, at the missing-term loss); ringed: the checked candidates; "
               "star: the chosen one.", anchor="search"),
        Heading(2, "Conflicting targets"),
    ]
    unmet = conflicts[~conflicts["met_together"].astype(bool)].sort_values(
        "best_compromise", ascending=False)
    if len(unmet):
        blocks.append(Table(unmet.reset_index(drop=True), "Pairs of hard targets no "
                            "evaluated candidate met at once: the best compromise "
                            "min over candidates of max(h_a, h_b).", anchor="conflicts"))
    else:
        blocks.append(Text("Every pair of hard targets was met at once by some candidate."))
    blocks += [Heading(2, "Method"), Text(method.description.strip()),
               Text(json.dumps({"seed": method.seed, "design": method.design.__dict__}))]
    return blocks


def write_report(protocol, out: Path) -> None:
    """The job of rule ``identify_report``: report.md and search.png under ``out``, and
    the verified records (``layout.IDENTIFY_RECORDS``)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    blocks = document(protocol, out)
    (out / Path(layout.IDENTIFY_REPORT).name).write_text(markdown.render(blocks),
                                                          encoding="utf-8")
