$schema: "https://json-schema.org/draft/2020-12/schema"
title: claim family (protocol/claims/<family>.yaml)
description: >
  A family of contrasts within one study (study), or across studies (studies: every
  contrast has terms); Holm is applied within the family. Each contrast becomes a
  contrast spec of docs/interfaces.md.
type: object
additionalProperties: false
required: [family, description, contrasts]
oneOf:
  - required: [study]
    properties: {studies: {$ref: "#/$defs/one_or_many_studies"}}
  - required: [studies]
    properties: {study: {$ref: "#/$defs/one_or_many_studies"}}
$defs:
  id: {type: string, pattern: "^[a-z][a-z0-9_]*$", maxLength: 64}
  not_both:
    not: {}
    description: a contrast gives either arm_a and arm_b or weights, not both
  one_or_many:
    not: {}
    description: a contrast gives either condition or conditions, not both
  arms_across:
    not: {}
    description: a condition-weighted contrast takes arm_a and arm_b, not weights
  in_terms:
    not: {}
    description: >-
      a cross-study contrast gives study, condition and arms in each of its terms, not
      beside them
  one_or_many_studies:
    not: {}
    description: a family names either study (one study) or studies (across studies), not both
  arm_weight:
    type: number
    not: {const: 0}
    description: a weight must be nonzero; leave the arm out
  condition_weight:
    type: number
    not: {const: 0}
    description: a weight must be nonzero; leave the condition out
  term_weight:
    type: number
    not: {const: 0}
    description: a weight must be nonzero; leave the term out
properties:
  family: {$ref: "#/$defs/id", description: equals the file name}
  description: {type: string, minLength: 1}
  study: {$ref: "#/$defs/id", description: the study of every contrast of the family}
  studies:
    description: >
      a cross-study family: the studies its contrasts' terms draw on (at least two, each
      used by a term; pipeline/protocol/rules/families.py)
    type: array
    minItems: 2
    uniqueItems: true
    items: {$ref: "#/$defs/id"}
  contrasts:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, status, endpoint, alternative, gates]
      description: >
        Four kinds. At one condition: arm_a and arm_b (effect arm_a - arm_b) or weights
        (effect sum of w * arm over the arms of one pair). Across conditions: conditions
        (condition -> weight) with arm_a and arm_b (effect sum of w_c * (arm_a - arm_b)
        effect of condition c). Across studies (a family with studies): terms, each a
        study, condition, arm pair and weight (effect sum of w_t * (arm_a_t - arm_b_t)
        effect of term t). pipeline/protocol/rules/families.py checks that the arms and conditions are
        those of the study (of each term's study) and that the weights sum to zero.
      oneOf:
        - required: [condition, arm_a, arm_b]
          properties: {weights: {$ref: "#/$defs/not_both"},
                       conditions: {$ref: "#/$defs/one_or_many"},
                       terms: {$ref: "#/$defs/in_terms"}}
        - required: [condition, weights]
          properties: {arm_a: {$ref: "#/$defs/not_both"}, arm_b: {$ref: "#/$defs/not_both"},
                       conditions: {$ref: "#/$defs/one_or_many"},
                       terms: {$ref: "#/$defs/in_terms"}}
        - required: [conditions, arm_a, arm_b]
          properties: {condition: {$ref: "#/$defs/one_or_many"},
                       weights: {$ref: "#/$defs/arms_across"},
                       terms: {$ref: "#/$defs/in_terms"}}
        - required: [terms]
          properties: {condition: {$ref: "#/$defs/in_terms"},
                       conditions: {$ref: "#/$defs/in_terms"},
                       arm_a: {$ref: "#/$defs/in_terms"}, arm_b: {$ref: "#/$defs/in_terms"},
                       weights: {$ref: "#/$defs/in_terms"}}
      properties:
        id: {$ref: "#/$defs/id"}
        status: {enum: [confirmatory, descriptive]}
        condition: {$ref: "#/$defs/id"}
        arm_a: {$ref: "#/$defs/id"}
        arm_b: {$ref: "#/$defs/id"}
        weights:
          description: arm id -> nonzero coefficient; the pair difference is sum of w * y
          type: object
          minProperties: 2
          propertyNames: {$ref: "#/$defs/id"}
          additionalProperties: {$ref: "#/$defs/arm_weight"}
        conditions:
          description: >
            condition id -> nonzero coefficient (a contrast across conditions of the study,
            summing to zero); the effect is sum of w_c * (arm_a - arm_b effect at c)
          type: object
          minProperties: 2
          propertyNames: {$ref: "#/$defs/id"}
          additionalProperties: {$ref: "#/$defs/condition_weight"}
        terms:
          description: >
            a cross-study contrast: the terms t (at least two, over at least two studies,
            one per (study, condition), weights summing to zero); the effect is sum of
            w_t * (arm_a - arm_b effect of condition in study); one endpoint for all terms
          type: array
          minItems: 2
          items:
            type: object
            additionalProperties: false
            required: [study, condition, arm_a, arm_b, weight]
            properties:
              study: {$ref: "#/$defs/id", description: one of the family's studies}
              condition: {$ref: "#/$defs/id", description: a fixed condition of that study}
              arm_a: {$ref: "#/$defs/id"}
              arm_b: {$ref: "#/$defs/id"}
              weight: {$ref: "#/$defs/term_weight"}
        endpoint:
          description: a run-table column (docs/interfaces.md, run table)
          enum: [liftoff, first_contact_ok, post_touchdown_ok, window_complete, tumble,
                 first_contact_pitch_rad, first_contact_roll_rad, first_contact_t_s,
                 flight_time_s, takeoff_v_mps, takeoff_pitch_rad, takeoff_pitch_rate_radps,
                 takeoff_wheel_speed_mean_radps, takeoff_wheel_speed_radps_fl,
                 takeoff_wheel_speed_radps_fr, takeoff_wheel_speed_radps_rl,
                 takeoff_wheel_speed_radps_rr, peak_decel_g, peak_decel_cfc10_g,
                 max_abs_wheel_speed_radps, liftoff_window_s, max_abs_roll_post_rad,
                 preset_done_before_fillet,
                 entry_speed_mps]
        alternative: {enum: [two-sided, greater, less]}
        gates:
          description: a gate set in protocol/gates.yaml
          $ref: "#/$defs/id"
