"""What a solver's run hands the measurements (validation/acceptance/measures.py), whatever the solver:
per probed disc and probe step the time, position (x_image: periodic images crossed), orientation, the
whole-step velocities and spin, the force and torque of its contacts (no gravity) and, where the solver
keeps it, the sliding work of Eq. 2; and at the end of the run the totals a solver may book (the run's
sliding work once per contact, the energy ledger's dissipation, the walls' forces and displacements)."""
from dataclasses import dataclass, field

DISC_FIELDS = ("step", "t", "x", "y", "x_image", "theta", "vx", "vy", "omega", "fx", "fy", "torque", "sliding_work")


@dataclass
class Trace:
    solver: str
    dt: float
    steps: int
    discs: dict = field(default_factory=dict)   # disc id -> {field: [values per probe step]}
    totals: dict = field(default_factory=dict)  # name -> value at the end ("sliding_work_J", "wall.floor.fy_N", ...)

    def disc(self, i):
        return self.discs[i]

    def add_row(self, disc, row):
        d = self.discs.setdefault(disc, {f: [] for f in DISC_FIELDS})
        for f in DISC_FIELDS:
            d[f].append(row.get(f))
