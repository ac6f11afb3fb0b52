"""Statistics core and trace endpoints of the DART-S reproduction.

Pure functions over pandas/numpy data; nothing here imports PyBullet, ``sim`` or
``pipeline`` (docs/interfaces.md). Modules:

- :mod:`analysis.endpoints` -- per-run endpoints from a trace (SPEC §8, paper Sec. IV).
- :mod:`analysis.cfc` -- SAE J211-1 CFC filter (SPEC §9).
- :mod:`analysis.stats` -- session-level inference (SPEC §9, paper Sec. IV/V).
- :mod:`analysis.across` -- contrasts across independent terms: conditions (SPEC §11
  valley contrasts, paper Fig. 4) or studies (paper Table I stroke scaling, robustness).
- :mod:`analysis.contrasts` -- prespecified contrasts and mechanism ladders (SPEC §9,
  docs/interfaces.md §5); condition-weighted rows in :mod:`analysis.condition_contrasts`,
  cross-study rows in :mod:`analysis.cross_study`.

Definitions as implemented are collected in docs/statistics.md.
"""
