"""The stage-1 selection rule of a boundary study, as the protocol declares it.

A boundary study's ``boundary.selection`` block names the rule that picks its stage-2
condition from stage-1 data (paper Sec. V; ``pipeline.boundary`` applies it):
``largest_success_gap`` over a grid scan with a binary success endpoint, or
``most_negative_effect`` over a speed ladder with a continuous one. Parsing the block
belongs to the protocol, so that a malformed rule is refused at load, before any job.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from pipeline.protocol.errors import ProtocolError

GRID_RULE, LADDER_RULE = "largest_success_gap", "most_negative_effect"
RULE_KINDS = (GRID_RULE, LADDER_RULE)
ENDPOINTS = ("post_touchdown_ok", "first_contact_ok", "window_complete", "liftoff")
"""Binary success endpoints of the run table (analysis.endpoints) a grid scan may count;
a speed ladder's endpoint is any other (continuous) contrast endpoint."""

@dataclass(frozen=True)
class SelectionRule:
    """A stage-1 → stage-2 selection rule as declared in the protocol."""

    kind: str
    params: dict[str, Any]

    @classmethod
    def from_protocol(cls, block: Mapping[str, Any], file: str, field: str) -> "SelectionRule":
        """Validate a ``selection:`` block; errors name the file, the field and the rule."""
        kind = block.get("kind")
        if kind not in RULE_KINDS:
            raise ProtocolError(file, f"{field}.kind", f"must be one of {list(RULE_KINDS)}",
                                f"got {kind!r}")
        if kind == "largest_success_gap":
            for key in ("max_baseline_rate", "min_treatment_rate"):
                value = block.get(key)
                if isinstance(value, bool) or not isinstance(value, int | float) \
                        or not 0.0 <= value <= 1.0:
                    raise ProtocolError(file, f"{field}.{key}",
                                        "must be a rate in [0, 1]", f"got {value!r}")
            params = {k: float(block[k]) for k in ("max_baseline_rate", "min_treatment_rate")}
        else:
            params = {}
        extra = sorted(set(block) - {"kind", *params})
        if extra:
            raise ProtocolError(file, f"{field}.{extra[0]}", f"not a field of rule {kind}")
        return cls(kind, params)

    def as_record(self) -> dict[str, Any]:
        return {"kind": self.kind, **self.params}
