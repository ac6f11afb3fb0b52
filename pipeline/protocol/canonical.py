"""Canonical form and SHA-256 of parsed protocol content.

The canonical form of a parsed YAML document is its UTF-8 JSON serialisation
with sorted keys, separators ``,`` and ``:``, no ASCII escaping and no NaN.
Comments, key order, quoting style and whitespace therefore do not change a
hash; values do (``1`` and ``1.0`` parse to different types and differ).
"""

import hashlib
import json
from typing import Any


def canonical_json(value: Any) -> str:
    """Return the canonical JSON text of ``value`` (see module docstring)."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False,
                      allow_nan=False)


def sha256_of(value: Any) -> str:
    """Hex SHA-256 of the canonical JSON of ``value``."""
    return hashlib.sha256(canonical_json(value).encode("utf-8")).hexdigest()


def digest_int(text: str) -> int:
    """The SHA-256 of a UTF-8 string as a 256-bit non-negative integer."""
    return int.from_bytes(hashlib.sha256(text.encode("utf-8")).digest(), "big")
