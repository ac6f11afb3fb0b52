"""The reviewer-facing report of a finished profile: results/report/ (every value read from
the run's Parquet files; docs/pipeline.md).

``python -m pipeline report --profile P --out results/report`` writes ``report.md``,
``report.html`` (self-contained: figures embedded), ``tables/*.tex`` and
``figures/*.png``. Every value is read from the run, effects and trace Parquet files of
the profile (the report is generated, never hand-edited). Modules, one job each:

- :mod:`~pipeline.report.inputs`: read the Parquet inputs (hash-checked), condition table;
- :mod:`~pipeline.report.sections.contrasts`: the contrast table (paper Sec. V);
- :mod:`~pipeline.report.sections.integrity`: run counts, exclusions and deviations
  from the frozen protocol;
- :mod:`~pipeline.report.sections.static`: the static-authority summary (paper Table I);
- :mod:`~pipeline.report.sections.ablation`: the physics-option ablation summary
  (docs/platform.md, physics options);
- :mod:`~pipeline.report.sections.ballistic`: the ballistic estimate of the preset shift
  (paper Sec. V);
- :mod:`~pipeline.report.sections.decisions`: the selector-decisions summary
  (docs/selector.md, selector);
- :mod:`~pipeline.report.render.figure_data`: what each figure plots, as pure functions;
- :mod:`~pipeline.report.render.figures`: the figure registry and drawing (paper Figs. 3-6);
- :mod:`~pipeline.report.sections.claims`: the paper-claims table and its verdict rule;
- :mod:`~pipeline.report.render.document`, ``markdown``, ``html``, ``latex``: rendering;
- :mod:`~pipeline.report.build`: assembles and writes everything.

Nothing here is imported by the other pipeline commands (matplotlib is slow to import).
"""
