# CI: stage 2 of boundary location (docs/protocol.md, located conditions): a fixed condition and two
# located ones, from the grid scan ci_boundary and from the ladder ci_ladder; their
# sessions exist only once the stage-2 lock (results/stage2.lock) holds both picks: the
# first Snakemake invocation builds stage 1, the second stage 2 (docs/pipeline.md, make run:
# two invocations).
study: ci_stage2
description: DART vs static preset + DART at a fixed and two located conditions, 2 x 1 pair
seed: 9041
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
conditions:
  - id: a20_r1_v8
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.0
  - {id: located_gap, located_from: ci_boundary}
  - {id: located_valley, located_from: ci_ladder}
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
