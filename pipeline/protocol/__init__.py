"""The protocol stage: load, validate, freeze and design-check a preregistered profile.

Modules (one concern each):

- ``loader``: parse the profile's closure, validate it, build the ``Protocol`` (its public
  names are re-exported here, with those of ``schemas``);
- ``model``: the typed, frozen objects the protocol is read through (``Study``, ``Arm``,
  ``Condition``, ``Family``, ``Controller``, ...);
- ``schemas``: the JSON Schemas and the validation that names file, field and rule;
- ``strict_yaml``: the YAML parser protocol files are read with (duplicate keys, anchors,
  aliases and non-UTF-8 bytes refused);
- ``sanity``: refusals over a whole parsed document (non-finite numbers, non-string keys,
  non-JSON values) and the physics-step rule;
- ``points``: a condition's design point and calibration point;
- ``selection_rule``: a boundary study's stage-1 selection rule as declared;
- ``lockfile``: reading and writing the prereg and stage-2 locks;
- ``rules``: the semantic rules JSON Schema cannot express (ids, arms, contrasts, ...), a
  package of one module per feature (``common``, ``studies``, ``controllers``,
  ``calibration``, ``audits``, ``selector``, ``boundary``, ``families``, ``replays``,
  ``located_conditions``) whose ``check`` runs them all;
- ``controller_params``: an arm's or audit's params merged over its controller's, checked
  against the params ``sim.spec`` accepts;
- ``located``: located conditions, resolved from the stage-2 lock at load;
- ``canonical``: the canonical JSON form and SHA-256 every hash is taken over;
- ``freeze``: the preregistration lock ``protocol/prereg.lock`` and the protocol stamp;
- ``design``: the design check (every confirmatory contrast can reach alpha);
- ``platform``: vehicle and terrain documents with a study's overrides merged in;
- ``errors``: ``ProtocolError``, the one error a refused protocol raises (file, field, rule).
"""

from pipeline.protocol.loader import (
    PROTOCOL_DIR,
    SHARED_FILES,
    Protocol,
    available_profiles,
    load,
    parse_file,
)
from pipeline.protocol.schemas import SCHEMA_DIR, format_path, load_schema, schema_name, validate

__all__ = [
    "PROTOCOL_DIR",
    "SCHEMA_DIR",
    "SHARED_FILES",
    "Protocol",
    "available_profiles",
    "format_path",
    "load",
    "load_schema",
    "parse_file",
    "schema_name",
    "validate",
]
