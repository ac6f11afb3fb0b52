$schema: "https://json-schema.org/draft/2020-12/schema"
title: named controllers (protocol/controllers.yaml)
description: >
  Controllers the study arms refer to by name; each is the `controller` mapping of a
  run spec (docs/interfaces.md section 1).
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
          enum: [neutral, static, timed, torque_bias, nose_down]
          description: ground action; the DART-S selector is not available yet
        airborne: {enum: [none, dart, dart_unguarded]}
        speed_gate: {type: boolean}
        params: {type: object}
