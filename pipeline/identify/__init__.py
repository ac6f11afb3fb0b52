"""Platform identification (``make identify``; docs/identification.md): fit the free
parameters of the open car to the paper's baseline arms, then check the best candidates
under the protocol's nuisance.

Modules: ``parameters`` (a candidate's values to run-spec overrides), ``quantities`` (what
the targets read from a run), ``evaluate`` (run a candidate, score it), ``search`` (the
Sobol batch, the refinement, the check's candidates), ``check`` (the check sessions),
``select`` (the result and the conflicting targets), ``job`` (the workflow's jobs). The
report is ``pipeline.report.identification``.
"""
