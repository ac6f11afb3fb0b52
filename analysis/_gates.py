"""Spec fields shared by every contrast kind, and the integrity gates of a contrast row
(speed match, time base, LOSO, complete window, hard limits; docs/statistics.md, contrast
gates). A gate applies only when the spec asks for it; a gate the spec does not apply is
None (NA in the table); a NaN statistic fails a gate.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import pandas as pd

from ._checks import ALTERNATIVES
from ._pairing import bool_column

STATUSES = ("confirmatory", "descriptive")
HARD_LIMIT_GATES = {
    "hard_limit_125_7": "wheel_over_125_7",
    "hard_limit_200": "wheel_over_200",
    "hard_limit_221_2": "wheel_over_221_2",
}
BOOL_GATES = ("timebase", "loso", "complete_window", *HARD_LIMIT_GATES)
GATE_KEYS = ("speed_match_tol_mps", *BOOL_GATES)
GATE_COLUMNS = tuple(f"gate_{g}" for g in ("speed_match", "timebase", "loso",
                                            "complete_window", *HARD_LIMIT_GATES))
COUNT_COLUMNS = tuple(f"n_{col[len('wheel_'):]}" for col in HARD_LIMIT_GATES.values())
OPTIONAL_TEXT = ("description", "note", "label")


def check_spec_fields(m, required: tuple[str, ...], allowed: tuple[str, ...] = (),
                      hint: str = "") -> str:
    """The id of contrast spec ``m`` after checking that it is a mapping with every
    ``required`` field and none beyond ``required``, ``allowed``, ``gates`` and
    :data:`OPTIONAL_TEXT`; a ValueError names the missing or unknown fields (``hint``, if
    given, says what the kind takes instead)."""
    if not isinstance(m, Mapping):
        raise ValueError(f"contrast spec must be a mapping, got {type(m).__name__}")
    cid = m.get("id", "<no id>")
    missing = [k for k in required if k not in m]
    if missing:
        raise ValueError(f"contrast {cid}: missing field(s) {missing}")
    unknown = sorted(set(m) - {*required, *allowed, "gates", *OPTIONAL_TEXT})
    if unknown:
        raise ValueError(f"contrast {cid}: unknown field(s) {unknown}"
                         + (f" ({hint})" if hint else ""))
    return cid


def check_status_alternative(m: Mapping, cid: str) -> None:
    """``status`` is one of :data:`STATUSES`, ``alternative`` one of ``ALTERNATIVES``."""
    if m["status"] not in STATUSES:
        raise ValueError(f"contrast {cid}: status must be one of {STATUSES}, "
                         f"got {m['status']!r}")
    if m["alternative"] not in ALTERNATIVES:
        raise ValueError(f"contrast {cid}: alternative must be one of {ALTERNATIVES}, "
                         f"got {m['alternative']!r}")


def parse_gates(cid: str, gates: Mapping | None) -> dict:
    """The ``gates`` of a spec: known keys only, a non-negative tolerance (or None) for
    ``speed_match_tol_mps``, booleans for the others; a ValueError names the gate."""
    gates = dict(gates or {})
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
    return gates


def integrity_counts(allruns: pd.DataFrame, gates: Mapping, cid: str) -> dict:
    """Counts over the runs of the analysis set: ``n_incomplete_window`` (not ``complete``
    or not ``window_complete``) and ``n_over_*`` per hard-limit flag (NA when the column
    is absent and no gate needs it)."""
    row = {"n_incomplete_window": int((~(bool_column(allruns, "complete", cid)
                                         & bool_column(allruns, "window_complete", cid))).sum())}
    for (gate, col), count in zip(HARD_LIMIT_GATES.items(), COUNT_COLUMNS, strict=True):
        if col in allruns.columns:
            row[count] = int(bool_column(allruns, col, cid).sum())
        elif gates.get(gate):
            raise ValueError(f"contrast {cid}: gate {gate} needs run-table column {col!r}")
        else:
            row[count] = pd.NA
    return row


def check_speed_column(allruns: pd.DataFrame, gates: Mapping, cid: str) -> bool:
    """Whether the run table has ``entry_speed_mps``; refuse a speed-match gate without."""
    if "entry_speed_mps" in allruns.columns:
        return True
    if gates.get("speed_match_tol_mps") is not None:
        raise ValueError(f"contrast {cid}: speed-match gate needs column 'entry_speed_mps'")
    return False


def gate_results(gates: Mapping, row: Mapping) -> dict:
    """``gate_*`` (None where not applied) and ``gates_pass`` from a row's
    ``speed_diff_mps``, ``n_timebase_excluded_runs``, ``loso``, ``n_incomplete_window``
    and ``n_over_*``."""
    tol = gates.get("speed_match_tol_mps")
    out = {
        "gate_speed_match": (None if tol is None else bool(abs(row["speed_diff_mps"]) <= tol)),
        "gate_timebase": (row["n_timebase_excluded_runs"] == 0) if gates.get("timebase")
        else None,
        "gate_loso": bool(row["loso"]) if gates.get("loso") else None,
        "gate_complete_window": (row["n_incomplete_window"] == 0
                                 if gates.get("complete_window") else None),
    }
    for gate, count in zip(HARD_LIMIT_GATES, COUNT_COLUMNS, strict=True):
        out[f"gate_{gate}"] = (row[count] == 0) if gates.get(gate) else None
    out["gates_pass"] = bool(all(v for v in out.values() if v is not None))
    return out


def nan_speed() -> dict:
    """Speed-match columns of a row without entry speeds."""
    return {"speed_diff_mps": math.nan, "speed_diff_max_abs_mps": math.nan}
