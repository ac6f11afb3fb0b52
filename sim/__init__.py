"""DART-S simulator platform: PyBullet vehicle, terrain, 100 Hz run loop, controllers.

Public interface (docs/interfaces.md, run spec, run output, session spec):
``simulate(spec) -> Run``, ``Session`` for many runs in one connection, and
``python -m sim SESSION.json --runs R.parquet --trace T.parquet``.
"""

from sim.run import Run
from sim.session import Session, simulate

__all__ = ["Run", "Session", "simulate"]
