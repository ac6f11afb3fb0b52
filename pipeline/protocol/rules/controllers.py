"""Rules of ``controllers.yaml`` the schema cannot express (paper Sec. III-C, IV: the
controllers the arms fly): only a selector controller takes ``params.selector``, and no
controller sets ``params.gate_table``, which the pipeline embeds from the calibration's
gate.parquet (a hand-written table would not be the calibration's)."""

from pipeline.protocol.errors import ProtocolError


def check_controllers(protocol) -> None:
    """Only a selector controller takes ``params.selector`` (the schema checks its keys);
    no controller sets ``params.gate_table``: the pipeline embeds it from the calibration's
    gate.parquet (a hand-written table would not be the calibration's)."""
    for name, controller in protocol.controller_docs.items():
        if controller["action"] != "selector" and "selector" in controller.get("params", {}):
            raise ProtocolError(protocol.path("controllers.yaml"),
                                f"controllers.{name}.params.selector",
                                "only a selector controller takes selector params",
                                f"action is '{controller['action']}'")
        if "gate_table" in controller.get("params", {}):
            raise ProtocolError(protocol.path("controllers.yaml"),
                                f"controllers.{name}.params.gate_table",
                                "the gate table is embedded by the pipeline",
                                "set speed_gate: true and calibrated_by in the study; the "
                                "table comes from its calibration's gate.parquet")
