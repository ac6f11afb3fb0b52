"""Load one protocol profile: parse, validate against the JSON Schemas, resolve.

A profile (``protocol/profiles/<name>.yaml``) selects studies and claim families.
The profile's *closure* is the profile file, the shared files (``SHARED_FILES``) and
the study and claim files it selects; the closure is what the profile's hash covers
(``Protocol.sha256``) and what ``prereg.lock`` freezes.
"""

from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml

from pipeline.protocol import identification as identification_mod
from pipeline.protocol import located as located_mod
from pipeline.protocol import model, rules, sanity, strict_yaml
from pipeline.protocol.canonical import sha256_of
from pipeline.protocol.errors import ProtocolError
from pipeline.protocol.schemas import format_path, load_schema, schema_name, validate

PROTOCOL_DIR = Path("protocol")
SHARED_FILES = ("analysis.yaml", "controllers.yaml", "endpoints.yaml", "gates.yaml",
                "noise.yaml", "paper.yaml", "terrain.yaml", "vehicle.yaml")


def parse_file(root: Path, rel: str, validate_schema: bool = True) -> Any:
    """Parse and schema-validate one protocol file given relative to ``root`` (parse only,
    strictly, if not ``validate_schema``)."""
    path = root / rel
    if not path.is_file():
        raise ProtocolError(str(path), "", "file missing")
    try:
        document = strict_yaml.load(strict_yaml.read_text(path))
    except strict_yaml.DuplicateKeyError as exc:
        raise ProtocolError(str(path), str(exc.key), "duplicate key",
                            f"line {exc.line}: a key appears once per mapping") from exc
    except strict_yaml.AnchorError as exc:
        raise ProtocolError(str(path), format_path(exc.path), "no anchors or aliases",
                            f"{exc}: protocol files write every value out") from exc
    except strict_yaml.EncodingError as exc:
        raise ProtocolError(str(path), "", "not UTF-8", str(exc)) from exc
    except yaml.YAMLError as exc:
        raise ProtocolError(str(path), "", "not valid YAML", str(exc)) from exc
    if validate_schema:
        sanity.check_document(document, str(path))
        validate(document, load_schema(schema_name(rel)), str(path))
    return document


