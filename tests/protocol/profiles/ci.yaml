# Tiny profile for the workflow tests and CI: every stage, a few seconds of simulation.
profile: ci
description: >
  two sessions x one pair of short flat-ground settle runs, of a small jump, of its
  calibration, of DART versus DART-S on that calibration, of a 2 x 2
  boundary-location scan and a three-speed ladder (stage 1), of a stage-2 study at a
  fixed and two located conditions, and of the DART speed gate refusing and passing;
  one cross-study contrast (ladder versus jump)
studies: [ci_static, ci_jump, ci_calibration, ci_selector, ci_boundary, ci_ladder, ci_stage2,
          ci_gate]
claims: [ci_static, ci_jump, ci_selector, ci_stage2, ci_cross_study]
replays:
  - {study: ci_selector, condition: a20_r1_v8, arms: [dart, dart_s], session: 1, pair: 1}
