$schema: "https://json-schema.org/draft/2020-12/schema"
title: integrity gate sets (protocol/gates.yaml)
description: Named gate sets a contrast refers to (docs/interfaces.md, contrast spec).
type: object
additionalProperties: false
required: [gate_sets]
$defs:
  gates:
    type: object
    additionalProperties: false
    required: [speed_match_tol_mps, timebase, loso, hard_limit_221_2, complete_window]
    properties:
      speed_match_tol_mps: {type: number, exclusiveMinimum: 0}
      timebase: {type: boolean}
      loso: {type: boolean}
      hard_limit_125_7: {type: boolean, description: optional, no wheel beyond 125.7 rad/s}
      hard_limit_200: {type: boolean, description: optional, no wheel beyond 200 rad/s}
      hard_limit_221_2: {type: boolean}
      complete_window: {type: boolean}
properties:
  gate_sets:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/gates"}
