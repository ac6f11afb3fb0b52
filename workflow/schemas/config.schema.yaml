$schema: "https://json-schema.org/draft/2020-12/schema"
title: workflow configuration (workflow/config.yaml, overridable with --config)
type: object
additionalProperties: false
required: [protocol_profile]
properties:
  protocol_profile:
    type: string
    pattern: "^[a-z][a-z0-9_]*$"
    description: protocol/profiles/<name>.yaml to run (ci, default; full later)
