"""Boundary location, stage 1 (issue 7 section 2): the scan summary (grid) or per-speed
effects (ladder) of each boundary study, the point its preregistered selection rule picks,
and the stage-2 lock (protocol/stage2.lock, written the first time, refused if the stage-1
records change).

The sessions of a study with a located condition (docs/pipeline.md 6b) are known only
once the lock holds the choice: while a pick is pending, ``rule all`` asks for stage 1
only, and the next invocation (``make run`` runs two) builds stage 2. (A checkpoint would
do it in one invocation, but Snakemake 9 breaks group-components and resubmits running
group jobs after a checkpoint on SLURM: snakemake#1217, #1628, executor-plugin-slurm#253.)"""


rule boundary_select:
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=PIPELINE_CODE,
    output:
        layout.STUDY_BOUNDARY,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("boundary", "{study}"),
    wildcard_constraints:
        study=one_of(PROTOCOL.boundary_studies),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " boundary --profile {params.profile}"
        " --study {wildcards.study} --runs {input.runs} --out {output} > {log} 2>&1"
