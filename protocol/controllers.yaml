# Named controllers (the run spec's `controller`, docs/interfaces.md, run spec), schema
# controllers.schema.yaml. params are merged over vehicle.yaml controller_defaults by sim;
# an arm's params are deep-merged over the controller's. A selector's params.selector is
# completed by the pipeline with the profile class and the calibration tables of the
# study's calibration (docs/protocol.md, studies: selector study; docs/selector.md, the
# selector in the run loop).
controllers:
  neutral:
    description: u = 0, wheels coast in the air (natural jump)
    action: neutral
    airborne: none
    speed_gate: false
  static_nose_up:
    description: static nose-up preset (+1, +1, -1, -1) from the latch through takeoff
    action: static
    airborne: none
    speed_gate: false
    params: {preset_u: [1.0, 1.0, -1.0, -1.0]}
  static_nose_down:
    description: mirrored preset (-1, -1, +1, +1), diagnostic only
    action: nose_down
    airborne: none
    speed_gate: false
  static_full_lift:
    description: all four elements extended (static authority, ride height)
    action: static
    airborne: none
    speed_gate: false
    params: {preset_u: [1.0, 1.0, 1.0, 1.0]}
  static_full_drop:
    description: all four elements retracted (static authority, ride height)
    action: static
    airborne: none
    speed_gate: false
    params: {preset_u: [-1.0, -1.0, -1.0, -1.0]}
  timed:
    description: timed preset alone (lip-relative release pulse, vehicle.yaml t_lead defaults), no airborne control
    action: timed
    airborne: none
    speed_gate: false
  torque_bias:
    description: same-hardware baseline, fore/aft drive split on the ramp face (vehicle.yaml torque_split_front), no preset
    action: torque_bias
    airborne: none
    speed_gate: false
  dart:
    description: DART airborne law (guarded), neutral ground action, no speed gate
    action: neutral
    airborne: dart
    speed_gate: false
  static_dart:
    description: static nose-up preset on the ground, then the DART airborne law
    action: static
    airborne: dart
    speed_gate: false
    params: {preset_u: [1.0, 1.0, -1.0, -1.0]}
  timed_dart:
    description: timed preset (confirmed t_lead 0.35 s, vehicle.yaml defaults), then DART
    action: timed
    airborne: dart
    speed_gate: false
  dart_unguarded:
    description: DART airborne law without the 200 rad/s spin guard (guard ablation)
    action: neutral
    airborne: dart_unguarded
    speed_gate: false
  static_dart_unguarded:
    description: static nose-up preset, then the unguarded DART airborne law (guard ablation)
    action: static
    airborne: dart_unguarded
    speed_gate: false
    params: {preset_u: [1.0, 1.0, -1.0, -1.0]}
  # DART-S (paper Sec. III-C; docs/selector.md): the selector picks neutral / static / timed
  # at the latch, DART flies. delta_angle_deg / delta_speed_mps = the perturbation-audit
  # bounds (paper Sec. V-C: ±0.5°, ±0.2 m/s); n(v) = g cos α − v²/R ≤ n_min refuses the
  # preset, n_min = 2 m/s² (paper Sec. V-D, R = 35 m ladder; g cos α on a tabletop is far
  # above).
  dart_s:
    description: DART-S, joint rule (outcome evidence and interval screen), then DART
    action: selector
    airborne: dart
    speed_gate: false
    params:
      selector: {variant: joint, delta_angle_deg: 0.5, delta_speed_mps: 0.2, n_min_mps2: 2.0}
  # The DART speed gate (paper Sec. III-C, Table I): at the latch, pass / reshape / refuse
  # from params.gate_table, which the pipeline embeds from the study's calibration
  # (calibrated_by, its gate.parquet: the rows of the condition's class and exact angle).
  dart_gated:
    description: DART with its speed gate (pass / reshape / refuse at the latch), neutral ground action
    action: neutral
    airborne: dart
    speed_gate: true
  dart_s_gated:
    description: DART-S joint behind the DART speed gate (a refusal stops before the selector is asked)
    action: selector
    airborne: dart
    speed_gate: true
    params:
      selector: {variant: joint, delta_angle_deg: 0.5, delta_speed_mps: 0.2, n_min_mps2: 2.0}
  dart_s_outcome_only:
    description: DART-S factorial arm, outcome evidence only (no reachability screen)
    action: selector
    airborne: dart
    speed_gate: false
    params:
      selector: {variant: outcome_only, delta_angle_deg: 0.5, delta_speed_mps: 0.2,
                 n_min_mps2: 2.0}
  dart_s_budget_only:
    description: DART-S factorial arm, interval screen crediting only the wheel-budget shift
    action: selector
    airborne: dart
    speed_gate: false
    params:
      selector: {variant: budget_only, delta_angle_deg: 0.5, delta_speed_mps: 0.2,
                 n_min_mps2: 2.0}
  dart_s_state_only:
    description: DART-S factorial arm, interval screen crediting only the attitude shift
    action: selector
    airborne: dart
    speed_gate: false
    params:
      selector: {variant: state_only, delta_angle_deg: 0.5, delta_speed_mps: 0.2,
                 n_min_mps2: 2.0}
