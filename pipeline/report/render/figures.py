"""Report figures (results/report/figures/*.png): a registry of what each needs.

Each :class:`FigureSpec` names the paper figure it reproduces, the study kind or endpoint
it needs (``needs``, quoted in the report when the profile lacks it), a ``prepare``
function returning its data from the profile's tables (None: absent, the figure is
skipped) and a ``draw`` function. Drawing uses ``matplotlib.figure.Figure`` directly
(Agg canvas, no pyplot state, no display).
"""

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from analysis.endpoints import EndpointParams, find_events
from pipeline import tables
from pipeline.report import inputs
from pipeline.report.render import figure_data
from pipeline.report.sections.contrasts import display_scale

CORNERS = ("fl", "fr", "rl", "rr")
TRACE_SPAN_S = (-1.0, 0.5)          # stroke-trace time axis around liftoff (s)
PAPER_COLOR = "#c0392b"             # the paper's values, in every figure
OURS_COLOR = "#1f4e79"


@dataclass(frozen=True)
class FigureInputs:
    """What the figures may read: the profile, its tables and its condition table."""

    protocol: Any
    studies: dict[str, inputs.StudyData]
    effects: pd.DataFrame
    conditions: pd.DataFrame
    boundary: dict[str, pd.DataFrame] = field(default_factory=dict)


@dataclass(frozen=True)
class FigureSpec:
    name: str
    paper: str
    needs: str
    caption: str
    prepare: Callable[[FigureInputs], Any]
    draw: Callable[[Any, FigureInputs, Path], None]


def _grid(n: int, width: float = 4.0, height: float = 3.2):
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig = Figure(figsize=(width * cols, height * rows))
    axes = fig.subplots(rows, cols, squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def _save(fig, path: Path) -> None:
    if fig.get_layout_engine() is None:     # a constrained figure lays itself out
        fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})


def prepare_forest(data: FigureInputs):
    if data.effects.empty:
        return None
    rows = figure_data.forest_rows(data.effects, data.protocol.analysis["alpha"])
    return rows if not rows.empty else None


def _paper_marks(ax, y, value, low, high) -> None:
    """The paper's value (diamond) or range (bar) at height(s) ``y`` on ``ax``."""
    ax.scatter(value, y, marker="D", s=28, color=PAPER_COLOR, zorder=4)
    ranged = ~(pd.isna(low) | pd.isna(high))
    ax.hlines(y[ranged], low[ranged], high[ranged], color=PAPER_COLOR, lw=4, alpha=0.35,
              zorder=2)


def draw_forest(rows: pd.DataFrame, data: FigureInputs, path: Path) -> None:
    """One panel per (claim family, unit), one line per contrast: our effect and cluster
    interval (filled: Holm p < alpha; open: not; square: descriptive), the paper's value
    (red diamond) or range (red bar) on the same axis."""
    panels = list(rows.groupby(["family", "unit"], sort=False))
    heights = [max(len(g), 1) * 0.24 + 0.7 for _, g in panels]
    fig = Figure(figsize=(9.0, sum(heights) + 0.3), layout="constrained")
    axes = fig.subplots(len(panels), 1, squeeze=False,
                        gridspec_kw={"height_ratios": heights})[:, 0]
    for ax, ((family, unit), g) in zip(axes, panels, strict=True):
        y = np.arange(len(g))[::-1].astype(float)
        confirmatory = (g["status"] == "confirmatory").to_numpy()
        ax.hlines(y, g["ci_low"], g["ci_high"], color=OURS_COLOR, lw=1.5)
        for mask, marker in ((confirmatory, "o"), (~confirmatory, "s")):
            filled = mask & g["significant"].to_numpy()
            hollow = mask & ~g["significant"].to_numpy()
            ax.scatter(g["effect"][filled], y[filled], marker=marker, color=OURS_COLOR,
                       zorder=3, s=22)
            ax.scatter(g["effect"][hollow], y[hollow], marker=marker, facecolor="white",
                       edgecolor=OURS_COLOR, zorder=3, s=22)
        _paper_marks(ax, y, g["paper_value"].to_numpy(float), g["paper_low"].to_numpy(float),
                     g["paper_high"].to_numpy(float))
        ax.axvline(0.0, color="k", lw=0.6)
        ax.set_yticks(y, g["id"], fontsize=6)
        ax.set_ylim(-0.7, len(g) - 0.3)
        ax.set_xlabel(f"effect, arm A - arm B ({unit or 'endpoint units'})", fontsize=7)
        ax.set_title(f"{family} ({unit or 'endpoint units'})", fontsize=8, loc="left")
        ax.tick_params(axis="x", labelsize=7)
    _save(fig, path)


