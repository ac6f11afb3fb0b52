"""Selector decisions of a DART-S study (decisions.parquet; docs/selector.md, selector and
run loop).

A selector study's decisions.parquet has one row per selector request (``run_id``, the
decision record, the ``realized_*`` audit of the measured takeoff state). Per selector
study the report prints:

- :func:`branch_counts`: per condition and selector arm, the requests, the presets
  deployed, the fallbacks to DART and their reason codes, and the realized audit outcomes;
- :func:`wheel_spin_audit`: the paper's wheel-spin audit (Sec. V "Ablations, robustness,
  and scope"; Table I): the nominal mean-wheel approximation versus the realized
  per-wheel takeoff spins, median 15.85 and max 152.28 rad/s;
- :func:`calibration_hashes`: the content hashes of the calibration tables the study's
  specs embedded, as the provenance of its run table and decisions table records them.
"""

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from pipeline.report.render.document import Heading, Text
from sim.control.selector import WHEELS

#: decision-record columns every summary row reads (docs/selector.md, selector)
RECORD = ("run_id", "variant", "branch", "action", "reason")
#: realized audit outcomes (``selector.audit_columns("realized")``): the measured takeoff
#: state in the interval set F_int, exact-pair certified, zero-width LP feasible
REALIZED_OUTCOMES = ("realized_interval_feasible", "realized_exact_certified",
                     "realized_exact_lp_feasible")
#: per request and wheel: the nominal takeoff spin of the chosen action (the predicted
#: wheel plus the CalMap mean-wheel shift) and the measured one
NOMINAL_WHEEL, REALIZED_WHEEL = "chosen_wheel_speed_radps_{}", "realized_wheel_speed_radps_{}"
WHEEL_COLUMNS = tuple(t.format(w) for t in (NOMINAL_WHEEL, REALIZED_WHEEL) for w in WHEELS)
PAPER_WHEEL_SPIN = ("paper (Sec. V, Table I): median absolute error 15.85 rad/s, "
                    "maximum 152.28 rad/s")


def tally(values: pd.Series) -> str:
    """``value: count`` of each distinct value, most frequent first ("-" if none)."""
    counts = values.value_counts(sort=False)
    items = sorted(counts.items(), key=lambda kv: (-kv[1], str(kv[0])))
    return ", ".join(f"{v}: {n}" for v, n in items) or "-"


def branch_counts(runs: pd.DataFrame, decisions: pd.DataFrame) -> pd.DataFrame:
    """Per (condition, selector arm) of a study: selector runs, requests, and their branches.

    ``runs`` is the study's run table (``run_id, condition, arm, controller_action``),
    ``decisions`` its decisions.parquet. Columns: ``runs`` (runs of the arm, controller
    action ``selector``), ``requests`` (decision rows; a run the speed gate refused before
    the selector was asked has none), ``preset`` and ``preset_actions`` (branch ``preset``:
    the preset deployed), ``fallback`` and ``fallback_reasons`` (branch ``fallback``, i.e.
    neutral ground action + DART, with the selector's reason codes), ``forced``; then, of
    the realized audit columns the table has, ``realized_audited`` (requests with a realized
    audit: liftoff and a baseline prediction) and per outcome the requests where it is true.
    """
    frame = decisions.reindex(columns=list(dict.fromkeys([*RECORD, *decisions.columns])))
    realized = [c for c in REALIZED_OUTCOMES if c in decisions.columns]
    selector = runs[runs["controller_action"] == "selector"]
    rows = []
    for (condition, arm), group in selector.groupby(["condition", "arm"], sort=False):
        req = frame[frame["run_id"].isin(group["run_id"])]
        preset, fallback = req[req["branch"] == "preset"], req[req["branch"] == "fallback"]
        row = {"condition": condition, "arm": arm, "variant": tally(req["variant"]),
               "runs": len(group), "requests": len(req), "preset": len(preset),
               "preset_actions": tally(preset["action"]), "fallback": len(fallback),
               "fallback_reasons": tally(fallback["reason"]),
               "forced": int((req["branch"] == "forced").sum())}
        if realized:
            row["realized_audited"] = int(req[realized[0]].notna().sum())
        row.update({c: int(req[c].eq(True).sum()) for c in realized})
        rows.append(row)
    return pd.DataFrame(rows)


@dataclass(frozen=True)
class WheelSpinAudit:
    """The wheel-spin audit of one study: ``missing`` names the decisions.parquet columns
    it needs and lacks (then nothing is computed); else ``requests`` with every nominal and
    realized wheel finite, ``values`` = 4 per such request, and the median and maximum of
    the absolute per-wheel errors (rad/s)."""

    missing: tuple[str, ...]
    requests: int = 0
    values: int = 0
    median_radps: float = math.nan
    max_radps: float = math.nan


