$schema: "https://json-schema.org/draft/2020-12/schema"
title: nuisance models (protocol/noise.yaml)
description: >
  Each model gives a distribution for every nuisance variable of docs/interfaces.md, run spec. Session-level values are drawn once per session, pair-level values once
  per paired repetition and shared by every arm of the pair.
type: object
additionalProperties: false
required: [models]
$defs:
  dist:
    oneOf:
      - type: object
        additionalProperties: false
        required: [dist, value]
        properties:
          dist: {const: constant}
          value: {type: number}
      - type: object
        additionalProperties: false
        required: [dist, mean, sd]
        properties:
          dist: {const: normal}
          mean: {type: number}
          sd: {type: number, minimum: 0}
      - type: object
        additionalProperties: false
        required: [dist, low, high]
        properties:
          dist: {const: uniform}
          low: {type: number}
          high: {type: number}
properties:
  models:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [description, session, pair]
      properties:
        description: {type: string, minLength: 1}
        session:
          type: object
          additionalProperties: false
          required: [friction_scale, damper_scale, mass_offset_kg, speed_bias_mps]
          properties:
            friction_scale: {$ref: "#/$defs/dist"}
            damper_scale: {$ref: "#/$defs/dist"}
            mass_offset_kg: {$ref: "#/$defs/dist"}
            speed_bias_mps: {$ref: "#/$defs/dist"}
        pair:
          type: object
          additionalProperties: false
          required: [entry_speed_offset_mps, start_offset_m]
          properties:
            entry_speed_offset_mps: {$ref: "#/$defs/dist"}
            start_offset_m: {$ref: "#/$defs/dist"}
