"""The study report's section on the platform identification (``make identify``): which
platform the claims ran on, and what the preregistered identification found, read from
``results/identify/`` when it holds a verified identification (docs/identification.md).

The identification is its own profile with its own records, so the study report does not
take its records into its own result set: it verifies them as their own hash chain (under
the identification profile that wrote them, frozen in the same protocol directory) and
prints their root hash beside the result. Absent, the section says so; present but not
verifying, it names the refused record instead of a result."""

from __future__ import annotations

import json
from pathlib import Path

import provenance
from pipeline import layout
from pipeline.protocol import freeze
from pipeline.protocol.errors import ProtocolError
from pipeline.records import chain
from pipeline.report.render.document import Block, Heading, Table, Text

ANCHOR = "identification"


def identification_summary(protocol, workdir: Path = Path(".")) -> tuple[str, list[Block]]:
    """(one line for the first screen, the section's blocks) for the study profile
    ``protocol``."""
    link = f"([section](#{ANCHOR}))"
    line, blocks = _summary(protocol, Path(workdir))
    return f"Platform: nominal. Identification: {line} {link}", blocks


NOMINAL = "Every claim ran on the nominal platform (protocol/vehicle.yaml)."


def _summary(protocol, workdir: Path) -> tuple[str, list[Block]]:
    head = Heading(2, "Platform identification", ANCHOR)
    records = workdir / layout.IDENTIFY_RECORDS
    if not records.is_file():
        return "not run in this results directory.", [head, Text(
            f"{NOMINAL} No identification is in this results directory: `make identify` "
            "runs the preregistered one (docs/identification.md).")]
    try:
        result, prov = provenance.read_frame(workdir / layout.IDENTIFY_RESULT)
        profile = prov["protocol_profile"]
        ident = freeze.load_frozen(profile, protocol.root)
        verified = chain.verify(ident, workdir)
        recorded = json.loads(records.read_text(encoding="utf-8"))["root_sha256"]
        if recorded != verified.root_sha256:
            raise provenance.ProvenanceError(
                f"{layout.IDENTIFY_RECORDS}: root hash {recorded} differs from the "
                f"identification's records ({verified.root_sha256})")
        conflicts = provenance.read_frame(workdir / layout.IDENTIFY_CONFLICTS)[0]
    except (provenance.ProvenanceError, ProtocolError, OSError, KeyError, ValueError) as exc:
        return "its records do not verify.", [head, Text(
            f"{NOMINAL} The identification in `{layout.IDENTIFY_DIR}/` does not verify, so "
            f"no result of it is shown: {exc}")]
    row = result.iloc[0]
    chosen = row["chosen"] if isinstance(row["chosen"], str) else None
    found = (f"identified candidate {chosen}; it is not yet a platform of this profile"
             if chosen else f"identified no platform: {row['reason']}")
    blocks: list[Block] = [head, Text(
        f"{NOMINAL} The preregistered identification (profile `{profile}`, protocol "
        f"`{ident.sha256[:12]}`, {len(verified.files)} records verified, root "
        f"`{verified.root_sha256[:12]}`) {found}. Its report: `{layout.IDENTIFY_REPORT}`.")]
    line = (f"candidate {chosen} identified (not yet a platform of this profile)."
            if chosen else "none of its candidates meets the paper's baseline targets.")
    unmet = conflicts[~conflicts["met_together"].astype(bool)]
    if len(unmet):
        blocks.append(Table(unmet.sort_values("best_compromise", ascending=False)
                            .reset_index(drop=True),
                            "Pairs of the identification's hard targets that no evaluated "
                            "candidate met at once (best compromise: min over candidates "
                            "of the larger loss term).", anchor="identification-conflicts"))
    return line, blocks