def prepare_outcomes(data: FigureInputs):
    frame = figure_data.outcome_rates(data.effects) if not data.effects.empty else None
    return frame if frame is not None and not frame.empty else None


def draw_outcomes(frame: pd.DataFrame, data: FigureInputs, path: Path) -> None:
    """Per binary two-arm contrast: our k/n per arm with its Wilson 95 % interval, and the
    paper's k/n of the arm beside it (red diamond) where the paper states one."""
    groups = list(frame.groupby("contrast", sort=False))
    fig, axes = _grid(len(groups))
    for ax, (contrast, g) in zip(axes, groups, strict=True):
        x = np.arange(len(g), dtype=float)
        err = [g["rate"] - g["wilson_low"], g["wilson_high"] - g["rate"]]
        ax.bar(x, g["rate"], color="#9bb8d3", edgecolor="k", width=0.6, label="ours")
        ax.errorbar(x, g["rate"], yerr=err, fmt="none", ecolor="k", capsize=5)
        for xi, (k, n) in zip(x, zip(g["k"], g["n"], strict=True), strict=True):
            ax.text(xi, 1.04, f"{k}/{n}", ha="center", fontsize=8)
        stated = g["paper_n"].notna().to_numpy()
        if stated.any():
            paper = (g["paper_k"] / g["paper_n"]).to_numpy(float)
            ax.scatter(x[stated] + 0.38, paper[stated], marker="D", color=PAPER_COLOR,
                       zorder=4, label="paper")
            for xi, k, n in zip(x[stated], g["paper_k"][stated], g["paper_n"][stated],
                                strict=True):
                ax.text(xi + 0.38, 1.1, f"{int(k)}/{int(n)}", ha="center", fontsize=7,
                        color=PAPER_COLOR)
            ax.legend(fontsize=6, loc="center", framealpha=0.9)
        ax.set_xticks(list(x), g["arm"])
        ax.set_ylim(-0.06, 1.18)
        ax.set_ylabel(f"{g['endpoint'].iloc[0]} rate")
        ax.set_title(f"{contrast}\n{g['study'].iloc[0]} / {g['condition'].iloc[0]}",
                     fontsize=8)
    _save(fig, path)


def ladder_prepare(kind: str) -> Callable[[FigureInputs], Any]:
    def prepare(data: FigureInputs):
        if data.effects.empty:
            return None
        points = figure_data.ladder_points(data.effects, data.conditions, kind)
        return points if not points.empty else None

    return prepare


def ladder_draw(xlabel: str, mark_v_star: bool) -> Callable[[Any, FigureInputs, Path], None]:
    def draw(points: pd.DataFrame, data: FigureInputs, path: Path) -> None:
        alpha = data.protocol.analysis["alpha"]
        panels = list(points.groupby("endpoint", sort=False))
        fig, axes = _grid(len(panels), width=5.0)
        for ax, (endpoint, p) in zip(axes, panels, strict=True):
            factor, unit = display_scale(endpoint, bool(p["binary"].iloc[0]))
            for name, s in p.groupby("series", sort=False):
                effect = s["effect"] * factor
                err = [effect - s["ci_low"] * factor, s["ci_high"] * factor - effect]
                line = ax.errorbar(s["x"], effect, yerr=err, marker="o", capsize=4,
                                   label=name)
                open_ = s["p_holm"].fillna(1.0) >= alpha
                ax.scatter(s["x"][open_], effect[open_], facecolor="white", zorder=3,
                           edgecolor=line.lines[0].get_color())
                for x, contrast in zip(s["x"], s["id"], strict=True):
                    value, low, high = figure_data.paper_in_unit(contrast, endpoint)
                    ax.scatter([x + 0.12], [value], marker="D", color=PAPER_COLOR, zorder=4)
                    ax.vlines([x + 0.12], low, high, color=PAPER_COLOR, lw=4, alpha=0.35)
                if mark_v_star:
                    for r, a in set(zip(s["lip_radius_m"], s["angle_deg"], strict=True)):
                        g = data.protocol.endpoints["g_mps2"]
                        ax.axvline(figure_data.v_star(r, a, g), ls="--", color="grey")
            ax.axhline(0.0, color="k", lw=0.5)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(f"effect A-B, {endpoint} ({unit or 'endpoint units'})", fontsize=8)
            ax.legend(fontsize=6)
        _save(fig, path)

    return draw


