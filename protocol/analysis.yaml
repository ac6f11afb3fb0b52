# Analysis parameters (paper Sec. IV; docs/statistics.md), schema
# workflow/schemas/analysis.schema.yaml.
alpha: 0.05                  # family-wise level; Holm within each claim family
bootstrap:                   # two-level cluster bootstrap (sessions, then pairs within)
  n_resamples: 2000          # B; 95 % percentile interval (fixed in analysis.contrasts)
  seed: 20261213
timebase_rtol: 0.01         # |Δt_eff − 10 ms| ≤ rtol · 10 ms over the ballistic phase; failing records are excluded
