$schema: "https://json-schema.org/draft/2020-12/schema"
title: headline claims of the paper (protocol/paper.yaml)
description: >
  Each headline claim of the paper (Sec. V, Table I, Figs. 3-6) with the paper's numbers,
  the contrasts of this protocol that test it (none: not tested by any profile yet) or a
  descriptive summary the report computes. The report gives each claim a verdict
  (pipeline/report/sections/claims.py). A claim with a summary lists no contrasts.
type: object
additionalProperties: false
required: [claims]
$defs:
  id: {type: string, pattern: "^[a-z][a-z0-9_]*$", maxLength: 64}
  text: {type: string, minLength: 1}
properties:
  claims:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, section, claim, paper, contrasts]
      properties:
        id: {$ref: "#/$defs/id"}
        section: {$ref: "#/$defs/text", description: "where the paper states it, e.g. Sec. V-A, Fig. 5(a)"}
        claim: {$ref: "#/$defs/text"}
        paper: {$ref: "#/$defs/text", description: the paper's numbers}
        contrasts:
          description: contrast ids (protocol/claims/*.yaml) that test the claim
          type: array
          uniqueItems: true
          items: {$ref: "#/$defs/id"}
        located_contrasts:
          description: >
            contrast ids that test the claim at a located condition (stage 2 of boundary
            location, docs/protocol.md, located conditions) rather than at the paper's own condition
          type: array
          uniqueItems: true
          items: {$ref: "#/$defs/id"}
        expected_sign:
          description: the paper's sign of the effect (arm_a - arm_b, or the weighted sum) of the listed contrasts
          enum: [-1, 1]
        relative_endpoints:
          description: >
            endpoints of the listed two-arm contrasts whose effects the report also gives
            relative to the arm-B (reference) mean, effect / mean_b, where the paper states
            the change as a percent (pipeline/report/sections/claims.py)
          type: array
          uniqueItems: true
          minItems: 1
          items: {$ref: "#/$defs/id"}
        summary:
          description: a descriptive quantity the report computes instead of a contrast
          oneOf:
            - type: object
              additionalProperties: false
              required: [kind, quantity, controllers]
              properties:
                kind: {const: static_authority}
                quantity: {enum: [ride_height_change_cm, pitch_change_deg]}
                controllers:
                  type: array
                  minItems: 1
                  items: {$ref: "#/$defs/id"}
            - type: object
              additionalProperties: false
              required: [kind, airborne]
              properties:
                kind: {const: hard_limit_audit}
                airborne:
                  description: airborne laws (controllers.yaml `airborne`) whose runs count
                  type: array
                  minItems: 1
                  items: {enum: [none, dart, dart_unguarded]}
            - type: object
              additionalProperties: false
              required: [kind]
              description: >
                the speed gate's decisions, refusal stops (stop margin) and presets
                prepared before the fillet per condition and speed-gated arm
                (pipeline/report/sections/execution.py)
              properties:
                kind: {const: selector_execution}
            - type: object
              additionalProperties: false
              required: [kind]
              properties:
                kind:
                  const: branch_fidelity
                  description: >
                    the selector branch-fidelity audits of the profile's calibration
                    studies (calibration.branch_fidelity; pipeline/audits/branch_fidelity.py)
      if: {required: [summary]}
      then: {properties: {contrasts: {maxItems: 0}}}
