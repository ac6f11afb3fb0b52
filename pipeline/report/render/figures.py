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

import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from analysis.endpoints import EndpointParams, find_events
from pipeline import tables
from pipeline.report import inputs
from pipeline.report.render import figure_data

CORNERS = ("fl", "fr", "rl", "rr")
TRACE_SPAN_S = (-1.0, 0.5)          # stroke-trace time axis around liftoff (s)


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
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})


def prepare_outcomes(data: FigureInputs):
    frame = figure_data.outcome_rates(data.effects) if not data.effects.empty else None
    return frame if frame is not None and not frame.empty else None


def draw_outcomes(frame: pd.DataFrame, data: FigureInputs, path: Path) -> None:
    groups = list(frame.groupby("contrast", sort=False))
    fig, axes = _grid(len(groups))
    for ax, (contrast, g) in zip(axes, groups, strict=True):
        x = range(len(g))
        err = [g["rate"] - g["wilson_low"], g["wilson_high"] - g["rate"]]
        ax.bar(x, g["rate"], color="#9bb8d3", edgecolor="k")
        ax.errorbar(x, g["rate"], yerr=err, fmt="none", ecolor="k", capsize=5)
        for xi, (k, n) in zip(x, zip(g["k"], g["n"], strict=True), strict=True):
            ax.text(xi, 1.04, f"{k}/{n}", ha="center")
        ax.set_xticks(list(x), g["arm"])
        ax.set_ylim(0, 1.15)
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
            for name, s in p.groupby("series", sort=False):
                err = [s["effect"] - s["ci_low"], s["ci_high"] - s["effect"]]
                line = ax.errorbar(s["x"], s["effect"], yerr=err, marker="o", capsize=4,
                                   label=name)
                open_ = s["p_holm"].fillna(1.0) >= alpha
                ax.scatter(s["x"][open_], s["effect"][open_], facecolor="white", zorder=3,
                           edgecolor=line.lines[0].get_color())
                if mark_v_star:
                    for r, a in set(zip(s["lip_radius_m"], s["angle_deg"], strict=True)):
                        g = data.protocol.endpoints["g_mps2"]
                        ax.axvline(figure_data.v_star(r, a, g), ls="--", color="grey")
            ax.axhline(0.0, color="k", lw=0.5)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(f"effect A-B, {endpoint}")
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


FIGURES = (
    FigureSpec("outcome_rates", "Fig. 5",
               "a two-arm contrast on a binary endpoint (first-contact or post-touchdown "
               "success)",
               "Success rate k/n per arm of every binary two-arm contrast, with Wilson 95 % "
               "intervals (effects rows).", prepare_outcomes, draw_outcomes),
    FigureSpec("speed_ladder", "Fig. 4",
               "one contrast at >= 2 entry speeds on the same tabletop ramp",
               "Session-equal effect (arm A - arm B) per entry speed with the cluster-"
               "bootstrap 95 % interval; open markers: Holm p >= alpha.",
               ladder_prepare("speed"), ladder_draw("entry speed (m/s)", False)),
    FigureSpec("cross_geometry", "Fig. 3",
               "one contrast at >= 2 tabletop ramp angles at the same entry speed",
               "Session-equal effect (arm A - arm B) per ramp angle with the cluster-"
               "bootstrap 95 % interval; open markers: Holm p >= alpha.",
               ladder_prepare("geometry"), ladder_draw("ramp angle (deg)", False)),
    FigureSpec("mechanism_ladder", "Fig. 6(a)",
               "one contrast at >= 2 entry speeds on the same convex-lip kicker",
               "Session-equal effect (arm A - arm B) per entry speed on a kicker with the "
               "cluster-bootstrap 95 % interval; dashed: v* = sqrt(g R cos alpha); open "
               "markers: Holm p >= alpha.",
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
