"""Calibration: calmap.parquet, outcome.parquet and baseline.parquet of each calibration
study, built together from its run table (docs/selector.md, calibration), and gate.parquet (the
DART speed gate's table, pipeline/calibration/gatetable.py) of each with a gate_rule. The session
specs of the studies it calibrates depend on the tables they embed (sessions.smk,
``calibration_inputs``)."""


rule calibration_tables:
    """The selector's calibration tables (calmap, outcome, baseline) of one calibration
    study, from its run table (pipeline.calibration.write_tables)."""
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=CODE["sim_pipeline"],
    output:
        **{table: layout.CALIBRATION_TABLE.replace("{table}", table)
           for table in calibration.TABLES},
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
        outputs=lambda wildcards, output: " ".join(
            f"--{table} {getattr(output, table)}" for table in calibration.TABLES),
    log:
        log_file("calibrate", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.calibration_studies),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " calibrate --profile {params.profile}"
        " --study {wildcards.study} --runs {input.runs} {params.outputs} > {log} 2>&1"


rule gate_table:
    """gate.parquet, the DART speed gate's table, of one calibration study with a
    gate_rule (pipeline.calibration.gatetable.write_gate_table)."""
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=CODE["pipeline"],
    output:
        layout.CALIBRATION_TABLE.replace("{table}", gatetable.TABLE),
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("gatetable", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.gate_studies),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " gatetable --profile {params.profile}"
        " --study {wildcards.study} --runs {input.runs} --out {output} > {log} 2>&1"
