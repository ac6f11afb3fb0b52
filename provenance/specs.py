"""Session specs (JSON) written with the content hash of what they ask for, read verified.

A session spec's ``provenance`` records ``content_sha256``: ``digest.spec_sha256`` of its
``session`` and ``runs`` (what the simulator is asked to do). ``read_spec`` refuses a spec
that is not UTF-8 JSON, not an object, or whose ``session`` and ``runs`` no longer hash to
the recorded value, naming the file: an edited or truncated spec is never simulated.
"""

import json
from pathlib import Path
from typing import Any

from provenance import digest
from provenance.parquet import CONTENT_KEY, ProvenanceError, write_json


def write_spec(path: Path, spec: dict[str, Any]) -> str:
    """Write ``spec`` at ``path`` (``write_json``) with ``provenance.content_sha256`` set to
    its content hash, and return that hash."""
    content = digest.spec_sha256(spec)
    write_json(Path(path), {**spec, "provenance": {**spec.get("provenance", {}),
                                                    CONTENT_KEY: content}})
    return content


def read_spec(path: Path) -> tuple[dict[str, Any], str]:
    """The session spec at ``path`` and its content hash, verified against the hash its
    writer recorded; ``ProvenanceError`` naming the file otherwise."""
    try:
        spec = json.loads(Path(path).read_bytes().decode("utf-8"))
    except OSError as exc:
        raise ProvenanceError(f"{path}: not readable: {exc}") from exc
    except UnicodeDecodeError as exc:
        raise ProvenanceError(f"{path}: not UTF-8 text: {exc}") from exc
    except ValueError as exc:
        raise ProvenanceError(f"{path}: not valid JSON: {exc}") from exc
    if not isinstance(spec, dict) or not {"session", "runs"} <= set(spec):
        raise ProvenanceError(f"{path}: not a session spec (an object with 'session' and "
                              "'runs')")
    recorded = (spec.get("provenance") or {}).get(CONTENT_KEY)
    if recorded is None:
        raise ProvenanceError(f"{path}: no content hash recorded (provenance.{CONTENT_KEY})")
    found = digest.spec_sha256(spec)
    if found != recorded:
        raise ProvenanceError(f"{path}: content hash differs from the one recorded by its "
                              f"writer ({CONTENT_KEY} {recorded}, the spec now hashes to "
                              f"{found})")
    return spec, found
