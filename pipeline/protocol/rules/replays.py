"""The replays a profile declares (``replays``): each names a study of the profile, a
fixed (declared, not located) condition of it, arms of it, and a session and pair the study
has; no two replays draw the same file (one file per study, condition, session and pair)."""

from pipeline.protocol.errors import ProtocolError


def check_replays(protocol) -> None:
    """Every replay names a study of the profile, one of its conditions and arms, and a
    session and pair it has; no two replays draw the same file."""
    file = protocol.path(f"profiles/{protocol.profile}.yaml")
    seen: dict[tuple, int] = {}
    for index, replay in enumerate(protocol.profile_doc.get("replays", [])):
        where = f"replays[{index}]"
        if replay["study"] not in protocol.study_docs:
            raise ProtocolError(file, f"{where}.study", "unknown study",
                                f"'{replay['study']}' is not a study of profile "
                                f"'{protocol.profile}'")
        study = protocol.study_docs[replay["study"]]
        conditions = [c["id"] for c in study["conditions"]]
        if replay["condition"] not in conditions:
            raise ProtocolError(file, f"{where}.condition", "unknown condition",
                                f"'{replay['condition']}' is not a condition of study "
                                f"'{replay['study']}' (conditions: {', '.join(conditions)})")
        if (replay["study"], replay["condition"]) in protocol.located:
            raise ProtocolError(file, f"{where}.condition", "a replay needs a fixed condition",
                                f"'{replay['condition']}' is located from stage 1; replay a "
                                "declared condition")
        arms = [a["id"] for a in study["arms"]]
        for k, arm in enumerate(replay["arms"]):
            if arm not in arms:
                raise ProtocolError(file, f"{where}.arms[{k}]", "unknown arm",
                                    f"'{arm}' is not an arm of study '{replay['study']}' "
                                    f"(arms: {', '.join(arms)})")
        for key, count in (("session", "sessions"), ("pair", "pairs_per_session")):
            if replay[key] > study[count]:
                raise ProtocolError(file, f"{where}.{key}", f"{key} out of range",
                                    f"{replay[key]} > {count} = {study[count]} of study "
                                    f"'{replay['study']}'")
        key = (replay["study"], replay["condition"], replay["session"], replay["pair"])
        if key in seen:
            raise ProtocolError(file, f"{where}", "duplicate replay",
                                f"same study, condition, session and pair as "
                                f"replays[{seen[key]}] (one file per pair)")
        seen[key] = index
