"""The semantic rules of a protocol: what its JSON Schemas cannot express (references
between documents, counts, uniqueness, sums), checked at load by :func:`check`.

Modules (one feature each; :func:`check` runs them in a fixed order, which decides the
first error a bad protocol reports):

- ``common``: helpers the modules share (a document's id equals its file name; a study's
  arm references);
- ``studies``: each study (counts, ids, references, overrides), one seed per study, and the
  endpoints' control period equal to the vehicle's;
- ``controllers``: ``controllers.yaml`` (selector params on selector controllers only; no
  hand-written gate table);
- ``calibration``: calibration studies (classed, distinct points; one DART arm and
  distinct forced presets);
- ``audits``: a calibration study's perturbation audit and branch-fidelity suite;
- ``selector``: selector and speed-gated studies (``calibrated_by``, class and angle
  coverage) and merged selector params;
- ``boundary``: boundary scans (arms, selection rule, grid points, ladder endpoint);
- ``families``: claim families, contrasts, cross-study families and their terms, weights,
  gate sets;
- ``replays``: the profile's replays;
- ``identification``: an identification profile's method (it selects no study);
- ``located_conditions``: located conditions resolved from the stage-2 lock.
"""

from pipeline.protocol.rules.audits import (
    ESTIMATE_OFFSETS,
    check_branch_fidelity,
    check_perturbation_audit,
)
from pipeline.protocol.rules.boundary import check_boundary
from pipeline.protocol.rules.calibration import (
    CALIBRATION_ACTIONS,
    DART_LAWS,
    check_calibration,
)
from pipeline.protocol.rules.common import file_named
from pipeline.protocol.rules.controllers import check_controllers
from pipeline.protocol.rules.families import (
    WEIGHT_SUM_TOL,
    check_cross_study_family,
    check_family,
)
from pipeline.protocol.rules.identification import check_identification
from pipeline.protocol.rules.located_conditions import check_located
from pipeline.protocol.rules.replays import check_replays
from pipeline.protocol.rules.selector import check_gated_conditions, check_selector_study
from pipeline.protocol.rules.studies import (
    MIN_PAIRS,
    MIN_SESSIONS,
    check_control_period,
    check_overrides,
    check_seeds,
    check_study,
)

__all__ = [
    "CALIBRATION_ACTIONS",
    "DART_LAWS",
    "ESTIMATE_OFFSETS",
    "MIN_PAIRS",
    "MIN_SESSIONS",
    "WEIGHT_SUM_TOL",
    "check",
    "check_boundary",
    "check_branch_fidelity",
    "check_calibration",
    "check_control_period",
    "check_controllers",
    "check_cross_study_family",
    "check_family",
    "check_gated_conditions",
    "check_identification",
    "check_located",
    "check_overrides",
    "check_perturbation_audit",
    "check_replays",
    "check_seeds",
    "check_selector_study",
    "check_study",
]


def check(protocol) -> None:
    """Run every semantic rule; raise ``ProtocolError`` at the first violation."""
    file_named(protocol, f"profiles/{protocol.profile}.yaml", "profile")
    check_control_period(protocol)
    check_controllers(protocol)
    if protocol.identification_doc is not None:
        check_identification(protocol)
        return
    for study_id in protocol.profile_doc["studies"]:
        check_study(protocol, study_id)
        check_overrides(protocol, study_id)
    check_seeds(protocol)
    for study_id in protocol.calibration_studies:
        check_calibration(protocol, study_id)
        check_perturbation_audit(protocol, study_id)
        check_branch_fidelity(protocol, study_id)
    for study_id in protocol.profile_doc["studies"]:
        check_selector_study(protocol, study_id)
    for study_id in protocol.boundary_studies:
        check_boundary(protocol, study_id)
    seen: dict[str, str] = {}
    for family_id, family in protocol.family_docs.items():
        if "studies" in family:
            check_cross_study_family(protocol, family_id, seen)
        else:
            check_family(protocol, family_id, seen)
    check_replays(protocol)
    check_located(protocol)
