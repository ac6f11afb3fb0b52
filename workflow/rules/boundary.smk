"""Boundary location, stage 1 (paper Sec. V; docs/protocol.md, boundary location): the scan
summary (grid) or per-speed effects (ladder) of each boundary study, the point its
preregistered selection rule picks, and the stage-2 lock (results/stage2.lock, written the
first time, refused if the stage-1 records change).

The sessions of a study with a located condition are known only once the lock holds the
choice: while a pick is pending, ``rule all`` asks for stage 1 only, and the next
invocation (``make run`` runs two) builds stage 2 (docs/pipeline.md, make run: two
invocations). A checkpoint would do it in one invocation, but with Snakemake 9 and the
SLURM executor a checkpoint breaks group components and resubmits running group jobs."""


rule boundary_select:
    """Stage 1 of boundary location for one boundary study
    (pipeline.boundary.stage1.write_stage1): the scan summary or ladder effects, the
    preregistered pick, and its entry in the stage-2 lock."""
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=CODE["pipeline"],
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
