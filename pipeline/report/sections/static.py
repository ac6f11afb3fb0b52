"""Static-authority summary (paper Sec. V-B and Table I, "static authority").

The run table has no settled ride-height or static-pitch endpoint (its endpoints are the
jump endpoints), so the report computes them here from the settle traces of a
flat-ground, zero-speed study: per run, the settled state
(``analysis.endpoints.settled_state``) is the mean of the COM height ``z_m`` and of
``pitch_rad`` over the last ``SETTLE_WINDOW_S`` of the trace; per pair,
each arm's change is its settled state minus the reference arm's (the neutral
controller) in the same (condition, session, pair); per arm, the mean, min and max of
those paired changes. Ride height is the chassis COM height, so a change in it is the
ride-height change of a rigid body on flat ground (pitch changes it only to second order).
"""

import math

import pandas as pd

from analysis.endpoints import SETTLE_WINDOW_S

PAIR = ["condition", "session", "pair"]
SOURCE = (f"the run table has no settled ride-height or static-pitch endpoint, so the "
          f"report computes them from the study's settle traces (trace Parquet) in "
          f"`pipeline/report/sections/static.py`: per run the mean of `z_m` (COM height) and "
          f"`pitch_rad` over the last {SETTLE_WINDOW_S} s, per pair each arm minus the "
          f"neutral arm, per arm the mean, min and max over pairs.")


def static_summary(runs: pd.DataFrame, settled: pd.DataFrame, reference_arm: str,
                   controllers: dict[str, str]) -> pd.DataFrame:
    """Per arm: pairs, settled height, paired ride-height change (cm) and pitch change
    (deg) versus ``reference_arm`` (mean, min, max).

    ``settled`` has ``run_id``, ``z_m``, ``pitch_rad`` per run; ``runs`` is the study's run
    table; ``controllers`` maps arm id to controller name.
    """
    frame = runs[["run_id", *PAIR, "arm"]].merge(settled, on="run_id", how="left")
    ref = frame[frame["arm"] == reference_arm].set_index(PAIR)[["z_m", "pitch_rad"]]
    rows = []
    for arm, group in frame.groupby("arm", sort=False):
        own = group.set_index(PAIR)[["z_m", "pitch_rad"]]
        diff = (own - ref.reindex(own.index)).dropna()
        dz_cm, dpitch_deg = diff["z_m"] * 100.0, diff["pitch_rad"] * 180.0 / math.pi
        rows.append({"arm": arm, "controller": controllers[arm], "pairs": len(diff),
                     "settled_z_m": float(own["z_m"].mean()),
                     "ride_height_change_cm": float(dz_cm.mean()),
                     "ride_height_change_min_cm": float(dz_cm.min()),
                     "ride_height_change_max_cm": float(dz_cm.max()),
                     "pitch_change_deg": float(dpitch_deg.mean()),
                     "pitch_change_min_deg": float(dpitch_deg.min()),
                     "pitch_change_max_deg": float(dpitch_deg.max())})
    order = {arm: i for i, arm in enumerate(controllers)}
    return pd.DataFrame(rows).sort_values("arm", key=lambda s: s.map(order)).reset_index(
        drop=True)
