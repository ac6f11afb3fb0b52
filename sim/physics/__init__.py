"""Physical effects a plain rigid-body car lacks (docs/platform.md, physics options).

Each module holds one declared option of ``protocol/vehicle.yaml`` ``physics:``: its
parameters (a frozen dataclass, ``enabled`` switches it) and the force or torque law.
``sim.world`` applies them every 1 ms sub-step; docs/platform.md gives the physical basis
and the source of every coefficient.
"""
