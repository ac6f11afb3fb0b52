"""The reviewer-facing report of a finished profile: results/report/ (issue 6).

``python -m pipeline report --profile P --out results/report`` writes ``report.md``,
``report.html`` (self-contained: figures embedded), ``tables/*.tex`` and
``figures/*.png``. Every value is read from the run, effects and trace Parquet files of
the profile (the report is generated, never hand-edited). Modules, one job each:

- :mod:`~pipeline.report.inputs`: read the Parquet inputs (hash-checked), condition table;
- :mod:`~pipeline.report.contrasts`: the contrast table (SPEC §9, paper Sec. V);
- :mod:`~pipeline.report.integrity`: run counts, exclusions and deviations (SPEC §8, §10);
- :mod:`~pipeline.report.static`: the static-authority summary (paper Table I);
- :mod:`~pipeline.report.ablation`: the physics-option ablation summary (issue 7);
- :mod:`~pipeline.report.ballistic`: the ballistic estimate of the preset shift (paper Sec. V);
- :mod:`~pipeline.report.decisions`: the selector-decisions summary (docs/selector.md §4);
- :mod:`~pipeline.report.figure_data`: what each figure plots, as pure functions;
- :mod:`~pipeline.report.figures`: the figure registry and drawing (paper Figs. 3-6);
- :mod:`~pipeline.report.claims`: the paper-claims table and its verdict rule;
- :mod:`~pipeline.report.document`, ``markdown``, ``html``, ``latex``: rendering;
- :mod:`~pipeline.report.build`: assembles and writes everything.

Nothing here is imported by the other pipeline commands (matplotlib is slow to import).
"""
