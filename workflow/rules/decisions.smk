"""Decisions: decisions.parquet of each selector study, one row per selector request
(sim.records.decision_table over the study's run table)."""


rule decisions:
    """decisions.parquet of one selector study: a row per selector request in its run
    table (pipeline.tables.decisions.write_decisions)."""
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=CODE["sim_pipeline"],
    output:
        layout.STUDY_DECISIONS,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("decisions", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.selector_studies),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " decisions --profile {params.profile}"
        " --study {wildcards.study} --runs {input.runs} --out {output} > {log} 2>&1"
