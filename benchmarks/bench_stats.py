"""Statistics benchmarks (a script that prints timings, not a timed test).

- two-level cluster bootstrap, 10 000 resamples, 8 sessions × 3 pairs;
- exact sign-flip test at S = 16 (2^16 sign vectors), two-sided and one-sided;
- exact sign flip at S = 30 (meet in the middle, 2^30 sign vectors) for scale;
- a confirmatory contrast row end to end (contrast_table, 10 000 resamples).

Target: each of the first two under 0.2 s. Run: .venv/bin/python benchmarks/bench_stats.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from analysis.contrasts import contrast_table
from analysis.stats import cluster_bootstrap_ci, sign_flip_test

TARGET_S = 0.2


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), float(np.median(times)), out


def main() -> int:
    rng = np.random.default_rng(0)
    session = np.repeat(np.arange(8), 3)
    a = (rng.random(24) < 0.8).astype(float)
    b = (rng.random(24) < 0.2).astype(float)
    d16 = rng.normal(0.3, 1.0, 16)
    d30 = rng.normal(0.3, 1.0, 30)

    runs = pd.DataFrame({
        "condition": "c", "session": np.repeat(session, 2), "pair": np.tile(np.repeat(
            np.arange(3), 2), 8), "arm": np.tile(["a", "b"], 24),
        "y": np.ravel(np.column_stack([a, b])).astype(bool),
        "entry_speed_mps": 13.0, "timebase_ok": True, "complete": True,
        "window_complete": True, "wheel_over_221_2": False,
    })
    spec = [{"id": "x", "family": "f", "status": "confirmatory", "condition": "c",
             "arm_a": "a", "arm_b": "b", "endpoint": "y", "alternative": "greater",
             "gates": {"speed_match_tol_mps": 0.1, "timebase": True, "loso": True,
                       "hard_limit_221_2": True, "complete_window": True}}]

    cases = [
        ("cluster bootstrap 10k, 8x3 pairs", lambda: cluster_bootstrap_ci(a, b, session),
         True),
        ("sign flip exact S=16 two-sided", lambda: sign_flip_test(d16), True),
        ("sign flip exact S=16 greater", lambda: sign_flip_test(d16, "greater"), True),
        ("sign flip exact S=30 two-sided", lambda: sign_flip_test(d30), False),
        ("contrast_table row, 10k resamples", lambda: contrast_table(runs, spec), False),
    ]
    ok = True
    print(f"{'case':40s} {'best [s]':>10s} {'median [s]':>11s}  result")
    for name, fn, gated in cases:
        best, med, out = best_of(fn)
        shown = out if not isinstance(out, pd.DataFrame) else f"p={out['p_raw'].iat[0]:.4g}"
        flag = ""
        if gated:
            flag = "  OK" if best < TARGET_S else f"  SLOW (> {TARGET_S} s)"
            ok &= best < TARGET_S
        print(f"{name:40s} {best:10.4f} {med:11.4f}  {shown}{flag}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
