"""Integrity sections: run counts and exclusions per arm, deviations (docs/statistics.md,
gates; docs/protocol.md, freezing).

Incomplete runs (crash, NaN, timeout) are kept and count as endpoint failures; records
failing the ballistic time-base check (run table ``timebase_ok`` false) are excluded
from every contrast (paper Sec. IV). Deviations are the re-freezes of the profile after
its preregistration (``pipeline.protocol.freeze.deviations``), read from a lock whose
history ``freeze.read_lock`` has checked as an intact chain (docs/protocol.md, freezing).
"""

import pandas as pd

from pipeline.protocol import freeze


def run_summary(study_id: str, runs: pd.DataFrame) -> pd.DataFrame:
    """Runs per condition and arm: total, incomplete, time-base excluded."""
    grouped = runs.groupby(["condition", "arm"], sort=True)
    frame = pd.DataFrame({
        "runs": grouped.size(),
        "incomplete": grouped["complete"].apply(lambda s: int((~s.astype(bool)).sum())),
        "timebase_excluded": grouped["timebase_ok"].apply(
            lambda s: int((~s.fillna(False).astype(bool)).sum())),
    }).reset_index()
    return frame.assign(study=study_id)[["study", "condition", "arm", "runs", "incomplete",
                                         "timebase_excluded"]]


DEVIATION_COLUMNS = ["sequence", "frozen_at_utc", "previous_sha256", "protocol_sha256",
                     "changed", "reason"]


def deviation_rows(protocol) -> pd.DataFrame:
    """Every re-freeze of the profile: sequence, time, hashes, changed files, reason (no
    rows, with these columns, if the profile was frozen once)."""
    return pd.DataFrame([
        {"sequence": d["sequence"], "frozen_at_utc": d["frozen_at_utc"],
         "previous_sha256": d["previous_sha256"], "protocol_sha256": d["protocol_sha256"],
         "changed": freeze.describe_changes(d["changed"]), "reason": d["reason"]}
        for d in freeze.deviations(protocol.root, protocol.profile)],
        columns=DEVIATION_COLUMNS)