@dataclass(frozen=True)
class Protocol:
    """A validated protocol profile.

    ``documents`` maps closure paths to their parsed content: what the hash covers and
    what the semantic rules (``pipeline.protocol.rules``, through the ``*_docs``
    accessors) check. Everything else reads the typed objects built from them once
    (``pipeline.protocol.model``): ``studies``, ``families``, ``controllers``, ``replays``.
    ``stage2_selections`` is the ``selections`` of the stage-2 lock at ``stage2_lock``
    when loaded (not part of the hash: it resolves located conditions,
    ``pipeline.protocol.located``); a ``stage2_lock`` of None means none was read (every
    located condition pending).
    """

    profile: str
    root: Path
    documents: dict[str, Any] = field(repr=False)
    stage2_selections: dict[str, Any] = field(default_factory=dict, repr=False)
    stage2_lock: Path | None = None

    def path(self, rel: str) -> str:
        """Display path of a closure file (``protocol/studies/x.yaml``)."""
        return str(self.root / rel)

    @cached_property
    def sha256(self) -> str:
        """Canonical hash of the closure (see ``pipeline.protocol.canonical``)."""
        return sha256_of(self.documents)

    @cached_property
    def file_hashes(self) -> dict[str, str]:
        """Canonical hash of every closure file."""
        return {rel: sha256_of(doc) for rel, doc in sorted(self.documents.items())}

    # -- the parsed documents, for the semantic rules only
    @property
    def profile_doc(self) -> dict:
        return self.documents[f"profiles/{self.profile}.yaml"]

    @property
    def identification_doc(self) -> dict | None:
        """The identification method's document of an identification profile, else None."""
        name = self.profile_doc.get("identification")
        return None if name is None else self.documents[f"identification/{name}.yaml"]

    @cached_property
    def identification(self) -> "identification_mod.Identification | None":
        """The identification method (``make identify``; docs/identification.md), or None
        for a profile that runs studies."""
        doc = self.identification_doc
        return None if doc is None else identification_mod.Identification.from_doc(doc)

    @property
    def study_docs(self) -> dict[str, dict]:
        """Selected study files by id, in profile order, as parsed."""
        return {s: self.documents[f"studies/{s}.yaml"] for s in self.profile_doc["studies"]}

    @property
    def family_docs(self) -> dict[str, dict]:
        """Selected claim-family files by id, in profile order, as parsed."""
        return {c: self.documents[f"claims/{c}.yaml"] for c in self.profile_doc["claims"]}

    @property
    def controller_docs(self) -> dict[str, dict]:
        """``controllers.yaml``'s controllers by id, as parsed."""
        return self.documents["controllers.yaml"]["controllers"]

    # -- the typed protocol
    @cached_property
    def declared_studies(self) -> dict[str, model.Study]:
        """Selected studies by id, in profile order, as written (located conditions
        unresolved)."""
        return {s: model.Study.from_doc(doc) for s, doc in self.study_docs.items()}

    @cached_property
    def located(self) -> dict[tuple[str, str], located_mod.Located]:
        """(study, condition) -> stage-2 state of every located condition."""
        return located_mod.resolve(self, self.stage2_selections)

    @cached_property
    def studies(self) -> dict[str, model.Study]:
        """Selected studies by id, in profile order, as run: a resolved located condition
        carries the chosen stage-1 terrain and speed, a pending or point-less one is left
        out (``pipeline.protocol.located``)."""
        out = {}
        for study_id, study in self.declared_studies.items():
            if study.has_located:
                study = replace(study, conditions=tuple(located_mod.resolved_conditions(
                    self, study_id, self.located)))
            out[study_id] = study
        return out

    @cached_property
    def families(self) -> dict[str, model.Family]:
        """Selected claim families by id, in profile order (both kinds: ``study`` and
        cross-study ``studies``)."""
        return {f: model.Family.from_doc(doc) for f, doc in self.family_docs.items()}

    @cached_property
    def controllers(self) -> dict[str, model.Controller]:
        return {c: model.Controller.from_doc(c, doc) for c, doc in self.controller_docs.items()}

    @cached_property
    def replays(self) -> tuple[model.Replay, ...]:
        """The profile's replay entries, in profile order."""
        return tuple(model.Replay.from_doc(e) for e in self.profile_doc.get("replays", []))

    @property
    def calibration_studies(self) -> list[str]:
        """Selected studies with a ``calibration`` block, in profile order."""
        return [s for s, study in self.studies.items() if study.calibration is not None]

    @property
    def perturbation_studies(self) -> list[str]:
        """Selected calibration studies that declare a selector perturbation audit
        (``calibration.perturbation_audit``), in profile order."""
        return [s for s in self.calibration_studies
                if self.studies[s].calibration.perturbation_audit is not None]

    @property
    def branch_fidelity_studies(self) -> list[str]:
        """Selected calibration studies that declare a selector branch-fidelity audit
        (``calibration.branch_fidelity``), in profile order."""
        return [s for s in self.calibration_studies
                if self.studies[s].calibration.branch_fidelity is not None]

    @property
    def gate_studies(self) -> list[str]:
        """Selected calibration studies that yield the speed gate's table
        (``calibration.gate_rule``, ``pipeline.calibration.gatetable``), in profile order."""
        return [s for s in self.calibration_studies
                if self.studies[s].calibration.gate_rule is not None]

    @property
    def calibrated_studies(self) -> list[str]:
        """Selected studies whose selector or speed-gated arms embed a calibration
        (``calibrated_by``)."""
        return [s for s, study in self.studies.items() if study.calibrated_by is not None]

    @property
    def selector_studies(self) -> list[str]:
        """Selected calibrated studies with a selector arm (they yield decisions.parquet)."""
        return [s for s in self.calibrated_studies
                if any(self.controllers[a.controller].action == "selector"
                       for a in self.studies[s].arms)]

    @property
    def boundary_studies(self) -> list[str]:
        """Selected studies with a ``boundary`` block (stage-1 scans), in profile order."""
        return [s for s, study in self.studies.items() if study.boundary is not None]

    @property
    def cross_study_families(self) -> list[str]:
        """Selected cross-study families (``studies``, contrasts with ``terms``), in
        profile order."""
        return [f for f, family in self.families.items() if family.is_cross_study]

    @cached_property
    def noise_models(self) -> model.FrozenMap:
        """``noise.yaml``'s models by id (distributions of the nuisance draws)."""
        return model.freeze(self.documents["noise.yaml"]["models"])

    @cached_property
    def gate_sets(self) -> model.FrozenMap:
        """``gates.yaml``'s gate sets by id (the integrity gates of a contrast)."""
        return model.freeze(self.documents["gates.yaml"]["gate_sets"])

    @cached_property
    def analysis(self) -> model.FrozenMap:
        """``analysis.yaml``: alpha, resamples and the statistics' settings."""
        return model.freeze(self.documents["analysis.yaml"])

    @cached_property
    def endpoints(self) -> model.FrozenMap:
        """``endpoints.yaml``: the endpoint definitions' parameters."""
        return model.freeze(self.documents["endpoints.yaml"])

    @cached_property
    def vehicle(self) -> model.FrozenMap:
        """``vehicle.yaml``: the platform's parameters (docs/platform.md)."""
        return model.freeze(self.documents["vehicle.yaml"])

    @cached_property
    def paper(self) -> model.FrozenMap:
        """``paper.yaml``: the paper's headline claims and their numbers (the report's
        claims table)."""
        return model.freeze(self.documents["paper.yaml"])

    @cached_property
    def terrain(self) -> model.FrozenMap:
        """``terrain.yaml``: the terrain profiles (docs/platform.md)."""
        return model.freeze(self.documents["terrain.yaml"])

    def contrasts(self, study: str) -> list[dict]:
        """Contrast specs (docs/interfaces.md, contrast specs) of the study's families: the
        contrast's fields as written (``arm_a``/``arm_b`` or ``weights``), its family and
        its gate set resolved from gates.yaml; plain dicts, the statistics' input."""
        return [spec for family_id, family in self.families.items()
                if family.study == study for spec in self._specs(family_id)]

    def cross_study_contrasts(self, family_id: str) -> list[dict]:
        """Contrast specs of one cross-study family (``terms`` as written; family and
        gate set resolved as in :meth:`contrasts`)."""
        return self._specs(family_id)

    def _specs(self, family_id: str) -> list[dict]:
        specs = []
        for contrast in self.families[family_id].contrasts:
            spec = {k: v for k, v in contrast.as_record().items() if k != "gates"}
            spec["family"] = family_id
            spec["gates"] = model.thaw(self.gate_sets[contrast.gates])
            specs.append(spec)
        return specs


