"""The audit blocks of a calibration study (paper Sec. V-C): the perturbation audit
(``calibration.perturbation_audit``) and the branch-fidelity suite
(``calibration.branch_fidelity``).

Each audits a selector controller that runs without the speed gate (the audit's planned
speed is the calibration point's), whose params merged with the block's satisfy the
selector schema and leave the estimate offsets (``ESTIMATE_OFFSETS``) to the audit, which
sets them; the branch-fidelity suite audits the ``joint`` variant, the only one the branch
specification states."""

from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.rules.selector import check_merged_selector

ESTIMATE_OFFSETS = ("angle_estimate_offset_deg", "speed_estimate_offset_mps")
"""Selector keys the perturbation audit's grid and the branch-fidelity suite set
(docs/selector.md, audits)."""


def _check_audited_selector(protocol, block: dict, file, where: str, offsets_rule: str
                            ) -> dict:
    """An audit block's controller: it exists, is a selector without the speed gate (the
    audit's planned speed is the calibration point's), its params merged with the block's
    satisfy the selector schema and leave the estimate offsets to the audit. Returns the
    merged ``params.selector``."""
    name = block["controller"]
    controller = protocol.controller_docs.get(name)
    if controller is None:
        raise ProtocolError(file, f"{where}.controller", "unknown controller",
                            f"'{name}' is not in {protocol.path('controllers.yaml')}")
    if controller["action"] != "selector":
        raise ProtocolError(file, f"{where}.controller", "the audit needs a selector controller",
                            f"'{name}' has action '{controller['action']}'")
    if controller["speed_gate"]:
        raise ProtocolError(file, f"{where}.controller",
                            "the audited selector runs without the speed gate",
                            f"'{name}': the planned speed is the calibration point's speed")
    selector = check_merged_selector(protocol, name, block.get("params", {}), file,
                                     f"{where}.params")
    own = block.get("params", {}).get("selector", {})
    for key in ESTIMATE_OFFSETS:
        if key in selector:
            field = f"{where}.params.selector.{key}" if key in own else f"{where}.controller"
            raise ProtocolError(file, field, offsets_rule,
                                f"'{key}' is set (controller '{name}'); remove it")
    return selector


def check_perturbation_audit(protocol, study_id: str) -> None:
    """A calibration study's ``calibration.perturbation_audit``: an audited selector
    (:func:`_check_audited_selector`) whose estimate offsets the grid sets."""
    rel = f"studies/{study_id}.yaml"
    block = protocol.documents[rel]["calibration"].get("perturbation_audit")
    if block is not None:
        _check_audited_selector(protocol, block, protocol.path(rel),
                                "calibration.perturbation_audit",
                                "the audit grid sets the estimate offsets")


def check_branch_fidelity(protocol, study_id: str) -> None:
    """A calibration study's ``calibration.branch_fidelity``: an audited selector
    (:func:`_check_audited_selector`) whose estimate offsets the query suite sets, of
    variant ``joint`` (pipeline/audits/branch_spec.py states the joint rule: outcome evidence and
    interval transition)."""
    rel = f"studies/{study_id}.yaml"
    file = protocol.path(rel)
    block = protocol.documents[rel]["calibration"].get("branch_fidelity")
    if block is None:
        return
    where = "calibration.branch_fidelity"
    selector = _check_audited_selector(protocol, block, file, where,
                                       "the query suite sets the estimate offsets")
    if selector["variant"] != "joint":
        own = block.get("params", {}).get("selector", {})
        field = f"{where}.params.selector.variant" if "variant" in own else f"{where}.controller"
        raise ProtocolError(file, field, "the branch specification is the joint selector's",
                            f"variant '{selector['variant']}' (controller "
                            f"'{block['controller']}'); pipeline/audits/branch_spec.py states the "
                            "joint rule only")
