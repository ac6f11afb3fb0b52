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
      n_resamples:
        type: integer
        minimum: 100
        maximum: 1000000
        description: >
          B, bootstrap replicates per contrast; at most 10^6 (500 times the protocol's
          2000) because every contrast holds its B replicates in one float array (8 MB at
          10^6; 10^12 would ask for 7.3 TiB) and draws B resamples in chunks
      seed: {type: integer, minimum: 0}
  timebase_rtol:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
    description: "allowed |dt_eff - control period| / control period over the ballistic phase"
