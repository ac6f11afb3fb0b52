$schema: "https://json-schema.org/draft/2020-12/schema"
title: study (protocol/studies/<id>.yaml)
description: >
  One study: conditions x arms, run in S sessions of R paired repetitions. Every arm
  runs once in every paired repetition, in a seeded random order.
type: object
additionalProperties: false
required: [study, description, seed, noise, sessions, pairs_per_session, timeout_s,
           physics_dt_s, conditions, arms]
$defs:
  id: {type: string, pattern: "^[a-z][a-z0-9_]*$", maxLength: 48}
  error_grid:
    type: array
    minItems: 1
    uniqueItems: true
    maxItems: 101
    description: >
      at most 101 values: the audit queries every calibration point at every (angle, speed)
      pair of its two grids, so 101 x 101 caps it near 10^4 queries per point (the largest
      grid has 15 values)
    items: {type: number, minimum: -100, maximum: 100}
properties:
  study:
    allOf:
      - $ref: "#/$defs/id"
      - not: {enum: [traces, sessions, specs, logs, protocol, report, replays, cross_study]}
    description: equals the file name; not a name reserved by results/
  description: {type: string, minLength: 1}
  seed:
    type: integer
    minimum: 0
    description: study seed, first word of every session's SeedSequence entropy
  noise: {$ref: "#/$defs/id", description: a model in protocol/noise.yaml}
  sessions:
    type: integer
    maximum: 40
    description: >
      S, independent sessions per condition; at most 40 because the exact sign-flip test
      enumerates all 2^S sign vectors and handles S <= 40 (analysis._signflip.MAX_EXACT_S;
      the design check's 2^-S is exact for any S); at least 2 is a rule
      (pipeline.protocol.rules.MIN_SESSIONS, with its reason)
  pairs_per_session:
    type: integer
    maximum: 64
    description: >
      R, paired repetitions per session; at most 64 (20 times the largest study's 3)
      because one session job simulates R x arms runs and holds their session spec and run
      table in memory; at least 1 is a rule (pipeline.protocol.rules.MIN_PAIRS)
  timeout_s:
    type: number
    exclusiveMinimum: 0
    maximum: 120
    description: >
      the longest a run may last (s); at most 120 (4 times the longest study's 30 s, below
      sim.spec's 600) because a run's trace holds one row per 10 ms control step (12 000
      at 120 s) and its physics steps grow with it
  physics_dt_s:
    type: number
    minimum: 0.0001
    maximum: 0.001
    description: >
      physics step (s); the project steps at 1 ms, and finer steps down to 0.1 ms are
      allowed: sim.spec splits the 10 ms control step into at most 100 sub-steps, so
      finer is refused there, and it must divide the control step into a whole number of
      sub-steps (a rule, pipeline.protocol.sanity.check_physics_step)
  vehicle_overrides:
    type: object
    description: deep-merged over protocol/vehicle.yaml for every run of the study
  calibration:
    type: object
    additionalProperties: false
    required: [profile_classes, outcome_rule]
    description: >
      Makes this a calibration study (docs/protocol.md, studies: calibration study): its run table is turned
      into calmap.parquet, outcome.parquet and baseline.parquet. Each condition is one
      calibration point (profile class of its terrain, designed angle, entry speed); the
      arms are the DART arm (neutral ground action) and forced presets, all with DART.
    properties:
      profile_classes:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
        additionalProperties: {$ref: "#/$defs/id"}
        description: >
          terrain profile (protocol/terrain.yaml) -> ramp-profile class, the key of the
          calibration tables; it covers the terrains of this study and of every study it
          calibrates
      outcome_rule:
        type: object
        additionalProperties: false
        required: [min_success_difference, min_preset_rate]
        description: >
          a preset is eligible at a point iff k_preset - k_dart >= min_success_difference
          and k_preset / n_preset >= min_preset_rate (post-touchdown criterion; docs/selector.md,
          outcome table)
        properties:
          min_success_difference: {type: integer}
          min_preset_rate: {type: number, minimum: 0, maximum: 1}
      gate_rule:
        type: object
        additionalProperties: false
        required: [min_success_rate]
        description: >
          Makes the study also yield gate.parquet, the DART speed gate's table (paper Sec.
          III-C; docs/protocol.md, studies: calibration study): a calibration point is feasible iff at least
          min_success_rate of its DART-arm runs land (post-touchdown criterion) and, if
          max_landing_pitch_error_deg is given, first-contact pitch within that many
          degrees of the landing surface's (theta_surf). Both thresholds are ours.
        properties:
          min_success_rate: {type: number, minimum: 0, maximum: 1}
          max_landing_pitch_error_deg: {type: number, exclusiveMinimum: 0}
      perturbation_audit:
        type: object
        additionalProperties: false
        required: [controller, angle_error_deg, speed_error_mps]
        description: >
          Selector perturbation audit (docs/protocol.md, studies: calibration study; paper Sec. V): the
          decision of the named selector, with this study's tables, at every calibration
          point for every (angle error, speed error) of the grid (input-estimate errors,
          estimate minus truth), against the unperturbed decision; selector queries, no
          simulation. Output results/<study>/perturbation.parquet.
        properties:
          controller:
            $ref: "#/$defs/id"
            description: a selector controller in protocol/controllers.yaml (its params.selector)
          params:
            type: object
            description: >
              merged over the controller's params as an arm's params are (e.g. the
              delta_angle_deg / support of the selector study deployed on this calibration);
              not the estimate offsets, which the grid sets
          angle_error_deg: {$ref: "#/$defs/error_grid", description: "angle-estimate errors (deg)"}
          speed_error_mps: {$ref: "#/$defs/error_grid", description: "speed-estimate errors (m/s)"}
      branch_fidelity:
        type: object
        additionalProperties: false
        required: [controller, boundary_inset]
        description: >
          Selector branch-fidelity audit (docs/protocol.md, studies: calibration study; paper Sec. V): the
          decision of the named joint selector, with this study's tables, at a query suite
          placed on the calibration points (interpolation midpoints, the points, and
          boundary queries whose error box crosses a support-box edge), against the branch
          pipeline/audits/branch_spec.py specifies from the tables; selector queries, no
          simulation. Output results/<study>/branch_fidelity.parquet.
        properties:
          controller:
            $ref: "#/$defs/id"
            description: a selector controller in protocol/controllers.yaml (variant joint)
          params:
            type: object
            description: >
              merged over the controller's params as an arm's params are; not the estimate
              offsets, which the query suite sets
          boundary_inset:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            description: >
              a boundary query lies this fraction of the bound (delta_angle_deg or
              delta_speed_mps) inside the support-box edge, so its error box crosses the
              edge by (1 - boundary_inset) x the bound
  boundary:
    type: object
    additionalProperties: false
    required: [baseline_arm, treatment_arm, endpoint, selection]
    description: >
      Makes this a boundary-location scan (stage 1 of boundary location;
      docs/protocol.md, located conditions): each condition is a grid point (designed ramp angle of its
      terrain, entry speed); boundary.parquet holds k/n per arm at every point and the
      point the preregistered selection rule picks, fixed in results/stage2.lock.
    properties:
      baseline_arm: {$ref: "#/$defs/id", description: "arm A, DART (the rule's baseline)"}
      treatment_arm: {$ref: "#/$defs/id", description: "arm B, preset + DART"}
      endpoint: {$ref: "#/$defs/id", description: a binary success endpoint of the run table}
      selection:
        type: object
        required: [kind]
        description: the selection rule (pipeline.boundary.selection.SelectionRule.from_protocol)
  calibrated_by:
    $ref: "#/$defs/id"
    description: >
      the calibration study (of the same profile) whose tables the study's selector arms
      (calmap, outcome, baseline) and speed-gated arms (gate) embed; required exactly when
      the study has an arm whose controller is a selector or has speed_gate true
  conditions:
    type: array
    minItems: 1
    items:
      oneOf:
        - type: object
          additionalProperties: false
          required: [id, terrain, entry_speed_mps]
          properties:
            id: {$ref: "#/$defs/id"}
            terrain: {$ref: "#/$defs/id", description: a profile in protocol/terrain.yaml}
            terrain_overrides:
              type: object
              description: fields replaced in the named terrain profile (angle_deg, rise_m, ...)
            entry_speed_mps: {type: number, minimum: 0, maximum: 25}
        - type: object
          additionalProperties: false
          required: [id, located_from]
          description: >
            a located condition (stage 2, docs/protocol.md, located conditions): it runs at the
            terrain and entry speed of the stage-1 condition that the named boundary
            study's preregistered rule chose, as fixed in results/stage2.lock
          properties:
            id: {$ref: "#/$defs/id"}
            located_from: {$ref: "#/$defs/id", description: a boundary study of the profile}
  arms:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, controller]
      properties:
        id: {$ref: "#/$defs/id"}
        controller: {$ref: "#/$defs/id", description: a controller in protocol/controllers.yaml}
        params:
          type: object
          description: controller parameters merged over the named controller's params
