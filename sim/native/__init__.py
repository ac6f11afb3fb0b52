"""The compiled per-sub-step force kernel (``forces.c``; docs/platform.md, compiled force
kernel).

``forces.c`` is the C form of ``sim.physics.forces.ForceLaws`` and of the constant-time
``sim.terrain.Terrain.nearest_point``; ``python -m sim.native.build`` compiles it into the
virtual environment as the extension module ``dart_s_forces`` (``make`` does that when it
builds ``.venv``).  The module carries the SHA-256 of the source it was built from;
``load`` refuses a module built from another ``forces.c`` than this checkout's, so the
code stamps (which hash ``forces.c`` with the Python sources) always describe the code
that ran.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path
from types import ModuleType

SOURCE = Path(__file__).with_name("forces.c")
MODULE = "dart_s_forces"
REBUILD = "run `make .venv/.native-built` (python -m sim.native.build)"


class NativeKernelError(ImportError):
    """The compiled kernel is missing or was built from another source."""


def source_sha256() -> str:
    """SHA-256 of this checkout's ``forces.c``."""
    return hashlib.sha256(SOURCE.read_bytes()).hexdigest()


@functools.cache
def load() -> ModuleType:
    """The compiled kernel, checked to be built from this checkout's ``forces.c``."""
    try:
        module = __import__(MODULE)
    except ImportError as exc:
        raise NativeKernelError(f"the compiled force kernel {MODULE} is not built: "
                                f"{REBUILD}") from exc
    ours = source_sha256()
    if module.SOURCE_SHA256 != ours:
        raise NativeKernelError(
            f"{module.__file__} was built from another {SOURCE.name} "
            f"(sha256 {module.SOURCE_SHA256[:12]}…, this checkout's {ours[:12]}…): {REBUILD}")
    return module
