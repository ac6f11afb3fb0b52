$schema: "https://json-schema.org/draft/2020-12/schema"
title: workflow configuration (workflow/config.yaml, overridable with --config)
type: object
additionalProperties: false
required: [protocol_profile, protocol_dir]
properties:
  protocol_profile:
    type: string
    pattern: "^[a-z][a-z0-9_]*$"
    description: <protocol_dir>/profiles/<name>.yaml to run (default, full; ci in tests/protocol)
  protocol_dir:
    type: string
    description: >
      the protocol directory: profiles/, studies/, claims/, the shared files and
      prereg.lock (protocol for the paper's studies, tests/protocol for the ci profile)
