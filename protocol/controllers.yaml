# Named controllers (the run spec's `controller`, docs/interfaces.md §1), schema
# controllers.schema.yaml. params are merged over vehicle.yaml controller_defaults by sim;
# an arm may override params. The DART-S selector is not available yet.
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
