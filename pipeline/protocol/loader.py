"""Load one protocol profile: parse, validate against the JSON Schemas, resolve.

A profile (``protocol/profiles/<name>.yaml``) selects studies and claim families.
The profile's *closure* is the profile file, the shared files (``SHARED_FILES``) and
the study and claim files it selects; the closure is what the profile's hash covers
(``Protocol.sha256``) and what ``prereg.lock`` freezes.
"""

from dataclasses import dataclass, field
from functools import cache, cached_property
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from pipeline.protocol import located as located_mod
from pipeline.protocol import rules as semantics
from pipeline.protocol import sanity, strict_yaml
from pipeline.protocol.canonical import sha256_of
from pipeline.protocol.errors import ProtocolError

SCHEMA_DIR = Path(__file__).resolve().parents[2] / "workflow" / "schemas"
PROTOCOL_DIR = Path("protocol")
SHARED_FILES = ("analysis.yaml", "controllers.yaml", "endpoints.yaml", "gates.yaml",
                "noise.yaml", "paper.yaml", "terrain.yaml", "vehicle.yaml")


def schema_name(rel: str) -> str:
    """The schema (``workflow/schemas/<name>.schema.yaml``) a protocol file obeys."""
    folder, _, stem = rel.rpartition("/")
    return {"studies": "study", "claims": "claims", "profiles": "profile"}.get(
        folder, stem.removesuffix(".yaml"))


def load_schema(name: str) -> dict:
    """One JSON Schema (YAML syntax) from ``SCHEMA_DIR``, parsed once per process and
    file version (path, modification time): shared between callers, so read-only.
    Loading a protocol validates about a hundred documents against a dozen schemas."""
    path = SCHEMA_DIR / f"{name}.schema.yaml"
    if not path.is_file():
        raise ProtocolError(str(path), "", "schema file missing")
    return _parsed_schema(path, path.stat().st_mtime_ns)


@cache
def _parsed_schema(path: Path, mtime_ns: int) -> dict:
    """The parsed schema at ``path`` as of ``mtime_ns`` (the cache key's second part)."""
    return yaml.load(path.read_text(encoding="utf-8"), Loader=strict_yaml.SAFE_LOADER)


def format_path(parts) -> str:
    """``['conditions', 0, 'id']`` -> ``conditions[0].id``."""
    out = ""
    for part in parts:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _error_field(error: jsonschema.ValidationError) -> str:
    """Field path of a schema error; a missing or extra key is named itself."""
    parts = list(error.absolute_path)
    if error.validator == "required" and isinstance(error.instance, dict):
        missing = [k for k in error.validator_value if k not in error.instance]
        parts += missing[:1]
    elif error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = set(error.schema.get("properties", {}))
        extra = sorted(k for k in error.instance if k not in allowed)
        parts += extra[:1]
    return format_path(parts)


def _most_relevant(error: jsonschema.ValidationError) -> jsonschema.ValidationError:
    """Descend into a oneOf/anyOf error: the branch whose ``const`` discriminators hold
    and which has the fewest errors explains the failure best."""
    while error.context:
        branches: dict[Any, list] = {}
        for sub in error.context:
            branches.setdefault(sub.schema_path[0], []).append(sub)
        viable = [errs for errs in branches.values()
                  if not any(e.validator == "const" for e in errs)]
        if not viable:
            return jsonschema.exceptions.best_match([error])
        errs = min(viable, key=len)
        error = sorted(errs, key=lambda e: (format_path(e.absolute_path), e.validator))[0]
    return error


def _error_detail(error: jsonschema.ValidationError) -> str:
    """Message of a schema error. A ``not`` error ("X should not be valid under ...") is
    stated by the ``description`` of its schema when it has one."""
    description = error.schema.get("description") if isinstance(error.schema, dict) else None
    if error.validator == "not" and description:
        return f"{description} (got {error.instance!r})"
    return error.message


