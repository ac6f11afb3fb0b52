"""The controller params a run spec will carry, checked at load time.

A study arm's ``params`` (and a calibration audit's ``params``) are deep-merged over its
named controller's params (``pipeline.sessions.expand.controller_of``) and ``sim.spec``
validates the result only when a session runs. The rule here refuses, at check time, any
merged params ``sim.spec`` would refuse: an unknown name (``warp``), a wrong type
(``landing_u: up``) or a value out of range (``landing_u: [5, 5, 5, 5]``), by validating
the merged mapping against the controllers schema's ``$defs.params`` (the names, types
and bounds ``sim.spec`` accepts); ``selector`` params are the selector's only.
"""

from pipeline.protocol import platform, schemas
from pipeline.protocol.errors import ProtocolError


def check_merged(protocol, controller: str, params: dict, file: str, where: str) -> dict:
    """``params`` deep-merged over ``controller``'s params: refused unless it satisfies
    the controllers schema's ``$defs.params`` and, for a controller that is not a
    selector, has no ``selector``. Errors name ``<where>.<key>`` in ``file``. Returns the
    merged params."""
    named = protocol.controller_docs[controller]
    merged = platform.deep_merge(named.get("params", {}), params)
    if named["action"] != "selector" and "selector" in merged:
        raise ProtocolError(file, f"{where}.selector",
                            "only a selector controller takes selector params",
                            f"controller '{controller}' has action '{named['action']}'")
    schema = schemas.load_schema("controllers")
    try:
        schemas.validate(merged, {"$defs": schema["$defs"], "$ref": "#/$defs/params"}, file)
    except ProtocolError as exc:
        field = f"{where}.{exc.field}" if exc.field else where
        raise ProtocolError(file, field, exc.rule,
                            f"{exc.detail} (merged over controller '{controller}')") from None
    return merged