def wheel_spin_audit(decisions: pd.DataFrame) -> WheelSpinAudit:
    """Median and maximum over requests and wheels i of |Ω̂ᶜᵢ,₀ − Ωᵢ,₀| (rad/s).

    Ω̂ᶜᵢ,₀ is the nominal mean-wheel approximation of the chosen action c: the predicted
    natural spin of wheel i plus the calibrated mean-wheel shift ΔΩ̄ᶜ (paper Sec. III-A,
    "we apply the calibrated mean-wheel shift to each predicted wheel"; the ``chosen_``
    nominal audit); Ωᵢ,₀ is the measured takeoff spin of wheel i (the realized audit, paper
    Sec. III-B). This is the paper's "nominal mean-wheel approximation versus realized
    per-wheel" comparison, median absolute error 15.85 and maximum 152.28 rad/s (Sec. V,
    Table I "wheel-spin audit"). Columns ``chosen_wheel_speed_radps_<c>`` and
    ``realized_wheel_speed_radps_<c>`` (``WHEEL_COLUMNS``).
    """
    missing = tuple(c for c in WHEEL_COLUMNS if c not in decisions.columns)
    if missing:
        return WheelSpinAudit(missing)
    nominal = decisions[[NOMINAL_WHEEL.format(w) for w in WHEELS]].to_numpy(dtype=float)
    realized = decisions[[REALIZED_WHEEL.format(w) for w in WHEELS]].to_numpy(dtype=float)
    complete = np.isfinite(nominal).all(axis=1) & np.isfinite(realized).all(axis=1)
    error = np.abs(nominal[complete] - realized[complete])
    if not error.size:
        return WheelSpinAudit(())
    return WheelSpinAudit((), int(complete.sum()), int(error.size), float(np.median(error)),
                          float(error.max()))


def wheel_spin_text(audit: WheelSpinAudit) -> str:
    """The report paragraph of a wheel-spin audit, with the paper's numbers."""
    head = ("Wheel-spin audit (nominal mean-wheel approximation of the chosen action versus "
            "the realized per-wheel takeoff spins, |predicted wheel + mean-wheel shift - "
            "measured wheel|, `pipeline/report/sections/decisions.py`)")
    if audit.missing:
        return (f"{head}: not computed. decisions.parquet lacks {len(audit.missing)} of "
                f"the per-wheel columns `{NOMINAL_WHEEL.format('<c>')}` and "
                f"`{REALIZED_WHEEL.format('<c>')}` (c = {', '.join(WHEELS)}): "
                + ", ".join(f"`{c}`" for c in audit.missing)
                + " (decisions recorded before the selector's audit record had per-wheel "
                  f"spins); {PAPER_WHEEL_SPIN}.")
    if not audit.values:
        return (f"{head}: no request has every nominal and realized wheel (no liftoff, or "
                f"a forced preset outside CalMap support); {PAPER_WHEEL_SPIN}.")
    return (f"{head}: over {audit.requests} request(s) x 4 wheels, median "
            f"{audit.median_radps:.4g} rad/s, maximum {audit.max_radps:.4g} rad/s; "
            f"{PAPER_WHEEL_SPIN}.")


def calibration_hashes(provenances: Mapping[str, Mapping]) -> pd.DataFrame:
    """One row per (calibration study, table, sha256) recorded in the ``calibration``
    provenance entry of the given files (path -> provenance), with the files that record
    it: the tables' content hashes (``pipeline.calibration.digest``) that the study's
    session specs embedded (``pipeline.embedding``). A table with two rows means two files
    were made from different tables."""
    rows = [{"calibration_study": p["calibration"]["study"], "table": table,
             "sha256": digest, "file": path}
            for path, p in provenances.items() if "calibration" in p
            for table, digest in p["calibration"]["sha256"].items()]
    frame = pd.DataFrame(rows, columns=["calibration_study", "table", "sha256", "file"])
    return (frame.groupby(["calibration_study", "table", "sha256"], sort=False)["file"]
            .agg(", ".join).rename("files").reset_index())


BRANCH_SOURCE = (
    "Per condition and selector arm: runs of the arm, selector requests (decisions.parquet "
    "rows), requests that deployed a preset (which one), that fell back to DART (neutral "
    "ground action + DART airborne) with the selector's reason codes (docs/selector.md "
    "§4), and forced ones; of the requests with a realized audit (measured takeoff state "
    "after liftoff), those in the interval set F_int (`realized_interval_feasible`), "
    "exact-pair certified and zero-width-LP feasible (`pipeline/report/sections/decisions.py`).")
HASH_SOURCE = (
    "Calibration tables the study's session specs embedded: content hash (SHA-256 of the "
    "canonical JSON of the rows, `pipeline.calibration.digest`) per table, and the files "
    "whose Parquet provenance records it.")


def section(selector: Mapping, runs: Mapping[str, pd.DataFrame], table) -> list:
    """Report blocks of the selector-decisions section: per selector study (``selector``
    maps study id to ``inputs.SelectorDecisions``, ``runs`` to its run table) the branch
    table, the wheel-spin audit and the calibration hashes; ``table(frame, name,
    caption)`` writes one table. Empty when the profile has no selector study."""
    if not selector:
        return []
    blocks: list = [Heading(2, "Selector decisions")]
    for study_id, data in selector.items():
        blocks += [Text(f"Study `{study_id}` ({len(data.frame)} selector request(s)). "
                        f"{BRANCH_SOURCE}"),
                   table(branch_counts(runs[study_id], data.frame), f"selector_{study_id}",
                         f"Selector branches and reasons per condition and arm, {study_id}"),
                   Text(wheel_spin_text(wheel_spin_audit(data.frame))),
                   Text(HASH_SOURCE),
                   table(calibration_hashes(data.provenance),
                         f"selector_calibration_{study_id}",
                         f"Calibration tables embedded by {study_id}")]
    return blocks
