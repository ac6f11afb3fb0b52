"""Platform identification (docs/identification.md; pipeline/identify): the Sobol parts,
the refinement rounds (each from every candidate before it), the check sessions of the
best candidates, the selection and the report. Every job is resumable on its own: a
killed job reruns, finished ones are left alone."""


def search_history(wildcards):
    """Input function: the candidates tables of everything before refinement round
    ``wildcards.round``."""
    return layout.identify_search_paths(METHOD.design, "candidates", int(wildcards.round))


ALL_CANDIDATES = layout.identify_search_paths(METHOD.design, "candidates")
"""The candidates tables of the whole search."""


wildcard_constraints:
    part="[0-9]+",
    round="[0-9]+",
    centre="[0-9]+",
    rank="[0-9]+",


rule identify_sobol:
    """One part of the Sobol batch: its candidates, each on every baseline condition once,
    nuisance-free (pipeline.identify.job.write_sobol)."""
    input:
        CHECK,
        code=CODE["sim_pipeline"],
    output:
        candidates=layout.IDENTIFY_SOBOL.replace("{table}", "candidates"),
        runs=layout.IDENTIFY_SOBOL.replace("{table}", "runs"),
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("identify", "sobol_part={part}"),
    threads: 1
    resources:
        mem_mb=1500,
        runtime=30,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " identify-sobol --profile {params.profile} --part {wildcards.part}"
        " --candidates {output.candidates} --runs {output.runs} > {log} 2>&1"


rule identify_refine:
    """One centre of one refinement round, from every candidate evaluated before it
    (pipeline.identify.job.write_refine); a stopped search writes empty tables."""
    input:
        CHECK,
        history=search_history,
        code=CODE["sim_pipeline"],
    output:
        candidates=layout.IDENTIFY_REFINE.replace("{table}", "candidates"),
        runs=layout.IDENTIFY_REFINE.replace("{table}", "runs"),
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("identify", "refine_round={round}_centre={centre}"),
    threads: 1
    resources:
        mem_mb=1500,
        runtime=30,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " identify-refine --profile {params.profile} --round {wildcards.round}"
        " --centre {wildcards.centre} --history {input.history}"
        " --candidates {output.candidates} --runs {output.runs} > {log} 2>&1"


rule identify_check:
    """One check session of the rank-``rank`` candidate under the protocol's nuisance
    (pipeline.identify.job.write_check)."""
    input:
        CHECK,
        history=ALL_CANDIDATES,
        code=CODE["sim_pipeline"],
    output:
        layout.IDENTIFY_CHECK,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("identify", "check_rank={rank}_session={session}"),
    threads: 1
    resources:
        mem_mb=1500,
        runtime=20,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " identify-check --profile {params.profile} --rank {wildcards.rank}"
        " --session {wildcards.session} --history {input.history} --out {output} > {log} 2>&1"


rule identify_select:
    """The checks, the conflicting targets and the identified platform (or none)
    (pipeline.identify.job.write_selection)."""
    input:
        CHECK,
        history=ALL_CANDIDATES,
        checks=layout.identify_check_paths(METHOD.design),
        code=CODE["pipeline"],
    output:
        checks=layout.IDENTIFY_CHECKS,
        conflicts=layout.IDENTIFY_CONFLICTS,
        result=layout.IDENTIFY_RESULT,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("identify", "select"),
    localrule: True
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " identify-select --profile {params.profile} --history {input.history}"
        " --check_runs {input.checks} --checks {output.checks}"
        " --conflicts {output.conflicts} --result {output.result} > {log} 2>&1"


rule identify_report:
    """The identification's report, its search figure and its verified records
    (pipeline.report.identification.write_report)."""
    input:
        CHECK,
        records=expected_records(PROTOCOL),
        code=CODE["report"],
    output:
        report=layout.IDENTIFY_REPORT,
        figure=layout.IDENTIFY_FIGURE,
        records=layout.IDENTIFY_RECORDS,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
        out=layout.IDENTIFY_DIR,
    log:
        log_file("identify", "report"),
    localrule: True
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " identify-report --profile {params.profile} --out {params.out} > {log} 2>&1"
