$schema: "https://json-schema.org/draft/2020-12/schema"
title: endpoint parameters (protocol/endpoints.yaml)
description: >
  Thresholds of the success criteria and audits (paper Sec. IV; docs/statistics.md,
  endpoints). Together with
  analysis.yaml timebase_rtol they are passed verbatim as the params of
  analysis.endpoints.run_endpoints (fields of analysis.endpoints.EndpointParams).
type: object
additionalProperties: false
required: [pitch_bound_deg, roll_bound_deg, tumble_pitch_deg, tumble_roll_deg, window_s,
           control_period_s, liftoff_steps, min_ballistic_steps, g_mps2, cfc,
           envelope_radps, guard_radps, hard_limit_radps]
properties:
  pitch_bound_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
  roll_bound_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
  tumble_pitch_deg: {type: number, exclusiveMinimum: 0, maximum: 180}
  tumble_roll_deg: {type: number, exclusiveMinimum: 0, maximum: 180}
  window_s: {type: number, exclusiveMinimum: 0}
  control_period_s: {type: number, exclusiveMinimum: 0}
  liftoff_steps: {type: integer, minimum: 1}
  min_ballistic_steps: {type: integer, minimum: 1}
  g_mps2: {type: number, exclusiveMinimum: 0}
  cfc: {type: number, exclusiveMinimum: 0}
  envelope_radps: {type: number, exclusiveMinimum: 0}
  guard_radps: {type: number, exclusiveMinimum: 0}
  hard_limit_radps: {type: number, exclusiveMinimum: 0}
