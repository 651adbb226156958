"""The cases of a trade-study campaign as the statistics read them: factors, status, cost, measures.

The campaign's scene folder lists its cases; a case's factors are the [case] table of the scene.toml
in its run folder (validation/cases.py), or of its scene when it has not run; its outputs are in
RUNS/<scene stem>/ (the workflow's folder of the case). Cases without a `family` factor (the
preparations) are not cases of the statistics. Standard library only.
"""

import json
from pathlib import Path

from validation.cases import run_factors, scene_factors
from validation.shear.shear_metrics import Run
from validation.trade import trade_metrics as tm


def read_factors(scene, runs_dir):
    """The factors of the case of a scene: from its run folder when it ran, else from the scene; None
    for a preparation."""
    f = run_factors(Path(runs_dir) / Path(scene).stem) or scene_factors(scene)
    return f if f and "family" in f else None


class Case:
    """One case: its factors and, when it completed, its measures (trade_metrics.observables)."""

    def __init__(self, name, factors, folder):
        self.name, self.folder, self.factors = name, Path(folder), factors
        self.family, self.seed, self.sample = factors["family"], factors["seed"], factors["sample"]
        self.knobs, self.member_of = factors["knobs"], factors["member_of"]
        prov = self._json("provenance.json")
        self.status, self.reason = prov.get("status", "no result"), prov.get("reason", "")
        self.summary = self._json("summary.json")
        self.completed = self.status == "completed"
        self.obs = tm.observables(Run(self.folder), factors) if self.completed else {}

    def _json(self, name):
        path = self.folder / name
        return json.loads(path.read_text()) if path.exists() else {}

    @property
    def cost(self):
        """The solver's own CPU seconds of the run (summary.json cpu_s)."""
        return self.summary.get("cpu_s")


def load_cases(scenes_dir, runs_dir):
    """{name: Case} of every scene of the folder that has factors."""
    cases = {}
    for scene in sorted(Path(scenes_dir).glob("*.toml")):
        factors = read_factors(scene, runs_dir)
        if factors is not None:
            cases[scene.stem] = Case(scene.stem, factors, Path(runs_dir) / scene.stem)
    return cases


def campaign_cpu(scenes_dir, runs_dir):
    """(CPU s over all segments, summed wall s, number of cases) from the provenance.json of every
    scene of the campaign (preparations included; a folder of a case no longer in the campaign is
    not counted): what the campaign measured itself."""
    cpu = wall = 0.0
    n = 0
    for scene in Path(scenes_dir).glob("*.toml"):
        prov = Path(runs_dir) / scene.stem / "provenance.json"
        if not prov.exists():
            continue
        p = json.loads(prov.read_text())
        cpu += p.get("cpu_s_all_segments") or p.get("cpu_s") or 0.0
        wall += sum(s.get("wall_s", 0.0) for s in p.get("segments", [])) or p.get("wall_s") or 0.0
        n += 1
    return cpu, wall, n
