"""Selector perturbation audit: perturbation.parquet of each calibration study with a
``calibration.perturbation_audit`` block, one row per selector query (calibration point x
angle error x speed error) on its calmap/outcome/baseline tables; no simulation
(pipeline/perturbation.py, docs/pipeline.md section 6)."""


rule perturbation_audit:
    input:
        CHECK,
        tables=[layout.CALIBRATION_TABLE.replace("{table}", table)
                for table in calibration.TABLES],
        code=SIM_CODE + PIPELINE_CODE,
    output:
        layout.STUDY_PERTURBATION,
    params:
        python=PYTHON,
        profile=PROFILE,
    log:
        log_file("perturbation", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.perturbation_studies),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline perturbation --profile {params.profile}"
        " --study {wildcards.study} --out {output} > {log} 2>&1"
