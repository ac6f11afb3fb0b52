$schema: "https://json-schema.org/draft/2020-12/schema"
title: platform identification method (protocol/identification/<name>.yaml)
description: >
  What the identification stage fits (free parameters and their ranges), to what (targets
  on baseline conditions), and how (search and check design, seed); docs/identification.md.
  Parameter and quantity ids are those of pipeline/identify (parameters.py, quantities.py),
  checked by pipeline/protocol/rules/identification.py.
type: object
additionalProperties: false
required: [identification, description, seed, parameters, conditions, targets, missing_term, design]
$defs:
  id: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
  count: {type: integer, minimum: 0}
properties:
  identification: {$ref: "#/$defs/id", description: equals the file name}
  description: {type: string, minLength: 1}
  seed: {type: integer, minimum: 0}
  parameters:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, low, high, scale, source]
      properties:
        id: {$ref: "#/$defs/id"}
        low: {type: number}
        high: {type: number}
        scale: {enum: [linear, log]}
        physical_bounds:
          description: >
            both bounds are the parameter's physical limits (a fraction in [0, 1]): a chosen
            value at one is a physical choice, not a range too narrow, so the edge rule of
            the selection does not apply to it
          const: true
        source: {type: string, minLength: 1}
  conditions:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, terrain, entry_speed_mps, controller, timeout_s, noise]
      properties:
        id: {$ref: "#/$defs/id"}
        terrain: {$ref: "#/$defs/id"}
        entry_speed_mps: {type: number, minimum: 0}
        controller: {$ref: "#/$defs/id"}
        timeout_s: {type: number, exclusiveMinimum: 0, maximum: 600}
        noise: {$ref: "#/$defs/id"}
  targets:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, hard, weight, quantity, condition, scale, source]
      anyOf: [{required: [lower]}, {required: [upper]}]
      properties:
        id: {$ref: "#/$defs/id"}
        hard: {type: boolean}
        weight: {type: number, exclusiveMinimum: 0}
        quantity: {$ref: "#/$defs/id"}
        condition: {$ref: "#/$defs/id"}
        reference: {$ref: "#/$defs/id"}
        lower: {type: number}
        upper: {type: number}
        scale: {type: number, exclusiveMinimum: 0}
        source: {type: string, minLength: 1}
        check:
          type: object
          additionalProperties: false
          minProperties: 1
          maxProperties: 1
          properties:
            max_successes: {$ref: "#/$defs/count"}
            min_successes: {$ref: "#/$defs/count"}
            all_runs: {const: true}
  missing_term: {type: number, exclusiveMinimum: 0}
  design:
    type: object
    additionalProperties: false
    required: [sobol, refine, check, edge]
    properties:
      sobol:
        type: object
        additionalProperties: false
        required: [points, batch]
        properties:
          points: {type: integer, minimum: 2, description: a power of two (balanced Sobol)}
          batch: {type: integer, minimum: 1}
      refine:
        type: object
        additionalProperties: false
        required: [rounds, centres, step, min_improvement]
        properties:
          rounds: {$ref: "#/$defs/count"}
          centres: {type: integer, minimum: 1}
          step: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          min_improvement: {type: number, minimum: 0}
      check:
        type: object
        additionalProperties: false
        required: [candidates, sessions, pairs_per_session]
        properties:
          candidates: {type: integer, minimum: 1}
          sessions: {type: integer, minimum: 1}
          pairs_per_session: {type: integer, minimum: 1}
      edge: {type: number, minimum: 0, exclusiveMaximum: 0.5}
