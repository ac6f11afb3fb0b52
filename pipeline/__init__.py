"""Pipeline spine of the DART-S reproduction.

Loads and validates the preregistered protocol (``protocol/``), freezes it
(``protocol/prereg.lock``), derives seeds and nuisance, expands the design into
session specs for ``python -m sim``, assembles the per-study run and effects
tables with provenance, and writes the report (``pipeline.report``). ``python -m pipeline --help``
lists the commands the Snakemake rules call.
"""
