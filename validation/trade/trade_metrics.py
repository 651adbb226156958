"""The measures of one trade-study run (a shear_metrics.Run), each a number of its own (not a change
against another run: trade_ensembles.py takes the ensemble means and the shifts).

Macroscopic (what a user reads off a shear test; chaotic: a change of step or velocity gives another
realisation, so only their ensemble means can converge):
  peak      peak shear force over the load
  steady    steady shear force over the load (mean over the last 2/3 of the shear)
  profile   mean over the 10 layers of the layers' final horizontal displacement over the shear
            displacement (1: the bed moves with the floor; 0: with the top; the shear band's height)
  dilation  final upward displacement of the top boundary over the mean grain size d (constant stress)
  normal    steady normal force on the floor over the load (constant volume: the top is held)
  B         final breakage factor (paper D50; damage cases)
Deterministic (a clean order in the step):
  energy_residual  largest |energy audit residual| of the run, relative to the input
  divergence       (short runs) rms distance over the discs between the final positions of the run and
                   of the reference step's run of the same seed, over d (trade_ensembles.py)
The load is the platen force of the case's width (33.3 N per 15 mm, factor load_N), so runs of different widths compare.
Standard library only.
"""

import math
from pathlib import Path

from validation.shear.shear_metrics import read_csv, read_meta
from validation.trade import make_trade_scenes as mts

MACROSCOPIC = ["peak", "steady", "profile", "dilation", "normal", "B"]
DETERMINISTIC = ["energy_residual", "divergence"]
TEXT = {"peak": "peak shear force / load", "steady": "steady shear force / load",
        "profile": "mean layer displacement / shear displacement", "dilation": "final dilation / d",
        "normal": "steady normal force / load", "B": "final breakage factor B",
        "energy_residual": "largest |energy audit residual|", "divergence": "final position distance to the reference step / d"}


def kind(measure):
    return "macroscopic" if measure in MACROSCOPIC else "deterministic"


def observables(run, factors):
    """{measure: value} of one completed run, by its scene's factors (make_trade_scenes.shear_text)."""
    obs = {"energy_residual": run.max_abs_energy_residual()} if run.has("energy_residual_rel") else {}
    if factors.get("duration_dt_crit"):
        return obs  # a short run: only its divergence (against another run) and its energy audit
    load, d = factors["load_N"], mts.grain_diameter()
    obs["peak"] = run.peak_shear_force() / load
    obs["steady"] = run.steady_mean(run.shear_force()) / load
    if run.layers:
        obs["profile"] = sum(row["mean_dx_m"] for row in run.layers) / len(run.layers) / run.shear_displacement()[-1]
    if factors["bc"] == "cs":
        obs["dilation"] = run.dilation()[-1] / d
    else:
        obs["normal"] = run.steady_mean(run.floor_normal_force()) / load
    if factors["damage"] and run.has("breakage_factor_paper_d50"):
        obs["B"] = run.column("breakage_factor_paper_d50")[-1]
    return obs


def final_positions(folder):
    """{disc id: (x, y)} of a run's state_final.csv, and the periodic width (None if not periodic)."""
    path = Path(folder) / "state_final.csv"
    width = read_meta(path).get("periodic_width_m")
    return {int(r["id"]): (r["x"], r["y"]) for r in read_csv(path)}, float(width) if width else None


def divergence(folder, reference_folder, d):
    """rms over the discs of |position - reference position| / d (minimum image in a periodic x)."""
    a, width = final_positions(folder)
    b, _ = final_positions(reference_folder)
    if set(a) != set(b):
        raise ValueError(f"{folder} and {reference_folder} hold different discs")
    total = 0.0
    for i, (xb, yb) in b.items():
        dx = a[i][0] - xb
        if width:
            dx -= width * round(dx / width)
        total += dx * dx + (a[i][1] - yb) ** 2
    return math.sqrt(total / len(b)) / d


def bed(prep_folder):
    """Measured bed height (the top boundary above the valley bottoms) and mean grain size
    (diameter of the mean grain area) of a prepared sample."""
    state = Path(prep_folder) / "state_final.csv"
    height = float(read_meta(state)["wall top y_m"])
    discs = read_csv(state)
    grains = len({int(d["cluster"]) for d in discs})
    area = sum(math.pi * d["radius"] ** 2 for d in discs)
    return height, 2 * math.sqrt(area / (math.pi * grains))
