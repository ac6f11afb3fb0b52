"""Effects: preregistered contrasts of a study (analysis.contrasts.contrast_table)."""


rule effects:
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=ANALYSIS_CODE + PIPELINE_CODE,
    output:
        layout.STUDY_EFFECTS,
    params:
        python=PYTHON,
        profile=PROFILE,
    log:
        log_file("effects", "{study}"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline effects --profile {params.profile} --study {wildcards.study}"
        " --runs {input.runs} --out {output} > {log} 2>&1"
