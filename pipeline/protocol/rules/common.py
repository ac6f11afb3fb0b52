"""Helpers the rule modules share: a document's id equals its file name (so that a profile,
study or family is named once, by its file), and a study's arm references (an arm id is an
arm of the study; a pair of arm ids names two different arms, as a contrast, a term or a
boundary scan compares two arms)."""

from pipeline.protocol.errors import ProtocolError


def file_named(protocol, rel: str, key: str) -> None:
    document = protocol.documents[rel]
    stem = rel.rpartition("/")[2].removesuffix(".yaml")
    if document[key] != stem:
        raise ProtocolError(protocol.path(rel), key, "must equal the file name",
                            f"'{document[key]}' in {stem}.yaml")


def check_arms(named: dict[str, str], arms: set[str], study_id: str, file: str) -> None:
    """Every value of ``named`` (field path -> arm id) is an arm of the study."""
    for where, arm in named.items():
        if arm not in arms:
            raise ProtocolError(file, where, "unknown arm",
                                f"'{arm}' is not an arm of study '{study_id}' "
                                f"(arms: {', '.join(sorted(arms))})")


def check_arm_pair(block: dict, keys: tuple[str, str], arms: set[str], study_id: str,
                   file: str, where: str, differ_rule: str) -> None:
    """``block[keys[0]]`` and ``block[keys[1]]`` name two different arms of the study."""
    check_arms({f"{where}.{key}": block[key] for key in keys}, arms, study_id, file)
    if block[keys[0]] == block[keys[1]]:
        raise ProtocolError(file, f"{where}.{keys[1]}", differ_rule,
                            f"both are '{block[keys[0]]}'")
