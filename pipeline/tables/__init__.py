"""The run tables and effects tables of a study (results/<study>/runs.parquet,
effects.parquet): endpoints of every session's runs, and the preregistered contrasts over
them. ``runs`` holds both jobs; its public names are re-exported here."""

from pipeline.tables.runs import (
    EMPTY_EFFECTS_COLUMNS,
    SORT_KEYS,
    check_same_protocol,
    cross_study_effects_table,
    effects_table,
    endpoint_params,
    gate_flags,
    located_provenance,
    not_run_contrasts,
    run_table,
)

__all__ = [
    "EMPTY_EFFECTS_COLUMNS",
    "SORT_KEYS",
    "check_same_protocol",
    "cross_study_effects_table",
    "effects_table",
    "endpoint_params",
    "gate_flags",
    "located_provenance",
    "not_run_contrasts",
    "run_table",
]
