"""Claim families and their contrasts (Holm within a family; paper Sec. IV).

A family of one study: it is named by its file, its study is a study of the profile, and
each contrast names a condition of it (or weights on its conditions) and two different
arms of it (or weights on its arms). A cross-study family (``studies``): its studies are
distinct studies of the profile, each used by a term; each contrast has terms, each naming
a study of the family, a fixed (not located) condition of it and two different arms of it,
at most once per (study, condition), over at least two studies. Weights of a contrast sum
to zero within ``WEIGHT_SUM_TOL`` (``math.fsum``, as ``analysis._checks.check_weights``);
contrast ids are unique over the profile's families; every contrast names a gate set of
``gates.yaml``."""

import math

from pipeline.protocol import located
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.rules.common import check_arm_pair, check_arms, file_named

WEIGHT_SUM_TOL = 1e-12
"""Largest |sum of the weights| of a weighted contrast (analysis._checks uses the same)."""


def _check_zero_sum(weights: dict, file: str, where: str) -> None:
    """The weights of a contrast sum to zero (math.fsum within WEIGHT_SUM_TOL, as
    ``analysis._checks.check_weights``); ``where`` names the mapping."""
    total = math.fsum(weights.values())
    if abs(total) > WEIGHT_SUM_TOL:
        raise ProtocolError(file, where, "weights must sum to zero",
                            f"sum is {total:g} over "
                            + ", ".join(f"{key}: {w:g}" for key, w in weights.items()))


def _check_weights(weights: dict, arms: set[str], study_id: str, file: str,
                   where: str) -> None:
    """A weighted contrast: its arms are arms of the study and its weights sum to zero.
    The schema gives at least two arms with nonzero weights."""
    check_arms({f"{where}.weights.{arm}": arm for arm in weights}, arms, study_id, file)
    _check_zero_sum(weights, file, f"{where}.weights")


def _check_condition_weights(weights: dict, conditions: set[str], study_id: str, file: str,
                             where: str) -> None:
    """A condition-weighted contrast: its conditions are conditions of the study and its
    weights sum to zero. The schema gives at least two conditions with nonzero weights."""
    for condition in weights:
        if condition not in conditions:
            raise ProtocolError(file, f"{where}.conditions.{condition}", "unknown condition",
                                f"'{condition}' is not a condition of study '{study_id}' "
                                f"(conditions: {', '.join(sorted(conditions))})")
    _check_zero_sum(weights, file, f"{where}.conditions")


def check_family(protocol, family_id: str, seen_contrasts: dict[str, str]) -> None:
    """References of one claim family: its study, conditions (one, or weights on conditions
    of the study summing to zero), arms (two different arms, or weights on arms of the
    study summing to zero) and gate sets."""
    rel = f"claims/{family_id}.yaml"
    file = protocol.path(rel)
    family = protocol.documents[rel]
    file_named(protocol, rel, "family")
    if family["study"] not in protocol.profile_doc["studies"]:
        raise ProtocolError(file, "study", "unknown study",
                            f"'{family['study']}' is not a study of profile "
                            f"'{protocol.profile}'")
    study = protocol.study_docs[family["study"]]
    conditions = {c["id"] for c in study["conditions"]}
    arms = {a["id"] for a in study["arms"]}
    for index, contrast in enumerate(family["contrasts"]):
        where = f"contrasts[{index}]"
        _check_contrast_id(contrast, seen_contrasts, file, where)
        if "terms" in contrast:
            raise ProtocolError(file, f"{where}.terms", "terms need a cross-study family",
                                f"family '{family_id}' names one study ('{family['study']}'); "
                                "a contrast across studies belongs in a family with "
                                "studies: [...]")
        if "conditions" in contrast:
            _check_condition_weights(contrast["conditions"], conditions, family["study"],
                                     file, where)
        elif contrast["condition"] not in conditions:
            raise ProtocolError(file, f"{where}.condition", "unknown condition",
                                f"'{contrast['condition']}' is not a condition of study "
                                f"'{family['study']}'")
        if "weights" in contrast:
            _check_weights(contrast["weights"], arms, family["study"], file, where)
        else:
            check_arm_pair(contrast, ("arm_a", "arm_b"), arms, family["study"], file,
                           where, "arms of a contrast must differ")
        _check_gate_set(protocol, contrast, file, where)


