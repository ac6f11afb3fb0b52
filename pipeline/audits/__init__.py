"""Query-only audits of the DART-S selector on a calibration study's tables (no
simulation): the perturbation audit (``perturbation``) and the branch-fidelity audit
(``branch_fidelity``) against an independent statement of the branch specification
(``branch_spec``)."""
