"""Selector audits of a calibration study's tables, selector queries without simulation
(docs/selector.md, audits): perturbation.parquet of each calibration study with a
``calibration.perturbation_audit`` block, one row per query (calibration point x angle
error x speed error; pipeline/audits/perturbation.py), and branch_fidelity.parquet of each with
a ``calibration.branch_fidelity`` block (pipeline/audits/branch_fidelity.py)."""


rule perturbation_audit:
    """The selector perturbation audit of one calibration study
    (pipeline.audits.perturbation.write_audit): its decision at every calibration point
    over the grid of angle- and speed-estimate errors, no simulation."""
    input:
        CHECK,
        tables=[layout.CALIBRATION_TABLE.replace("{table}", table)
                for table in calibration.TABLES],
        code=CODE["sim_pipeline"],
    output:
        layout.STUDY_PERTURBATION,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("perturbation", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.perturbation_studies),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " perturbation --profile {params.profile}"
        " --study {wildcards.study} --out {output} > {log} 2>&1"


rule branch_fidelity:
    """The selector branch-fidelity audit of one calibration study
    (pipeline.audits.branch_fidelity.write_audit): the selector's branch at the query
    suite against the branch the tables specify, no simulation."""
    input:
        CHECK,
        tables=[layout.CALIBRATION_TABLE.replace("{table}", table)
                for table in calibration.TABLES],
        code=CODE["sim_pipeline"],
    output:
        layout.STUDY_BRANCH_FIDELITY,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("branch_fidelity", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.branch_fidelity_studies),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " branch-fidelity --profile {params.profile}"
        " --study {wildcards.study} --out {output} > {log} 2>&1"