def validate(document: Any, schema: dict, file: str) -> None:
    """Raise ``ProtocolError`` for the first (by field path) schema violation."""
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(document),
                    key=lambda e: (format_path(e.absolute_path), e.validator))
    if errors:
        best = _most_relevant(max(errors, key=jsonschema.exceptions.relevance))
        raise ProtocolError(file, _error_field(best), f"schema rule '{best.validator}'",
                            _error_detail(best))


def parse_file(root: Path, rel: str) -> Any:
    """Parse and schema-validate one protocol file given relative to ``root``."""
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
    sanity.check_document(document, str(path))
    validate(document, load_schema(schema_name(rel)), str(path))
    return document


@dataclass(frozen=True)
class Protocol:
    """A validated protocol profile: ``documents`` maps closure paths to content;
    ``stage2_selections`` is the ``selections`` of the stage-2 lock at ``stage2_lock``
    when loaded (not part of the hash: it resolves located conditions,
    ``pipeline.protocol.located``); None means no lock was read (every located condition
    pending)."""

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
        """Canonical hash of the closure (see ``pipeline.canonical``)."""
        return sha256_of(self.documents)

    @cached_property
    def file_hashes(self) -> dict[str, str]:
        """Canonical hash of every closure file."""
        return {rel: sha256_of(doc) for rel, doc in sorted(self.documents.items())}

    @property
    def profile_doc(self) -> dict:
        return self.documents[f"profiles/{self.profile}.yaml"]

    @property
    def declared_studies(self) -> dict[str, dict]:
        """Selected studies by id, in profile order, as written (located conditions
        unresolved): what the semantic checks read."""
        return {s: self.documents[f"studies/{s}.yaml"] for s in self.profile_doc["studies"]}

    @cached_property
    def located(self) -> dict[tuple[str, str], located_mod.Located]:
        """(study, condition) -> stage-2 state of every located condition."""
        return located_mod.resolve(self, self.stage2_selections)

    @cached_property
    def studies(self) -> dict[str, dict]:
        """Selected studies by id, in profile order, as run: a resolved located condition
        carries the chosen stage-1 terrain and speed, a pending or point-less one is left
        out (``pipeline.located``)."""
        out = {}
        for study_id, study in self.declared_studies.items():
            if any(located_mod.is_located(c) for c in study["conditions"]):
                study = {**study, "conditions": located_mod.resolved_conditions(
                    self, study_id, self.located)}
            out[study_id] = study
        return out

    @property
    def calibration_studies(self) -> list[str]:
        """Selected studies with a ``calibration`` block, in profile order."""
        return [s for s, doc in self.studies.items() if "calibration" in doc]

    @property
    def perturbation_studies(self) -> list[str]:
        """Selected calibration studies that declare a selector perturbation audit
        (``calibration.perturbation_audit``), in profile order."""
        return [s for s in self.calibration_studies
                if "perturbation_audit" in self.studies[s]["calibration"]]

    @property
    def branch_fidelity_studies(self) -> list[str]:
        """Selected calibration studies that declare a selector branch-fidelity audit
        (``calibration.branch_fidelity``), in profile order."""
        return [s for s in self.calibration_studies
                if "branch_fidelity" in self.studies[s]["calibration"]]

    @property
    def gate_studies(self) -> list[str]:
        """Selected calibration studies that yield the speed gate's table
        (``calibration.gate_rule``, ``pipeline.gatetable``), in profile order."""
        return [s for s in self.calibration_studies
                if "gate_rule" in self.studies[s]["calibration"]]

    @property
    def calibrated_studies(self) -> list[str]:
        """Selected studies whose selector or speed-gated arms embed a calibration
        (``calibrated_by``)."""
        return [s for s, doc in self.studies.items() if "calibrated_by" in doc]

    @property
    def selector_studies(self) -> list[str]:
        """Selected calibrated studies with a selector arm (they yield decisions.parquet)."""
        return [s for s in self.calibrated_studies
                if any(self.controllers[a["controller"]]["action"] == "selector"
                       for a in self.studies[s]["arms"])]

    @property
    def boundary_studies(self) -> list[str]:
        """Selected studies with a ``boundary`` block (stage-1 scans), in profile order."""
        return [s for s, doc in self.studies.items() if "boundary" in doc]

    @property
    def families(self) -> dict[str, dict]:
        """Selected claim families by id, in profile order (both kinds: ``study`` and
        cross-study ``studies``)."""
        return {c: self.documents[f"claims/{c}.yaml"] for c in self.profile_doc["claims"]}

    @property
    def cross_study_families(self) -> list[str]:
        """Selected cross-study families (``studies``, contrasts with ``terms``), in
        profile order."""
        return [f for f, doc in self.families.items() if "studies" in doc]

    @property
    def controllers(self) -> dict[str, dict]:
        return self.documents["controllers.yaml"]["controllers"]

    @property
    def noise_models(self) -> dict[str, dict]:
        return self.documents["noise.yaml"]["models"]

    @property
    def gate_sets(self) -> dict[str, dict]:
        return self.documents["gates.yaml"]["gate_sets"]

    @property
    def analysis(self) -> dict:
        return self.documents["analysis.yaml"]

    @property
    def endpoints(self) -> dict:
        return self.documents["endpoints.yaml"]

    @property
    def vehicle(self) -> dict:
        return self.documents["vehicle.yaml"]

    @property
    def terrain(self) -> dict:
        return self.documents["terrain.yaml"]

    def contrasts(self, study: str) -> list[dict]:
        """Contrast specs (docs/interfaces.md section 5) of the study's families: the
        contrast's fields as written (``arm_a``/``arm_b`` or ``weights``), its family and
        its gate set resolved from gates.yaml."""
        return [spec for family_id, family in self.families.items()
                if family.get("study") == study for spec in self._specs(family_id)]

    def cross_study_contrasts(self, family_id: str) -> list[dict]:
        """Contrast specs of one cross-study family (``terms`` as written; family and
        gate set resolved as in :meth:`contrasts`)."""
        return self._specs(family_id)

    def _specs(self, family_id: str) -> list[dict]:
        specs = []
        for contrast in self.families[family_id]["contrasts"]:
            spec = {k: v for k, v in contrast.items() if k != "gates"}
            spec["family"] = family_id
            spec["gates"] = dict(self.gate_sets[contrast["gates"]])
            specs.append(spec)
        return specs


