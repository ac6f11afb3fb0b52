"""Effects: preregistered contrasts of a study (analysis.contrasts.contrast_table), and of
each cross-study family over the run tables of its studies
(analysis.contrasts.cross_study_table)."""


rule effects:
    """The effects table of one study: every preregistered contrast of its families over
    its run table (pipeline.tables.effects.write_effects)."""
    input:
        CHECK,
        runs=layout.STUDY_RUNS,
        code=CODE["analysis_pipeline"],
    output:
        layout.STUDY_EFFECTS,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("effects", "{study}"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " effects --profile {params.profile} --study {wildcards.study}"
        " --runs {input.runs} --out {output} > {log} 2>&1"


rule cross_study_effects:
    """The effects table of one cross-study family, over the run tables of its studies
    (pipeline.tables.effects.write_cross_study_effects)."""
    input:
        CHECK,
        runs=family_runs,
        code=CODE["analysis_pipeline"],
    output:
        layout.FAMILY_EFFECTS,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("cross_study_effects", "{family}"),
    wildcard_constraints:
        family=one_of(PROTOCOL.cross_study_families),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " cross-effects --profile {params.profile}"
        " --family {wildcards.family} --runs {input.runs} --out {output} > {log} 2>&1"
