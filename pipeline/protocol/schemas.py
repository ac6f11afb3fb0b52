"""The JSON Schemas protocol files obey (``workflow/schemas/*.schema.yaml``, draft 2020-12)
and the validation that names the file, the field and the rule of the first violation.

A schema is read once per process and file version; the loader validates every file of a
profile's closure against its schema, and the semantic rules validate merged parameter
blocks against parts of one.

``jsonschema`` is imported by the first validation, not with this module: a session job
loads the frozen protocol without validating it (``freeze.load_frozen``), and the import
is about a tenth of its start-up.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from pipeline.protocol import strict_yaml
from pipeline.protocol.errors import ProtocolError

if TYPE_CHECKING:
    import jsonschema

SCHEMA_DIR = Path(__file__).resolve().parents[2] / "workflow" / "schemas"


def schema_name(rel: str) -> str:
    """The schema (``workflow/schemas/<name>.schema.yaml``) a protocol file obeys."""
    folder, _, stem = rel.rpartition("/")
    return {"studies": "study", "claims": "claims", "profiles": "profile",
            "identification": "identification"}.get(
        folder, stem.removesuffix(".yaml"))


def load_schema(name: str) -> dict:
    """One JSON Schema (YAML syntax) from ``SCHEMA_DIR``, parsed once per process and
    file version (path, modification time): shared between callers, so read-only.
    Loading a protocol validates about a hundred documents against a dozen schemas."""
    path = SCHEMA_DIR / f"{name}.schema.yaml"
    if not path.is_file():
        raise ProtocolError(str(path), "", "schema file missing")
    return _parsed_schema(path, path.stat().st_mtime_ns)


@cache
def _parsed_schema(path: Path, mtime_ns: int) -> dict:
    """The parsed schema at ``path`` as of ``mtime_ns`` (the cache key's second part)."""
    return yaml.load(path.read_text(encoding="utf-8"), Loader=strict_yaml.SAFE_LOADER)


def format_path(parts) -> str:
    """``['conditions', 0, 'id']`` -> ``conditions[0].id``."""
    out = ""
    for part in parts:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _error_field(error: jsonschema.ValidationError) -> str:
    """Field path of a schema error; a missing or extra key is named itself."""
    parts = list(error.absolute_path)
    if error.validator == "required" and isinstance(error.instance, dict):
        missing = [k for k in error.validator_value if k not in error.instance]
        parts += missing[:1]
    elif error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = set(error.schema.get("properties", {}))
        extra = sorted(k for k in error.instance if k not in allowed)
        parts += extra[:1]
    return format_path(parts)


def _most_relevant(error: jsonschema.ValidationError) -> jsonschema.ValidationError:
    """Descend into a oneOf/anyOf error: the branch whose ``const`` discriminators hold
    and which has the fewest errors explains the failure best."""
    while error.context:
        branches: dict[Any, list] = {}
        for sub in error.context:
            branches.setdefault(sub.schema_path[0], []).append(sub)
        viable = [errs for errs in branches.values()
                  if not any(e.validator == "const" for e in errs)]
        if not viable:
            from jsonschema.exceptions import best_match  # deferred: see the module doc
            return best_match([error])
        errs = min(viable, key=len)
        error = sorted(errs, key=lambda e: (format_path(e.absolute_path), e.validator))[0]
    return error


def _error_detail(error: jsonschema.ValidationError) -> str:
    """Message of a schema error. A ``not`` error ("X should not be valid under ...") is
    stated by the ``description`` of its schema when it has one."""
    description = error.schema.get("description") if isinstance(error.schema, dict) else None
    if error.validator == "not" and description:
        return f"{description} (got {error.instance!r})"
    return error.message


def validate(document: Any, schema: dict, file: str) -> None:
    """Raise ``ProtocolError`` for the first (by field path) schema violation."""
    import jsonschema  # deferred: a job that only verifies the frozen hash never validates

    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(document),
                    key=lambda e: (format_path(e.absolute_path), e.validator))
    if errors:
        best = _most_relevant(max(errors, key=jsonschema.exceptions.relevance))
        raise ProtocolError(file, _error_field(best), f"schema rule '{best.validator}'",
                            _error_detail(best))
