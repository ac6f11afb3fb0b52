"""Endpoints: the per-study run table (records + analysis.endpoints + gate flags)."""


rule run_table:
    """The run table of one study: every session's records with the endpoints computed
    from their traces and the gate flags (pipeline.tables.runs.write_run_table)."""
    input:
        CHECK,
        runs=study_inputs(layout.SESSION_RUNS),
        traces=study_inputs(layout.SESSION_TRACE),
        code=CODE["analysis_pipeline"],
    output:
        layout.STUDY_RUNS,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("runs", "{study}"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " runs --profile {params.profile} --study {wildcards.study}"
        " --out {output} > {log} 2>&1"
