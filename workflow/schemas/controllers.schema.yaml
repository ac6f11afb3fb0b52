$schema: "https://json-schema.org/draft/2020-12/schema"
title: named controllers (protocol/controllers.yaml)
description: >
  Controllers the study arms refer to by name; each is the `controller` mapping of a
  run spec (docs/interfaces.md, run spec).
type: object
additionalProperties: false
required: [controllers]
properties:
  controllers:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [description, action, airborne, speed_gate]
      properties:
        description: {type: string, minLength: 1}
        action:
          enum: [neutral, static, timed, torque_bias, nose_down, selector]
          description: ground action; `selector` is DART-S (docs/selector.md, selector in the run loop)
        airborne: {enum: [none, dart, dart_unguarded]}
        speed_gate: {type: boolean}
        params: {$ref: "#/$defs/params"}
      if: {properties: {action: {const: selector}}}
      then:
        required: [params]
        properties:
          airborne:
            enum: [dart, dart_unguarded]
            description: the selector abstains to DART, so it needs the DART airborne law
          params: {required: [selector]}
$defs:
  number_ge0: {type: number, minimum: 0}
  pos: {type: number, exclusiveMinimum: 0}
  command: {type: number, minimum: -1, maximum: 1}
  corners:
    type: array
    description: one element command per corner (fl fr rl rr), each in [-1, 1]
    items: {$ref: "#/$defs/command"}
    minItems: 4
    maxItems: 4
  corners_or_null:
    description: >
      corners, or null (a type list rather than oneOf, so that an error names the bad
      element, e.g. landing_u[3])
    type: [array, "null"]
    items: {$ref: "#/$defs/command"}
    minItems: 4
    maxItems: 4
  params:
    type: object
    additionalProperties: false
    description: >
      controller.params of a run spec. sim.spec merges them over vehicle.yaml
      controller_defaults and accepts exactly those keys, with these types and bounds (the
      same as vehicle.schema.yaml controller_defaults), for every ground action and
      airborne law (a key the action does not read has no effect), and `selector` for a
      selector controller only (pipeline.protocol.rules). `gate_table` is named so that
      the rules refuse it with their reason (the pipeline embeds it from the calibration).
      An arm's or an audit's params, deep-merged over the controller's, must satisfy this
      schema as well (pipeline.protocol.controller_params).
    properties:
      preset_u: {$ref: "#/$defs/corners", description: the static preset's element command}
      preset_scale: {type: number, minimum: 0, maximum: 1, description: scales preset_u}
      t_lead_s: {$ref: "#/$defs/number_ge0", description: timed preset lead before the lip (s)}
      t_act_s:
        description: latch lead time of the arm (s); null uses vehicle.yaml approach.t_act_s
        type: [number, "null"]
        exclusiveMinimum: 0
      t_pulse_s: {$ref: "#/$defs/pos", description: timed preset release pulse (s)}
      gamma_release: {type: number, minimum: 0, maximum: 1}
      torque_split_front: {type: number, minimum: 0, maximum: 1, description: front drive share}
      throttle_cut_m: {$ref: "#/$defs/number_ge0", description: pre-lip zero-throttle distance (m)}
      airborne_u:
        $ref: "#/$defs/corners_or_null"
        description: element command after liftoff; null holds the ground one
      landing_u:
        $ref: "#/$defs/corners_or_null"
        description: landing-end element command from the apex through P2; null none
      dart_gain_nm_per_radps: {$ref: "#/$defs/pos", description: DART gain K per wheel}
      dart_t_min_s: {$ref: "#/$defs/pos"}
      gate_table: {description: refused by pipeline.protocol.rules (embedded by the pipeline)}
      selector: {$ref: "#/$defs/selector"}
  radius:
    type: object
    additionalProperties: false
    description: support radius per preset id, normalised (angle/angle_scale, speed/speed_scale)
    properties:
      static: {$ref: "#/$defs/number_ge0"}
      timed: {$ref: "#/$defs/number_ge0"}
  selector:
    type: object
    additionalProperties: false
    description: >
      controller.params.selector of a run spec without the keys the pipeline fills in
      (profile_class and the embedded calmap, outcome and baseline tables of the study's
      calibration); sim.spec validates the completed mapping (docs/selector.md, selector in the run loop).
    required: [variant, delta_angle_deg, delta_speed_mps, n_min_mps2]
    properties:
      variant: {enum: [joint, outcome_only, budget_only, state_only, forced_preset, fallback]}
      delta_angle_deg: {$ref: "#/$defs/number_ge0", description: "δα, angle uncertainty (deg)"}
      delta_speed_mps: {$ref: "#/$defs/number_ge0", description: "δv, speed uncertainty (m/s)"}
      n_min_mps2: {type: number, description: "n(v) safeguard threshold (m/s²)"}
      candidates:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [static, timed]}
      forced_action: {enum: [static, timed]}
      theta_half_deg: {$ref: "#/$defs/number_ge0"}
      omega_half_degps: {$ref: "#/$defs/number_ge0"}
      angle_estimate_offset_deg: {type: number}
      speed_estimate_offset_mps: {type: number}
      support:
        type: object
        additionalProperties: false
        properties:
          angle_scale_deg: {type: number, exclusiveMinimum: 0}
          speed_scale_mps: {type: number, exclusiveMinimum: 0}
          idw_power: {type: number, exclusiveMinimum: 0}
          calmap_radius: {$ref: "#/$defs/radius"}
          outcome_radius: {$ref: "#/$defs/radius"}
      baseline_support:
        type: object
        additionalProperties: false
        properties:
          angle_tol_deg: {$ref: "#/$defs/number_ge0"}
          speed_tol_mps: {$ref: "#/$defs/number_ge0"}
