"""Fixtures: a private copy of the repository's protocol/ in a temp dir."""

import shutil
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def protocol_dir(tmp_path: Path) -> Path:
    """A copy of protocol/ (without its lock) that a test may edit freely."""
    target = tmp_path / "protocol"
    shutil.copytree(REPO / "protocol", target, ignore=shutil.ignore_patterns("prereg.lock"))
    return target


def edit_yaml(path: Path, change) -> None:
    """Parse ``path``, apply ``change(document)`` in place, write it back."""
    document = yaml.safe_load(path.read_text(encoding="utf-8"))
    change(document)
    path.write_text(yaml.safe_dump(document, sort_keys=False), encoding="utf-8")
