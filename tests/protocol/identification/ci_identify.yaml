# The ci test method of the identification stage (tests/workflow/test_identify.py): two
# free parameters, three conditions, a 4-point Sobol batch, one refinement round and two
# check sessions. It exercises every job of workflow/identify.smk in about a minute; its
# numbers are not an identification of anything.
identification: ci_identify
description: >
  Test method: two suspension options fitted to static authority and a DART landing at
  35 deg / 13 m/s; 4 Sobol points, one refinement round, the best candidate checked at
  2 sessions x 1 pair.
seed: 7
parameters:
  - {id: damper_rebound_ratio, low: 1.0, high: 3.0, scale: linear, source: "test range"}
  - {id: stop_rebound_damping, low: 0.0, high: 1.0, scale: linear, physical_bounds: true,
     source: "test range"}
conditions:
  - {id: static_neutral, terrain: flat, entry_speed_mps: 0.0, controller: neutral, timeout_s: 2.0, noise: static}
  - {id: static_nose_up, terrain: flat, entry_speed_mps: 0.0, controller: static_nose_up, timeout_s: 2.0, noise: static}
  - {id: dart_35_13, terrain: tabletop_35, entry_speed_mps: 13.0, controller: dart, timeout_s: 30.0, noise: standard}
targets:
  - {id: static_pitch_nose_up, hard: true, weight: 1.0, quantity: static_pitch_change_deg,
     condition: static_nose_up, reference: static_neutral, lower: 2.975, upper: 4.025, scale: 0.525,
     check: {all_runs: true}, source: "Table I"}
  - {id: dart_lands_35_13, hard: true, weight: 1.0, quantity: post_window_max_abs_pitch_deg,
     condition: dart_35_13, upper: 32.0, scale: 5.0, check: {min_successes: 2}, source: "test"}
  - {id: wheel_hard_limit, hard: true, weight: 1.0, quantity: max_abs_wheel_speed_radps,
     condition: all_jumps, upper: 221.2, scale: 10.0, check: {all_runs: true}, source: "test"}
  - {id: nose_up_budget, hard: false, weight: 0.3, quantity: nose_up_budget_degps,
     condition: dart_35_13, lower: 9.0, upper: 13.0, scale: 2.0, source: "test"}
missing_term: 10.0
design:
  sobol: {points: 4, batch: 2}
  refine: {rounds: 1, centres: 1, step: 0.25, min_improvement: 0.001}
  check: {candidates: 1, sessions: 2, pairs_per_session: 1}
  edge: 0.02
