# JSON Schema (draft 2020-12) for protocol/terrain.yaml (paper Sec. IV, Fig. 2b). Each profile is a fully
# resolved run-spec `terrain:` mapping (docs/interfaces.md, run spec); sim.spec adds the geometric
# rule the schema cannot express: R_f (1 - cos a) (+ kicker lip rise) < rise_m.
$schema: https://json-schema.org/draft/2020-12/schema
title: DART-S terrain profiles
type: object
additionalProperties: false
required: [mesh, profiles]
$defs:
  pos: {type: number, exclusiveMinimum: 0}
  washboard:
    description: >
      null, or the bumps before the fillet (a type list rather than oneOf, so that an
      error names the bad key)
    type: [object, "null"]
    additionalProperties: false
    required: [amplitude_m, wavelength_m, count]
    properties:
      amplitude_m: {$ref: "#/$defs/pos"}
      wavelength_m: {$ref: "#/$defs/pos"}
      count:
        type: integer
        minimum: 1
        maximum: 1000
        description: >
          bumps; at most 1000 (the one washboard has 8) because sim.terrain builds
          count x washboard_points_per_wavelength mesh points in memory
  flat:
    type: object
    additionalProperties: false
    required: [profile]
    properties:
      profile: {const: flat}
      angle_deg: {type: "null"}
      rise_m: {type: "null"}
      fillet_radius_m: {type: "null"}
      lip_radius_m: {type: "null"}
      lip_arc_m: {type: "null"}
      gap_m: {type: "null"}
      washboard: {type: "null"}
  ramp:
    type: object
    additionalProperties: false
    required: [profile, angle_deg, rise_m, fillet_radius_m, lip_radius_m, lip_arc_m,
               gap_m, washboard]
    properties:
      profile: {enum: [tabletop, kicker]}
      angle_deg: {type: number, exclusiveMinimum: 0, maximum: 60}
      rise_m: {$ref: "#/$defs/pos"}
      fillet_radius_m: {$ref: "#/$defs/pos"}
      lip_radius_m: {oneOf: [{type: "null"}, {$ref: "#/$defs/pos"}]}
      lip_arc_m: {oneOf: [{type: "null"}, {$ref: "#/$defs/pos"}]}
      gap_m: {type: number, minimum: 0}
      washboard: {$ref: "#/$defs/washboard"}
    if: {properties: {profile: {const: kicker}}}
    then:
      properties:
        lip_radius_m: {$ref: "#/$defs/pos"}
        lip_arc_m: {$ref: "#/$defs/pos"}
    else:
      properties:
        lip_radius_m: {type: "null"}
        lip_arc_m: {type: "null"}
properties:
  mesh:
    type: object
    additionalProperties: false
    required: [facet_deg, width_m, washboard_points_per_wavelength]
    properties:
      facet_deg: {type: number, minimum: 0.25, maximum: 0.5}
      width_m: {$ref: "#/$defs/pos"}
      washboard_points_per_wavelength:
        type: integer
        minimum: 4
        maximum: 256
        description: >
          mesh points per washboard bump; at most 256 (16 today) because sim.terrain builds
          count x this many mesh points (at most 256 000 with count <= 1000)
  profiles:
    type: object
    minProperties: 1
    additionalProperties:
      oneOf: [{$ref: "#/$defs/flat"}, {$ref: "#/$defs/ramp"}]
