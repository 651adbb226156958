"""The interface every solver's adapter implements (docs/acceptance.md, "Adapters"):

    translate(run) -> Translation   the solver's input for one resolved run (files, command), with every
                                    mismatch of the mapping it could not remove; or raises Refused(reason)
    execute(translation, folder) -> Trace   runs it and reads back the probes (validation/acceptance/trace.py)
    refuse_need(need) -> reason or None      a feature a case or check needs (docs/acceptance.md lists them)

plus `name`, `version()` and `mapping()` (the choices the adapter made, as text lines), which every result
records. A resolved run (ResolvedRun) is solver-neutral: the scene in dem2d's scene keys with the time step
resolved to dt_s, the step count, the probed discs and the probe interval."""
from dataclasses import dataclass, field

# The features beyond the linear contact law that a case or a check may need (docs/acceptance.md).
NEEDS = {
    "sliding_work": "the sliding work of Eq. 2 per disc and per run",
    "energy_ledger": "an energy ledger booking frictional and viscous dissipation",
    "bonds": "bonds with normal and tangential springs acting at the shared contact point",
    "clusters": "the paper's catalogue clusters",
    "declustering": "declustering by Table 1 or by rigid sub-assemblies",
    "sliding_work_damage": "the breakage criterion of Eq. 1 (W_i >= W0 V_i)",
    "overstress_damage": "breakage by bond overstress",
    "breakage_factor": "the breakage factor B = D50i / D50f (Eq. 3-5)",
    "glued_walls": "discs glued to walls, moving with them without rotation",
    "load_walls": "walls under a dead load, free along their normal",
    "blow_up_detection": "detection of a numerical blow-up",
}


class Refused(Exception):
    """The adapter cannot translate this run or check; the message is the reason."""


@dataclass
class ResolvedRun:
    id: str
    scene: dict          # dem2d scene keys; time = {dt_s, duration_s}
    dt: float
    steps: int
    probes: list         # disc ids (input order)
    probe_interval: int  # steps
    walls: list = field(default_factory=list)  # names of walls whose final force and displacement are traced


@dataclass
class Translation:
    run: ResolvedRun
    files: dict                                      # name -> text, written into the run's folder
    mismatches: list = field(default_factory=list)   # what the mapping could not make equal, as sentences
    extra: dict = field(default_factory=dict)        # what execute() needs to read the output back


class Adapter:
    name = "?"

    def version(self):
        raise NotImplementedError

    def mapping(self):
        return []

    def refuse_need(self, need):
        return None

    def translate(self, run):
        raise NotImplementedError

    def execute(self, translation, folder):
        raise NotImplementedError
