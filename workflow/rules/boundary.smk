"""Boundary location, stage 1 (issue 7 section 2): the scan summary (grid) or per-speed
effects (ladder) of each boundary study, the point its preregistered selection rule picks,
and the stage-2 lock (protocol/stage2.lock, written the first time, refused if the stage-1
records change).

A checkpoint: the sessions of a study with a located condition (docs/pipeline.md 6b) are
known only once the lock holds the choice, so the DAG is re-evaluated after this job
(common.smk, ``study_inputs``)."""


checkpoint boundary_select:
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=PIPELINE_CODE,
    output:
        layout.STUDY_BOUNDARY,
    params:
        python=PYTHON,
        profile=PROFILE,
    log:
        log_file("boundary", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.boundary_studies),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "{params.python} -m pipeline boundary --profile {params.profile}"
        " --study {wildcards.study} --runs {input.runs} --out {output} > {log} 2>&1"