def prepare_strokes(data: FigureInputs):
    """The first lifted-off pair of the first jump study with a ground preset arm."""
    params = EndpointParams.from_mapping(tables.endpoint_params(data.protocol))
    for study in data.studies.values():
        actions = {data.protocol.controllers[a.controller].action for a in study.spec.arms}
        if inputs.is_static_study(data.protocol, study.spec) or actions == {"neutral"}:
            continue
        pair = figure_data.first_lifted_pair(study.runs)
        if pair.empty:
            continue
        first = pair.iloc[0]
        traces = inputs.traces(data.protocol, study.id, first["condition"],
                               int(first["session"]), list(pair["run_id"]))
        runs = []
        for r in pair.to_dict("records"):
            trace = traces[r["run_id"]]
            liftoff = find_events(trace, r["face_start_x_m"], params).liftoff
            runs.append({"run_id": r["run_id"], "arm": r["arm"], "trace": trace,
                         "t_liftoff": float(trace["t_s"].iloc[liftoff]),
                         "window": figure_data.axle_leave_times(trace, liftoff),
                         "liftoff_window_s": r["liftoff_window_s"]})
        return runs
    return None


def draw_strokes(runs: list[dict], data: FigureInputs, path: Path) -> None:
    fig = Figure(figsize=(5.0 * len(runs), 6.0))
    axes = fig.subplots(2, len(runs), squeeze=False, sharex=True, sharey="row")
    for j, run in enumerate(runs):
        trace, t0 = run["trace"], run["t_liftoff"]
        t = trace["t_s"] - t0
        keep = (t >= TRACE_SPAN_S[0]) & (t <= TRACE_SPAN_S[1])
        for i, prefix in enumerate(("stroke_m", "element_u")):
            ax = axes[i][j]
            for c in CORNERS:
                ax.plot(t[keep], trace[f"{prefix}_{c}"][keep], label=c)
            ax.axvspan(run["window"]["front"] - t0, run["window"]["rear"] - t0,
                       color="orange", alpha=0.3, label="lift-off window")
            ax.axvline(0.0, color="k", lw=0.5)
            ax.set_ylabel(prefix)
            ax.legend(fontsize=6)
        axes[0][j].set_title(f"{run['run_id']}\nlift-off window "
                             f"{run['liftoff_window_s']:.2f} s", fontsize=8)
        axes[1][j].set_xlabel("t - t_liftoff (s)")
    _save(fig, path)


def prepare_boundary(data: FigureInputs):
    """The grid-scan tables of the profile's boundary studies (None if it has none; a
    speed-ladder stage 1 is drawn by the speed-ladder figure)."""
    return {s: t for s, t in data.boundary.items() if "rate_a" in t.columns} or None


def draw_boundary(scans: dict[str, pd.DataFrame], data: FigureInputs, path: Path) -> None:
    """Per boundary study and arm: success rate over angle x speed, chosen point boxed."""
    fig = Figure(figsize=(4.6 * 2, 3.6 * len(scans)))
    axes = fig.subplots(len(scans), 2, squeeze=False)
    for row, (study_id, table) in zip(axes, scans.items(), strict=True):
        angles = sorted(table["angle_deg"].unique())
        speeds = sorted(table["speed_mps"].unique())
        chosen = table[table["chosen"]]
        for ax, suffix, arm in zip(row, ("a", "b"), table.attrs["arms"], strict=True):
            grid = table.pivot(index="angle_deg", columns="speed_mps", values=f"rate_{suffix}")
            grid = grid.reindex(index=angles, columns=speeds)
            image = ax.imshow(grid.to_numpy(dtype=float), origin="lower", vmin=0.0, vmax=1.0,
                              cmap="viridis", aspect="auto")
            for _, r in table.iterrows():
                i, j = angles.index(r["angle_deg"]), speeds.index(r["speed_mps"])
                ax.text(j, i, f"{r[f'k_{suffix}']}/{r[f'n_{suffix}']}", ha="center",
                        va="center", color="w" if r[f"rate_{suffix}"] < 0.6 else "k")
            for _, r in chosen.iterrows():
                i, j = angles.index(r["angle_deg"]), speeds.index(r["speed_mps"])
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, ec="red", lw=2.5))
            ax.set_xticks(range(len(speeds)), [f"{v:g}" for v in speeds])
            ax.set_yticks(range(len(angles)), [f"{a:g}" for a in angles])
            ax.set_xlabel("entry speed (m/s)")
            ax.set_ylabel("ramp angle (deg)")
            ax.set_title(f"{study_id}: arm {arm}\n{table.attrs['endpoint']} rate"
                         + ("" if len(chosen) else " (no boundary found)"), fontsize=8)
            fig.colorbar(image, ax=ax, fraction=0.046)
    _save(fig, path)


