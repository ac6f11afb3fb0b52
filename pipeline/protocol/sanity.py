"""Refusals over a whole parsed protocol document, before its schema is applied.

A protocol file's content is JSON data: its hash is the SHA-256 of its canonical JSON
(``pipeline.protocol.canonical``), and run specs, stamps and locks carry its values as
JSON. Three things YAML parses that JSON cannot hold are refused here, anywhere in the
document, with the field path (``arms[0].params.preset_u[2]``):

- a non-finite number (``.nan``, ``.inf``, ``-.inf``, or a literal too large for a float
  such as ``1e999``): JSON has no NaN or infinity, so the hash cannot be taken; and NaN
  compares false with every bound, so it passes a schema's ``minimum`` / ``maximum``;
- a mapping key that is not a string (``1: x``, ``true: x``, ``null: x``, a date): JSON
  keys are strings, the canonical form sorts keys (which fails on mixed types), and a
  field path names keys;
- a value of a type JSON lacks (a date or timestamp, ``!!binary`` bytes, ``!!set``, the
  pairs of ``!!omap`` / ``!!pairs``): the canonical form cannot serialise it.

The walk is iterative (no recursion limit) and runs on the document as constructed.

Physical sanity is mostly in the schemas (each bound's ``description`` gives its reason:
physics step, timeout, entry speed, sessions, pairs, bootstrap replicates, mesh counts);
:func:`check_physics_step` is the part a schema cannot state.
"""

import math
from typing import Any

from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.schemas import format_path

JSON_SCALARS = (str, int, float, bool, type(None))
"""Python types of JSON scalars as the YAML safe loader constructs them (bool is an int)."""


def _key_text(key: Any) -> str:
    """A non-string key as YAML wrote it, for the field path (``1``, ``true``, ``null``)."""
    if isinstance(key, bool) or key is None:
        return {True: "true", False: "false", None: "null"}[key]
    return str(key)


def check_document(document: Any, file: str) -> None:
    """Raise ``ProtocolError`` at the first non-finite number, non-string key or non-JSON
    value of ``document`` (depth first, in document order)."""
    stack: list[tuple[list, Any]] = [([], document)]
    while stack:
        path, value = stack.pop()
        if isinstance(value, dict):
            children = []
            for key, child in value.items():
                if not isinstance(key, str):
                    raise ProtocolError(
                        file, format_path([*path, _key_text(key)]), "mapping keys are strings",
                        f"key {key!r} is a {type(key).__name__}; YAML reads an unquoted "
                        "number, true/false, null or date as one: quote it")
                children.append(([*path, key], child))
            stack.extend(reversed(children))
        elif isinstance(value, list):
            stack.extend(reversed([([*path, i], child) for i, child in enumerate(value)]))
        elif isinstance(value, float) and not math.isfinite(value):
            raise ProtocolError(file, format_path(path), "numbers are finite",
                                f"got {value!r}: JSON has no NaN or infinity (the hash is "
                                "over JSON), and NaN passes every bound")
        elif not isinstance(value, JSON_SCALARS):
            raise ProtocolError(file, format_path(path), "values are JSON data",
                                f"got a {type(value).__name__} ({value!r:.60}): a protocol "
                                "value is a mapping, list, string, number, boolean or null; "
                                "quote a date")


STEP_TOL_S = 1e-12
"""How far sub-steps x physics step may miss the control step (sim.spec's tolerance)."""


def check_physics_step(study: dict, control_dt_s: float, file: str) -> None:
    """A study's ``physics_dt_s`` divides the control step (vehicle.yaml
    ``run.control_dt_s``) into a whole number of sub-steps, as ``sim.spec`` requires of
    every run spec: the physics advances in whole sub-steps between two control updates.
    The schema bounds the step to [0.1 ms, 1 ms] (10 to 100 sub-steps of 10 ms); this
    rule refuses a step in range that does not divide, such as 0.3 ms, at check time."""
    dt = study["physics_dt_s"]
    substeps = round(control_dt_s / dt)
    if abs(substeps * dt - control_dt_s) > STEP_TOL_S:
        raise ProtocolError(file, "physics_dt_s", "the physics step divides the control step",
                            f"{dt!r} s gives {control_dt_s / dt:.6g} sub-steps per "
                            f"{control_dt_s:g} s control step (vehicle.yaml "
                            "run.control_dt_s); sim.spec needs a whole number")
