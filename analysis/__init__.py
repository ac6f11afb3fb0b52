"""Statistics core and trace endpoints of the DART-S reproduction.

Pure functions over pandas/numpy data; nothing here imports PyBullet, ``sim`` or
``pipeline`` (docs/interfaces.md). Modules:

- :mod:`analysis.endpoints` -- per-run endpoints from a trace (paper Sec. IV;
  docs/statistics.md, endpoints).
- :mod:`analysis.cfc` -- SAE J211-1 CFC filter (paper Sec. IV: CFC 10).
- :mod:`analysis.stats` -- session-level inference (paper Sec. IV/V;
  docs/statistics.md).
- :mod:`analysis.across` -- contrasts across independent terms: conditions (the
  speed-ladder valley contrasts, paper Fig. 4) or studies (paper Table I stroke scaling,
  robustness).
- :mod:`analysis.contrasts` -- prespecified contrasts and mechanism ladders
  (docs/statistics.md; docs/interfaces.md, contrast spec and effects row); condition-weighted
  rows in :mod:`analysis.condition_contrasts`,
  cross-study rows in :mod:`analysis.cross_study`.

Definitions as implemented are collected in docs/statistics.md.
"""