def available_profiles(root: Path = PROTOCOL_DIR) -> list[str]:
    """Names of the profile files under ``root/profiles``."""
    return sorted(p.stem for p in (root / "profiles").glob("*.yaml"))


def load(profile: str, root: Path = PROTOCOL_DIR, stage2_lock: Path | None = None) -> Protocol:
    """Parse, validate (schema, then semantics) and return one profile; its located
    conditions are resolved from the stage-2 lock at ``stage2_lock`` (none read if None:
    every located condition pending)."""
    root = Path(root)
    prof_rel = f"profiles/{profile}.yaml"
    if not (root / prof_rel).is_file():
        raise ProtocolError(str(root / prof_rel), "", "unknown protocol profile",
                            f"available: {', '.join(available_profiles(root)) or 'none'}")
    documents = {prof_rel: parse_file(root, prof_rel)}
    for rel in SHARED_FILES:
        documents[rel] = parse_file(root, rel)
    selected = [("studies", s) for s in documents[prof_rel]["studies"]]
    selected += [("claims", c) for c in documents[prof_rel]["claims"]]
    for key, name in selected:
        rel = f"{key}/{name}.yaml"
        if not (root / rel).is_file():
            index = documents[prof_rel][key].index(name)
            kind = "study" if key == "studies" else "claim family"
            raise ProtocolError(str(root / prof_rel), f"{key}[{index}]", f"unknown {kind}",
                                f"'{name}': no file {root / rel}")
        documents[rel] = parse_file(root, rel)
    selections = located_mod.read_stage2_lock(stage2_lock)["selections"]
    protocol = Protocol(profile, root, documents, selections,
                        Path(stage2_lock) if stage2_lock is not None else None)
    semantics.check(protocol)
    return protocol
