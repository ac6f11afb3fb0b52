"""Sessions: one session spec and one fresh `python -m sim` process per session.

The spec of a selector study's session embeds its calibration study's tables, so it
depends on them (calibrate.smk): a rebuilt table reruns the study from its specs on. The
spec of a located condition's session depends on the stage-1 boundary table whose lock
entry places it (boundary.smk).
"""


rule session_spec:
    """The session spec of one (study, condition, session): its runs pair by pair in
    seeded arm order, with seeds and nuisance drawn from the protocol hash and the
    calibration tables a calibrated study embeds
    (pipeline.sessions.spec.write_session_spec)."""
    input:
        CHECK,
        calibration=calibration_inputs,
        stage1=located_inputs,
        code=PIPELINE_CODE,
    output:
        layout.SESSION_SPEC,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        session_log("spec"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " spec --profile {params.profile} --study {wildcards.study}"
        " --condition {wildcards.condition} --session {wildcards.session}"
        " --out {output} > {log} 2>&1"


rule session:
    """One session: a fresh `python -m sim` process with its own PyBullet connection
    runs every run of the spec and writes its records and traces."""
    input:
        spec=layout.SESSION_SPEC,
        code=SIM_CODE,
    output:
        runs=layout.SESSION_RUNS,
        trace=layout.SESSION_TRACE,
    params:
        python=PYTHON,
    log:
        session_log("session"),
    threads: 1
    resources:
        mem_mb=1500,
        runtime=session_runtime_min,
    shell:
        "{params.python} -m sim {input.spec} --runs {output.runs} --trace {output.trace} > {log} 2>&1"
