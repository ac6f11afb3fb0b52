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
        params:
          type: object
          properties:
            selector: {$ref: "#/$defs/selector"}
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
