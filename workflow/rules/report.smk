"""Report: the minimal results/report.md (provenance, deviations, design, effects)."""


rule report:
    input:
        CHECK,
        runs=expand(layout.STUDY_RUNS, study=list(PROTOCOL.studies)),
        effects=expand(layout.STUDY_EFFECTS, study=list(PROTOCOL.studies)),
    output:
        layout.REPORT,
    params:
        python=PYTHON,
        profile=PROFILE,
    log:
        log_file("report", PROFILE),
    localrule: True
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "{params.python} -m pipeline report --profile {params.profile} --out {output} > {log} 2>&1"
