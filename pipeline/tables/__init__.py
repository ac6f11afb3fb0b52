"""The run tables and effects tables of a study (results/<study>/runs.parquet,
effects.parquet) and of cross-study families: endpoints of every session's runs
(``runs``), and the preregistered contrasts over them (``effects``); the selector's
decisions table (``decisions``). The public names of ``runs`` and ``effects`` are
re-exported here."""

from pipeline.tables.effects import (
    EMPTY_EFFECTS_COLUMNS,
    cross_study_effects_table,
    effects_table,
    not_run_contrasts,
    write_cross_study_effects,
    write_effects,
)
from pipeline.tables.runs import (
    SORT_KEYS,
    RunTable,
    check_same_protocol,
    endpoint_params,
    gate_flags,
    inherited_provenance,
    input_hashes,
    located_provenance,
    read_input,
    run_table,
    write_run_table,
)

__all__ = [
    "EMPTY_EFFECTS_COLUMNS",
    "SORT_KEYS",
    "RunTable",
    "check_same_protocol",
    "cross_study_effects_table",
    "effects_table",
    "endpoint_params",
    "gate_flags",
    "inherited_provenance",
    "input_hashes",
    "located_provenance",
    "not_run_contrasts",
    "read_input",
    "run_table",
    "write_cross_study_effects",
    "write_effects",
    "write_run_table",
]