def _check_contrast_id(contrast: dict, seen_contrasts: dict[str, str], file: str,
                       where: str) -> None:
    """Contrast ids are unique over the profile's families."""
    if contrast["id"] in seen_contrasts:
        raise ProtocolError(file, f"{where}.id", "duplicate contrast id",
                            f"'{contrast['id']}' is also in {seen_contrasts[contrast['id']]}")
    seen_contrasts[contrast["id"]] = file


def _check_gate_set(protocol, contrast: dict, file: str, where: str) -> None:
    if contrast["gates"] not in protocol.gate_sets:
        raise ProtocolError(file, f"{where}.gates", "unknown gate set",
                            f"'{contrast['gates']}' is not in {protocol.path('gates.yaml')}")


def check_cross_study_family(protocol, family_id: str, seen_contrasts: dict[str, str]) -> None:
    """A cross-study family (``studies``): its studies are distinct studies of the profile,
    each used by a term; every contrast has ``terms``, each naming one of the family's
    studies, a fixed (not located) condition of it and two different arms of it, at most
    once per (study, condition), over at least two studies, with weights summing to zero.
    The schema gives at least two terms with nonzero weights and one endpoint per
    contrast (a term has no endpoint key)."""
    rel = f"claims/{family_id}.yaml"
    file = protocol.path(rel)
    family = protocol.documents[rel]
    file_named(protocol, rel, "family")
    for index, study_id in enumerate(family["studies"]):
        if study_id not in protocol.profile_doc["studies"]:
            raise ProtocolError(file, f"studies[{index}]", "unknown study",
                                f"'{study_id}' is not a study of profile '{protocol.profile}'")
    used: set[str] = set()
    for index, contrast in enumerate(family["contrasts"]):
        where = f"contrasts[{index}]"
        _check_contrast_id(contrast, seen_contrasts, file, where)
        if "terms" not in contrast:
            raise ProtocolError(file, where, "a cross-study family holds cross-study "
                                "contrasts", f"contrast '{contrast['id']}' has no terms; a "
                                "contrast within one study belongs in a family of that study")
        seen_terms: dict[tuple[str, str], int] = {}
        for k, term in enumerate(contrast["terms"]):
            at = f"{where}.terms[{k}]"
            _check_term(protocol, family, term, file, at)
            key = (term["study"], term["condition"])
            if key in seen_terms:
                raise ProtocolError(file, at, "duplicate term",
                                    f"study '{key[0]}', condition '{key[1]}' is also "
                                    f"terms[{seen_terms[key]}]: a (study, condition) enters a "
                                    "contrast once (its sessions are one sample)")
            seen_terms[key] = k
        studies = {term["study"] for term in contrast["terms"]}
        if len(studies) < 2:
            raise ProtocolError(file, f"{where}.terms", "a cross-study contrast spans at "
                                "least two studies", f"every term is of study "
                                f"'{next(iter(studies))}'; use a contrast of that study's "
                                "own family (conditions: for several conditions)")
        used |= studies
        _check_zero_sum({f"terms[{k}]": t["weight"] for k, t in enumerate(contrast["terms"])},
                        file, f"{where}.terms")
        _check_gate_set(protocol, contrast, file, where)
    for index, study_id in enumerate(family["studies"]):
        if study_id not in used:
            raise ProtocolError(file, f"studies[{index}]", "study used by no term",
                                f"'{study_id}': remove it or add a term of it")


def _check_term(protocol, family: dict, term: dict, file: str, at: str) -> None:
    """One term of a cross-study contrast: a study of the family, a fixed condition of it,
    two different arms of it."""
    study_id = term["study"]
    if study_id not in family["studies"]:
        raise ProtocolError(file, f"{at}.study", "study not in the family",
                            f"'{study_id}' is not in studies ({', '.join(family['studies'])})")
    study = protocol.study_docs[study_id]
    conditions = {c["id"]: c for c in study["conditions"]}
    if term["condition"] not in conditions:
        raise ProtocolError(file, f"{at}.condition", "unknown condition",
                            f"'{term['condition']}' is not a condition of study '{study_id}' "
                            f"(conditions: {', '.join(sorted(conditions))})")
    if located.is_located(conditions[term["condition"]]):
        raise ProtocolError(file, f"{at}.condition", "a cross-study term needs a fixed "
                            "condition", f"'{term['condition']}' of study '{study_id}' is "
                            "located from stage 1")
    check_arm_pair(term, ("arm_a", "arm_b"), {a["id"] for a in study["arms"]}, study_id,
                   file, at, "arms of a term must differ")