def available_profiles(root: Path = PROTOCOL_DIR) -> list[str]:
    """Names of the profile files under ``root/profiles``."""
    return sorted(p.stem for p in (root / "profiles").glob("*.yaml"))


def load(profile: str, root: Path = PROTOCOL_DIR, stage2_lock: Path | None = None,
         validate: bool = True) -> Protocol:
    """Parse, validate (schema, then semantics) and return one profile; its located
    conditions are resolved from the stage-2 lock at ``stage2_lock`` (none read if None:
    every located condition pending).

    ``validate=False`` parses strictly but skips the schema, sanity and semantic checks:
    only for a caller that then verifies the hash against a freeze made from files that
    passed them (``freeze.load_frozen``)."""
    root = Path(root)
    prof_rel = f"profiles/{profile}.yaml"
    if not (root / prof_rel).is_file():
        raise ProtocolError(str(root / prof_rel), "", "unknown protocol profile",
                            f"available: {', '.join(available_profiles(root)) or 'none'}")
    documents = {prof_rel: parse_file(root, prof_rel, validate)}
    for rel in SHARED_FILES:
        documents[rel] = parse_file(root, rel, validate)
    selected = [("studies", s) for s in documents[prof_rel]["studies"]]
    selected += [("claims", c) for c in documents[prof_rel]["claims"]]
    if "identification" in documents[prof_rel]:
        selected.append(("identification", documents[prof_rel]["identification"]))
    for key, name in selected:
        rel = f"{key}/{name}.yaml"
        if not (root / rel).is_file():
            kind = {"studies": "study", "claims": "claim family",
                    "identification": "identification method"}[key]
            field = (key if key == "identification"
                     else f"{key}[{documents[prof_rel][key].index(name)}]")
            raise ProtocolError(str(root / prof_rel), field, f"unknown {kind}",
                                f"'{name}': no file {root / rel}")
        documents[rel] = parse_file(root, rel, validate)
    protocol = Protocol(profile, root, documents)
    if validate:
        rules.check(protocol)
    return with_stage2_lock(protocol, stage2_lock) if stage2_lock is not None else protocol


def with_stage2_lock(protocol: Protocol, stage2_lock: Path) -> Protocol:
    """``protocol`` (loaded without a lock) with its located conditions resolved from the
    stage-2 lock at ``stage2_lock``; refused if an entry was locked under another protocol
    hash or names an unknown condition (``rules.check_located``)."""
    selections = located_mod.read_stage2_lock(stage2_lock)["selections"]
    resolved = replace(protocol, stage2_selections=selections, stage2_lock=Path(stage2_lock))
    rules.check_located(resolved)
    return resolved
