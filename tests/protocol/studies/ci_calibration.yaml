# CI: calibration of the ci jump (20° face, 1 m rise) at 7.5 and 8.5 m/s, so the workflow
# tests build the calmap/outcome/baseline tables and run a selector study between the two
# points (speed interpolation of the baseline, inverse-distance CalMap). The lenient
# outcome rule lets the interval screen decide.
study: ci_calibration
description: DART, static preset + DART and timed preset + DART at the ci jump, 2 x 1 pair
seed: 9011
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
calibration:
  profile_classes: {tabletop_20: ci_tabletop_r1}
  outcome_rule: {min_success_difference: 0, min_preset_rate: 0.0}
  # the speed gate's table for ci_gate (ours): every DART run lands the post-touchdown
  # criterion here, so a point is feasible iff all its DART runs also land within 10 deg of
  # the landing surface's pitch (the terrain-matched pitch DART tracks)
  gate_rule: {min_success_rate: 1.0, max_landing_pitch_error_deg: 10.0}
  # the perturbation audit with ci_selector's DART-S arm (delta_angle 0, delta_speed 0.1,
  # radii 0.75) on a 3 x 3 grid of estimate errors (ours), so the ci run builds the stage
  perturbation_audit:
    controller: dart_s
    params:
      selector:
        delta_angle_deg: 0.0
        delta_speed_mps: 0.1
        support:
          calmap_radius: {static: 0.75, timed: 0.75}
          outcome_radius: {static: 0.75, timed: 0.75}
    angle_error_deg: [-0.5, 0.0, 0.5]
    speed_error_mps: [-0.3, 0.0, 0.3]
  # the branch-fidelity audit with the same selector: the midpoint 8 m/s, the two points
  # and the boundary queries 7.55 and 8.45 m/s (delta_angle 0: no angle boundary query)
  branch_fidelity:
    controller: dart_s
    params:
      selector:
        delta_angle_deg: 0.0
        delta_speed_mps: 0.1
        support:
          calmap_radius: {static: 0.75, timed: 0.75}
          outcome_radius: {static: 0.75, timed: 0.75}
    boundary_inset: 0.5
conditions:
  - id: a20_r1_v7_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 7.5
  - id: a20_r1_v8_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.5
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
  - {id: timed_dart, controller: timed_dart}
