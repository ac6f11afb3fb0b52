$schema: "https://json-schema.org/draft/2020-12/schema"
title: analysis parameters (protocol/analysis.yaml)
type: object
additionalProperties: false
required: [alpha, bootstrap, timebase_rtol]
properties:
  alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  bootstrap:
    type: object
    additionalProperties: false
    required: [n_resamples, seed]
    properties:
      n_resamples: {type: integer, minimum: 100}
      seed: {type: integer, minimum: 0}
  timebase_rtol:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
    description: "allowed |dt_eff - control period| / control period over the ballistic phase"
