"""DART-S reproduction: protocol -> sessions (sim) -> run tables -> effects -> report.

    snakemake --workflow-profile workflow/profiles/default --cores 2
    snakemake ... --config protocol_profile=ci

The protocol profile is loaded, schema- and semantically validated, checked against
protocol/prereg.lock and design-checked when this file is parsed (workflow/rules/
protocol.smk): an invalid or unfrozen protocol stops the workflow before any job.
docs/pipeline.md describes the DAG, the outputs and their schemas.
"""

from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "workflow/config.yaml"


# `snakemake --report`: the front page of Snakemake's report (the results' captions are
# workflow/report/*.rst, set in workflow/rules/report.smk and replay.smk)
report: "workflow/report/workflow.rst"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/protocol.smk"


if PROTOCOL.identification is not None:
    raise WorkflowError(f"profile '{PROFILE}' is an identification: use make identify "
                        "(workflow/identify.smk)")


include: "workflow/rules/sessions.smk"
include: "workflow/rules/endpoints.smk"
include: "workflow/rules/calibrate.smk"
include: "workflow/rules/effects.smk"
include: "workflow/rules/decisions.smk"
include: "workflow/rules/audit.smk"
include: "workflow/rules/boundary.smk"
include: "workflow/rules/replay.smk"
include: "workflow/rules/report.smk"


# Aggregation and reporting read many small files and run for seconds: on a cluster they
# run on the submitting host, not as cluster jobs (workflow/profiles/slurm).
localrules:
    run_table,
    calibration_tables,
    gate_table,
    effects,
    cross_study_effects,
    decisions,
    perturbation_audit,
    branch_fidelity,
    boundary_select,
    report,


PENDING_SOURCES = pending_sources()


onsuccess:
    if PENDING_SOURCES:
        print(f"stage 1 of boundary location locked in {layout.STAGE2_LOCK}; run again to "
              "build stage 2 and the report (make run does)")


rule all:
    """The default target, ending every invocation with the verification of the result set
    (pipeline.records.verify.check_result_set; a rule with a shell and no output always
    runs). While a located pick is pending: stage 1 of boundary location. Else the report
    and every record it stands on (pipeline.records.chain.expected_records: every table
    the report reads and every session's spec, records and trace), so that a deleted
    intermediate is rebuilt with everything made from it, and a record changed in place is
    refused by name instead of being passed over as up to date."""
    default_target: True
    localrule: True
    input:
        expand(layout.STUDY_BOUNDARY, study=PENDING_SOURCES) if PENDING_SOURCES else [
        layout.REPORT,
        layout.REPORT_HTML,
        layout.REPORT_RECORDS,
        expected_records(PROTOCOL),
        ],
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
        stage1=" ".join(["--stage1", *PENDING_SOURCES]) if PENDING_SOURCES else "",
    log:
        log_file("verify", PROFILE),
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " verify --profile {params.profile} {params.stage1} 2>&1 | tee {log}"
