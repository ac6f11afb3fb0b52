"""Fixtures: a private copy of the repository's protocol/ in a temp dir."""

import shutil
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]


TEST_PROTOCOL = REPO / "tests" / "protocol"
"""The ci test protocol: profiles/ci.yaml, its studies and claims, links to protocol/'s
shared files, and its own prereg.lock."""


REPOSITORY_PROFILES = ("ci", "default", "full", "identify", "identify_ci")
"""Every profile of the repository: the paper's (protocol/) and the ci test profile."""


def repository_protocol(profile: str) -> Path:
    """The directory a repository profile lives in: tests/protocol for the test profiles
    (ci, identify_ci), else protocol/."""
    return TEST_PROTOCOL if profile in ("ci", "identify_ci") else REPO / "protocol"


def copy_protocol(parent: Path) -> Path:
    """``parent/protocol``: a copy of protocol/ (without its lock) with the test protocol's
    profiles, studies, claims and identification methods added, so that every profile
    loads from it."""
    target = parent / "protocol"
    shutil.copytree(REPO / "protocol", target, ignore=shutil.ignore_patterns("prereg.lock"))
    for folder in ("profiles", "studies", "claims", "identification"):
        shutil.copytree(TEST_PROTOCOL / folder, target / folder, dirs_exist_ok=True)
    return target


@pytest.fixture
def protocol_dir(tmp_path: Path) -> Path:
    """One directory a test may edit freely (:func:`copy_protocol`)."""
    return copy_protocol(tmp_path)


class _FullDumper(yaml.SafeDumper):
    """Writes every value out, also one that appears twice (PyYAML would write an anchor
    and an alias, which protocol files may not contain)."""

    def ignore_aliases(self, data) -> bool:
        return True


def dump_yaml(document) -> str:
    """YAML text of ``document`` in document key order, with no anchors or aliases."""
    return yaml.dump(document, Dumper=_FullDumper, sort_keys=False)


def edit_yaml(path: Path, change) -> None:
    """Parse ``path``, apply ``change(document)`` in place, write it back."""
    document = yaml.safe_load(path.read_text(encoding="utf-8"))
    change(document)
    path.write_text(dump_yaml(document), encoding="utf-8")
