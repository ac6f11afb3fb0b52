"""Generate the reference values in ``reference_values.json`` (statsmodels style: the
script that made the numbers is committed beside them).

Every number is produced by an implementation independent of ``analysis``:

- CFC: ``scipy.signal.lfilter`` with the SAE J211-1 coefficients rebuilt here and each
  pass started at ``lfilter_zi · first sample`` (the convention of analysis/cfc.py);
- sign flip: ``scipy.stats.permutation_test(..., permutation_type="samples",
  n_resamples=np.inf)`` with the statistic Σ x on the single sample;
- Holm: ``statsmodels.stats.multitest.multipletests(method="holm")``;
- Wilson: ``statsmodels.stats.proportion.proportion_confint(method="wilson")``;
- Wilcoxon: ``scipy.stats.wilcoxon(method="exact")`` (no ties); sign test:
  ``scipy.stats.binomtest``;
- condition-weighted contrasts (analysis.across): per-condition session means and the
  session-tuple values D_j = Σ_c w_c d̄_{c,j} by explicit loops here, the estimate
  Σ_c w_c mean_j d̄_{c,j}, and ``scipy.stats.wilcoxon(D, method="exact")``.

Run from the repository root:  .venv/bin/python tests/analysis/reference/make_reference.py
"""

from __future__ import annotations

import json
import platform
from pathlib import Path

import numpy as np
import scipy
import statsmodels
from scipy import signal, stats
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.proportion import proportion_confint

OUT = Path(__file__).with_name("reference_values.json")


def cfc_reference(x, fs, cfc):
    wd = 2 * np.pi * cfc * 2.0775
    wa = np.tan(wd / fs / 2)
    den = 1 + np.sqrt(2) * wa + wa ** 2
    a0 = wa ** 2 / den
    b = np.array([a0, 2 * a0, a0])
    a = np.array([1.0, 2 * (wa ** 2 - 1) / den, -(-1 + np.sqrt(2) * wa - wa ** 2) / den])
    zi = signal.lfilter_zi(b, a)
    y, _ = signal.lfilter(b, a, x, zi=zi * x[0])
    r = y[::-1]
    z, _ = signal.lfilter(b, a, r, zi=zi * r[0])
    return z[::-1], {"a0": a0, "a1": 2 * a0, "a2": a0, "b1": -a[1], "b2": -a[2]}


def main():
    rng = np.random.default_rng(20261213)
    ref = {"generator": "tests/analysis/reference/make_reference.py",
           "versions": {"numpy": np.__version__, "scipy": scipy.__version__,
                        "statsmodels": statsmodels.__version__,
                        "python": platform.python_version()}}

    n = 256
    inputs = {
        "impulse": np.eye(1, n, 128).ravel(),
        "step": (np.arange(n) >= 64).astype(float),
        "landing": np.concatenate([np.full(100, -1.0), [35.0, 12.0, 3.0],
                                   np.zeros(n - 103)]),
        "noise": rng.normal(size=n),
    }
    cfc = []
    for fs, c in ((100.0, 10), (1000.0, 60)):
        for name, x in inputs.items():
            y, coef = cfc_reference(x, fs, c)
            cfc.append({"fs": fs, "cfc": c, "name": name, "x": x.tolist(), "y": y.tolist(),
                        "coefficients": coef})
    ref["cfc"] = cfc

    flips = []
    for s in (2, 4, 6, 8, 10, 12):
        d = rng.normal(0.4, 1.0, s)
        for alt in ("two-sided", "greater", "less"):
            p = stats.permutation_test((d,), lambda x, axis: np.sum(x, axis=axis),
                                       permutation_type="samples", n_resamples=np.inf,
                                       alternative=alt, vectorized=True).pvalue
            flips.append({"d": d.tolist(), "alternative": alt, "p": float(p)})
    ref["sign_flip"] = flips

    ref["holm"] = []
    for m in (1, 3, 5, 12):
        p = rng.uniform(0, 0.2, m)
        ref["holm"].append({"p": p.tolist(), "adjusted": multipletests(p, method="holm")[1]
                            .tolist()})

    ref["wilson"] = []
    for k, n_ in ((0, 24), (23, 24), (24, 24), (14, 24), (28, 30), (21, 30), (1, 115),
                  (5, 300)):
        for conf in (0.95, 0.99):
            lo, hi = proportion_confint(k, n_, alpha=1 - conf, method="wilson")
            ref["wilson"].append({"k": k, "n": n_, "confidence": conf,
                                  "low": max(lo, 0.0), "high": min(hi, 1.0)})

    ref["wilcoxon"] = []
    ref["sign_test"] = []
    for n_ in (8, 15, 30):
        d = rng.normal(0.5, 1.0, n_)
        for alt in ("greater", "less", "two-sided"):
            ref["wilcoxon"].append({"d": d.tolist(), "alternative": alt, "p": float(
                stats.wilcoxon(d, alternative=alt, method="exact").pvalue)})
            k = int(np.sum(d > 0))
            ref["sign_test"].append({"d": d.tolist(), "alternative": alt, "p": float(
                stats.binomtest(k, n_, 0.5, alternative=alt).pvalue)})

    ref["across"] = []
    designs = (({"v10": -0.5, "v11_5": 0.5, "v12": 0.5, "v13": -0.5},
                {"v10": 13.2, "v11_5": -1.35, "v12": -3.0, "v13": 13.25}),
               ({"v12": 1.0, "v11_5": -1.0}, {"v11_5": -1.35, "v12": -3.0}),
               ({"v12": 1.0, "v11_5": -1.0}, {"v11_5": 0.0, "v12": 0.0}))
    for weights, mu in designs:
        for sessions, pairs in ((10, 3), (6, 2)):
            samples = {}
            for c in weights:
                shift = rng.normal(0.0, 1.0, sessions)
                samples[c] = [[float(mu[c] + shift[s] + rng.normal(0.0, 1.0))
                               for _ in range(pairs)] for s in range(sessions)]
            means = {c: [sum(v) / len(v) for v in samples[c]] for c in weights}
            tuples = [sum(w * means[c][j] for c, w in weights.items())
                      for j in range(sessions)]
            effect = sum(w * sum(means[c]) / sessions for c, w in weights.items())
            for alt in ("less", "greater", "two-sided"):
                ref["across"].append({
                    "weights": weights, "samples": samples, "alternative": alt,
                    "tuples": tuples, "effect": effect,
                    "p": float(stats.wilcoxon(tuples, alternative=alt,
                                              method="exact").pvalue)})

    OUT.write_text(json.dumps(ref, indent=1) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
