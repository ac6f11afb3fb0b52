"""Physical effects a plain rigid-body car lacks (tracker issue 7, part 1).

Each module holds one declared option of ``protocol/vehicle.yaml`` ``physics:``: its
parameters (a frozen dataclass, ``enabled`` switches it) and the force or torque law.
``sim.world`` applies them every 1 ms sub-step; docs/platform.md gives the physical basis
and the source of every coefficient.
"""
