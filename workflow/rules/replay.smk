"""Replays: side-view frame strips of the runs the profile lists under `replays:`.

Each strip re-simulates the listed arms of one pair from its session spec and is refused
unless the re-simulated events equal the study's run-table rows (pipeline/replays/strips.py).
In `snakemake --report` each strip is a result of category "Replays", subcategory its
study, labelled with its condition, session, pair and arms (replay_labels in common.smk;
caption: workflow/report/replay.rst).
"""


REPLAYS = [replays.path_of(entry) for entry in replays.entries(PROTOCOL)]


rule replay:
    """One replay strip the profile lists: re-simulated from its session spec, refused
    unless its events equal the recorded run, drawn as a side-view strip
    (pipeline.replays.strips.write_replay)."""
    input:
        CHECK,
        spec=replay_spec,
        runs=layout.STUDY_RUNS,
        code=CODE["sim_pipeline"],
    output:
        report(layout.REPLAY, caption="../report/replay.rst", category="Replays",
               subcategory="{study}", labels=replay_labels),
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        log_file("replay", "{study}/{condition}_s{session}_p{pair}"),
    wildcard_constraints:
        study=one_of(list(PROTOCOL.studies)),
        condition=ID_PATTERN,
        session=r"\d+",
        pair=r"\d+",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " replay --profile {params.profile}"
        " --study {wildcards.study} --condition {wildcards.condition}"
        " --session {wildcards.session} --pair {wildcards.pair} --spec {input.spec}"
        " --runs {input.runs} --out {output} > {log} 2>&1"
