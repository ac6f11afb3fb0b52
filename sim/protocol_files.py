"""The protocol's YAML files sim reads itself: protocol/vehicle.yaml (sim.vehicle) and the
``mesh`` section of protocol/terrain.yaml (sim.terrain), each parsed once per process.

They are parsed with libyaml's safe loader where PyYAML was built with it (the documents
``yaml.safe_load`` gives, about ten times faster), else with PyYAML's own.
"""

from pathlib import Path
from typing import Any

import yaml

PROTOCOL_DIR = Path(__file__).resolve().parents[1] / "protocol"
YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_yaml(path: Path) -> Any:
    """The YAML document at ``path`` (a safe load: plain data only)."""
    return yaml.load(Path(path).read_text(encoding="utf-8"), Loader=YAML_LOADER)