FOREST = FigureSpec(
    "forest", "Figs. 3-6 and Sec. V", "a confirmatory or descriptive contrast with an effect",
    "Every confirmatory (circles) and descriptive (squares) effect, arm A - arm B, with its "
    "two-level cluster-bootstrap 95 % interval, one panel per claim family and unit; angles "
    "in degrees, binary endpoints as differences of proportions; filled: Holm p < alpha. "
    "Red: the paper's stated value (diamond) or range (bar) of the same contrast, where it "
    "states one.", prepare_forest, draw_forest)
"""The report's figure at a glance (drawn at the top, not in the figures section)."""

FIGURES = (
    FOREST,
    FigureSpec("outcome_rates", "Fig. 5",
               "a two-arm contrast on a binary endpoint (first-contact or post-touchdown "
               "success)",
               "Success rate k/n per arm of every binary two-arm contrast, with Wilson 95 % "
               "intervals (effects rows); red diamonds: the paper's k/n of the arm where it "
               "states one.", prepare_outcomes, draw_outcomes),
    FigureSpec("speed_ladder", "Fig. 4",
               "one contrast at >= 2 entry speeds on the same tabletop ramp",
               "Session-equal effect (arm A - arm B) per entry speed with the cluster-"
               "bootstrap 95 % interval; open markers: Holm p >= alpha; red: the paper's value "
               "(diamond) or range (bar).",
               ladder_prepare("speed"), ladder_draw("entry speed (m/s)", False)),
    FigureSpec("cross_geometry", "Fig. 3",
               "one contrast at >= 2 tabletop ramp angles at the same entry speed",
               "Session-equal effect (arm A - arm B) per ramp angle with the cluster-"
               "bootstrap 95 % interval; open markers: Holm p >= alpha; red: the paper's value "
               "(diamond) or range (bar).",
               ladder_prepare("geometry"), ladder_draw("ramp angle (deg)", False)),
    FigureSpec("mechanism_ladder", "Fig. 6(a)",
               "one contrast at >= 2 entry speeds on the same convex-lip kicker",
               "Session-equal effect (arm A - arm B) per entry speed on a kicker with the "
               "cluster-bootstrap 95 % interval; dashed: v* = sqrt(g R cos alpha); open "
               "markers: Holm p >= alpha; red: the paper's value (diamond) or range (bar).",
               ladder_prepare("mechanism"), ladder_draw("entry speed (m/s)", True)),
    FigureSpec("stroke_traces", "Fig. 6(b)",
               "a jump study with a ground-preset arm and a pair in which every run lifted "
               "off (trace Parquet)",
               "Corner strokes stroke_m_<c> and element states element_u_<c> around liftoff "
               "for the first lifted-off pair; shaded: front-to-rear axle lift-off window.",
               prepare_strokes, draw_strokes),
    FigureSpec("boundary_scan", "Sec. V (boundary location)",
               "a boundary-location scan study (boundary.parquet)",
               "Stage-1 boundary scan: success rate k/n of each arm over ramp angle x entry "
               "speed; red box: the point the preregistered selection rule chose (none "
               "if no boundary was found in the scanned envelope).",
               prepare_boundary, draw_boundary),
)
"""Every figure of the report, the forest plot first."""
SECTION_FIGURES = tuple(f for f in FIGURES if f is not FOREST)
"""The figures of the report's figures section (all but the forest plot)."""
