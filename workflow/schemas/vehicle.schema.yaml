# JSON Schema (draft 2020-12) for protocol/vehicle.yaml (paper Sec. IV, Table I). sim.vehicle
# applies the same bounds when it builds the vehicle; docs/platform.md explains the values.
$schema: https://json-schema.org/draft/2020-12/schema
title: DART-S vehicle
type: object
additionalProperties: false
required: [mass, inertia, geometry, suspension, drivetrain, physics, contact, approach, run,
           controller_defaults]
$defs:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  command: {type: number, minimum: -1, maximum: 1}
  corners:
    type: array
    items: {$ref: "#/$defs/command"}
    minItems: 4
    maxItems: 4
properties:
  mass:
    type: object
    additionalProperties: false
    required: [chassis_kg, hub_kg, wheel_kg, scale]
    properties:
      chassis_kg: {$ref: "#/$defs/pos"}
      hub_kg: {$ref: "#/$defs/pos"}
      wheel_kg: {$ref: "#/$defs/pos"}
      scale: {type: number, minimum: 0.5, maximum: 1.5}
  inertia:
    type: object
    additionalProperties: false
    required: [pitch_total_kgm2, chassis_roll_kgm2, chassis_yaw_kgm2, wheel_spin_kgm2,
               wheel_transverse_kgm2, hub_kgm2]
    properties:
      pitch_total_kgm2: {$ref: "#/$defs/pos"}
      chassis_roll_kgm2: {$ref: "#/$defs/pos"}
      chassis_yaw_kgm2: {$ref: "#/$defs/pos"}
      wheel_spin_kgm2: {$ref: "#/$defs/pos"}
      wheel_transverse_kgm2: {$ref: "#/$defs/pos"}
      hub_kgm2: {$ref: "#/$defs/pos"}
  geometry:
    type: object
    additionalProperties: false
    required: [wheelbase_m, track_m, wheel_radius_m, com_height_static_m, cog_forward_m,
               chassis_box_m, chassis_box_offset_z_m]
    properties:
      wheelbase_m: {$ref: "#/$defs/pos"}
      track_m: {$ref: "#/$defs/pos"}
      wheel_radius_m: {$ref: "#/$defs/pos"}
      com_height_static_m: {$ref: "#/$defs/pos"}
      cog_forward_m: {type: number, minimum: -0.5, maximum: 0.5}
      chassis_box_m:
        type: array
        items: {$ref: "#/$defs/pos"}
        minItems: 3
        maxItems: 3
      chassis_box_offset_z_m: {type: number}
  suspension:
    type: object
    additionalProperties: false
    required: [spring_rate_npm, damper_rate_nspm, element_length_m, stroke_ratio,
               motion_ratio, progressive_coeff, slew_per_s, travel_bump_m, travel_droop_m,
               stop_zone_m, stop_coeff_npm2, stop_damping_nspm, limit_force_n]
    properties:
      spring_rate_npm: {$ref: "#/$defs/pos"}
      damper_rate_nspm: {$ref: "#/$defs/nonneg"}
      element_length_m: {$ref: "#/$defs/pos"}
      stroke_ratio: {type: number, exclusiveMinimum: 0, maximum: 0.25}
      motion_ratio: {$ref: "#/$defs/pos"}
      progressive_coeff: {type: number}
      slew_per_s: {$ref: "#/$defs/pos"}
      travel_bump_m: {type: number, maximum: -0.01}
      travel_droop_m: {type: number, minimum: 0.01}
      stop_zone_m: {$ref: "#/$defs/pos"}
      stop_coeff_npm2: {$ref: "#/$defs/nonneg"}
      stop_damping_nspm: {$ref: "#/$defs/nonneg"}
      stop_rebound_damping:
        description: >
          optional, default 1 (sim.vehicle.OPTIONAL_SUSPENSION): the fraction of the
          bump-stop damping acting in rebound; 0 is a compression-only (hydraulic) stop
        type: number
        minimum: 0
        maximum: 1
      damper_rebound_ratio:
        description: >
          optional, default 1 (sim.vehicle.OPTIONAL_SUSPENSION): rebound:compression damping
          ratio at the same mean rate
        type: number
        exclusiveMinimum: 0
      limit_force_n: {$ref: "#/$defs/pos"}
  drivetrain:
    type: object
    additionalProperties: false
    required: [drive_torque_max_nm, brake_torque_max_nm, airborne_torque_max_nm,
               spin_guard_radps, certification_envelope_radps, hard_limit_radps]
    properties:
      drive_torque_max_nm: {$ref: "#/$defs/pos"}
      brake_torque_max_nm: {$ref: "#/$defs/pos"}
      airborne_torque_max_nm: {$ref: "#/$defs/pos"}
      spin_guard_radps: {$ref: "#/$defs/pos"}
      certification_envelope_radps: {$ref: "#/$defs/pos"}
      hard_limit_radps: {$ref: "#/$defs/pos"}
  physics:
    type: object
    additionalProperties: false
    required: [aero, wheel_drag, motor, tyre]
    properties:
      aero:
        type: object
        additionalProperties: false
        required: [enabled, air_density_kgpm3, drag_area_x_m2, drag_area_y_m2, drag_area_z_m2,
                   centre_of_pressure_x_m]
        properties:
          enabled: {type: boolean}
          air_density_kgpm3: {$ref: "#/$defs/pos"}
          drag_area_x_m2: {$ref: "#/$defs/nonneg"}
          drag_area_y_m2: {$ref: "#/$defs/nonneg"}
          drag_area_z_m2: {$ref: "#/$defs/nonneg"}
          centre_of_pressure_x_m: {type: number, minimum: -2, maximum: 2}
      wheel_drag:
        type: object
        additionalProperties: false
        required: [enabled, coulomb_nm, viscous_nms, smoothing_radps]
        properties:
          enabled: {type: boolean}
          coulomb_nm: {$ref: "#/$defs/nonneg"}
          viscous_nms: {$ref: "#/$defs/nonneg"}
          smoothing_radps: {$ref: "#/$defs/pos"}
      motor:
        type: object
        additionalProperties: false
        required: [enabled, peak_torque_nm, peak_power_w]
        properties:
          enabled: {type: boolean}
          peak_torque_nm: {$ref: "#/$defs/pos"}
          peak_power_w: {$ref: "#/$defs/pos"}
      tyre:
        type: object
        additionalProperties: false
        required: [enabled, stiffness_npm, progressive_npm2, damping_nspm,
                   bottoming_deflection_m,
                   longitudinal_stiffness_npm, lateral_stiffness_npm, tangential_damping_nspm]
        properties:
          enabled: {type: boolean}
          stiffness_npm: {$ref: "#/$defs/pos"}
          progressive_npm2: {$ref: "#/$defs/nonneg"}
          damping_nspm: {$ref: "#/$defs/nonneg"}
          bottoming_deflection_m: {$ref: "#/$defs/pos"}
          longitudinal_stiffness_npm: {$ref: "#/$defs/pos"}
          lateral_stiffness_npm: {$ref: "#/$defs/pos"}
          tangential_damping_nspm: {$ref: "#/$defs/nonneg"}
  contact:
    type: object
    additionalProperties: false
    required: [friction]
    properties:
      friction: {$ref: "#/$defs/pos"}
  approach:
    type: object
    additionalProperties: false
    required: [speed_gain_nm_per_mps, t_act_s, a_brake_stop_mps2, a_brake_shape_mps2,
               d_margin_m, settle_s, stop_speed_mps, stop_hold_s]
    properties:
      speed_gain_nm_per_mps: {$ref: "#/$defs/pos"}
      t_act_s: {$ref: "#/$defs/pos"}
      a_brake_stop_mps2: {$ref: "#/$defs/pos"}
      a_brake_shape_mps2: {$ref: "#/$defs/pos"}
      d_margin_m: {$ref: "#/$defs/nonneg"}
      settle_s:
        description: >
          a run starts this long (at its target speed) before its latch point, so that the
          placement transient has decayed (sim.spec.start_x)
        $ref: "#/$defs/pos"
      stop_speed_mps: {$ref: "#/$defs/pos"}
      stop_hold_s: {$ref: "#/$defs/pos"}
  run:
    type: object
    additionalProperties: false
    required: [control_dt_s, liftoff_steps, post_contact_window_s]
    properties:
      control_dt_s: {const: 0.01}
      liftoff_steps: {type: integer, minimum: 1}
      post_contact_window_s: {$ref: "#/$defs/pos"}
  controller_defaults:
    type: object
    additionalProperties: false
    required: [preset_u, preset_scale, t_lead_s, t_act_s, t_pulse_s, gamma_release,
               torque_split_front, throttle_cut_m, airborne_u, landing_u,
               dart_gain_nm_per_radps, dart_t_min_s, gate_table]
    properties:
      preset_u: {$ref: "#/$defs/corners"}
      preset_scale: {type: number, minimum: 0, maximum: 1}
      t_lead_s: {$ref: "#/$defs/nonneg"}
      t_act_s:
        description: >
          latch lead time of an arm (paper Sec. III-C, d_latch = max(v t_act, ...));
          null uses approach.t_act_s, a number lets two arms of one pair differ in lead
        oneOf: [{type: "null"}, {$ref: "#/$defs/pos"}]
      t_pulse_s: {$ref: "#/$defs/pos"}
      gamma_release: {type: number, minimum: 0, maximum: 1}
      torque_split_front: {type: number, minimum: 0, maximum: 1}
      throttle_cut_m: {$ref: "#/$defs/nonneg"}
      airborne_u:
        oneOf: [{type: "null"}, {$ref: "#/$defs/corners"}]
      landing_u:
        description: >
          landing-end element command (fl fr rl rr), applied from the apex of the flight
          through P2 in place of airborne_u (docs/platform.md); null: no landing command
        oneOf: [{type: "null"}, {$ref: "#/$defs/corners"}]
      dart_gain_nm_per_radps: {$ref: "#/$defs/pos"}
      dart_t_min_s: {$ref: "#/$defs/pos"}
      gate_table:
        oneOf:
          - {type: "null"}
          - type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [entry_speed_mps, feasible]
              properties:
                entry_speed_mps: {$ref: "#/$defs/nonneg"}
                feasible: {type: boolean}
