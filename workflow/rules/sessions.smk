"""Sessions: one job per session, a fresh process that writes the session spec and then
simulates it with its own PyBullet connection.

The spec of a selector study's session embeds its calibration study's tables, so the
session depends on them (calibrate.smk): a rebuilt table reruns the study's sessions. A
located condition's session depends on the stage-1 boundary table whose lock entry places
it (boundary.smk).
"""


rule session:
    """One session: its spec (runs pair by pair in seeded arm order, seeds and nuisance
    drawn from the protocol hash, the calibration tables a calibrated study embeds), then
    every run of it in one PyBullet connection, with its records and traces
    (pipeline.sessions.job.run_session; the protocol verified by its frozen hash)."""
    input:
        CHECK,
        calibration=calibration_inputs,
        stage1=located_inputs,
        code=CODE["sim_pipeline"],
    output:
        spec=layout.SESSION_SPEC,
        runs=layout.SESSION_RUNS,
        trace=layout.SESSION_TRACE,
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
    log:
        session_log("session"),
    threads: 1
    resources:
        mem_mb=1500,
        runtime=session_runtime_min,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " session --profile {params.profile} --study {wildcards.study}"
        " --condition {wildcards.condition} --session {wildcards.session}"
        " --spec {output.spec} --runs {output.runs} --trace {output.trace} > {log} 2>&1"
