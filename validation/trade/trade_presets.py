"""The step presets derived from the ensembles, and the check that solver/scene/step_presets.hpp agrees.

  reference  the step the others are measured against: the smallest step of the study
             (make_trade_scenes.STUDY.knobs["dt"][0])
  fast       the largest step such that it and every step between it and the reference completed
             on every seed and are "indistinguishable" (trade_stats.verdict) from the reference in
             every macroscopic measure of every family the step is studied on (PRESET_KNOBS:
             constant stress without damage, constant volume with damage); the reference when none is
  balanced   of the steps from the reference to fast, the one nearest the geometric middle
             sqrt(reference x fast) (the smaller on a tie): half the saving of fast in log cost, with
             twice its margin in the step

A measure whose paired shift is "inconclusive" (the interval contains zero but is too wide for the
seed spread: on a chaotic measure ten seeds give a paired half-width of about one seed spread) is free
only when the trend pooled over the steps from the reference to this one (trade_ensembles.trend_rows,
trade_stats.trend_shift) is indistinguishable; "biased" ends the search. Standard library only.
"""

import math
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE.parent / "shear"))
sys.path.insert(0, str(REPO / "workflow"))
import costs as wcosts  # noqa: E402
import make_scenes as ms  # noqa: E402
import make_trade_scenes as mts  # noqa: E402

PRESET_KNOBS = ["cs.dt", "cv.dt"]
HEADER = REPO / "solver" / "scene" / "step_presets.hpp"


def trend_of(rows, row):
    """The trend row (knob <knob>.trend) of the same step and measure, or None."""
    return next((t for t in rows if t.knob == row.knob + ".trend" and t.setting == row.setting and t.measure == row.measure), None)


def measure_free(rows, row):
    """A macroscopic measure is free at a step when its paired shift is indistinguishable, or when the
    paired interval contains zero but is too wide to tell (inconclusive: chaos, ten seeds) and the
    trend pooled over every step from the reference to this one is indistinguishable."""
    if row.verdict == "indistinguishable":
        return True
    trend = trend_of(rows, row)
    return row.verdict == "inconclusive" and trend is not None and trend.verdict == "indistinguishable"


def free(rows, step, knobs=PRESET_KNOBS):
    """(free, reasons): whether every macroscopic measure of the step is free (measure_free) and complete."""
    mine = [r for r in rows if r.knob in knobs and r.setting == step and r.kind == "macroscopic"]
    reasons = [f"{r.knob} {r.measure}: {r.verdict or 'no interval'}"
               + (f", trend {trend_of(rows, r).verdict or 'no interval'}" if trend_of(rows, r) else "")
               for r in mine if not measure_free(rows, r)]
    reasons += sorted({f"{r.knob}: not every seed completed" for r in mine if not r.complete})
    missing = [k for k in knobs if not any(r.knob == k for r in mine)]
    reasons += [f"{k}: no result" for k in missing]
    return not reasons, reasons


def derive(rows, steps=None, knobs=PRESET_KNOBS):
    """{"reference": step, "balanced": step, "fast": step} and {step: reasons it is not free}; the
    steps default to those of the study (make_trade_scenes.STUDY), the knobs to PRESET_KNOBS."""
    steps = sorted(steps or mts.STUDY.knobs["dt"])
    ref, fast, why = steps[0], steps[0], {}
    for s in steps[1:]:
        ok, reasons = free(rows, s, knobs)
        if not ok:
            why[s] = reasons
            break
        fast = s
    middle = math.sqrt(ref * fast)
    candidates = [s for s in steps if ref <= s <= fast]
    balanced = min(candidates, key=lambda s: (abs(math.log(s / middle)), s))
    return {"reference": ref, "balanced": balanced, "fast": fast}, why


def solver_presets(header=HEADER):
    """{name: dt_fraction} of solver/scene/step_presets.hpp."""
    return {name: float(v) for name, v in re.findall(r'\{"(\w+)",\s*([0-9.eE+-]+)\}', Path(header).read_text())}


def disagreement(derived, solver):
    """Lines naming each preset whose solver value differs from the derived one (empty: they agree)."""
    return [f"preset {n}: step_presets.hpp has dt_fraction {solver.get(n)}, the ensembles give {v}"
            for n, v in derived.items() if solver.get(n) is None or abs(solver[n] - v) > 1e-12]


def table(derived, rows, knobs=PRESET_KNOBS):
    """Text lines: each preset, its step, the shifts of its macroscopic measures and its cost."""
    lines = []
    for name in ("fast", "balanced", "reference"):
        step = derived[name]
        mine = [r for r in rows if r.knob in knobs and r.setting == step]
        cost = ", ".join(f"{k} {next((r.cost_s for r in mine if r.knob == k), math.nan):.3g} s" for k in knobs)
        shifts = "; ".join(f"{r.knob} {r.measure} {r.shift:+.3g} [{r.shift_ci_low:+.3g}, {r.shift_ci_high:+.3g}] "
                           f"(seed spread {r.spread:.3g}, {r.verdict})" for r in mine if r.kind == "macroscopic")
        lines.append(f"{name}: dt_fraction {step}; CPU per run {cost}; shift against {derived['reference']}: {shifts or 'none'}")
    return lines


def paper_saving(fast, table=None):
    """(CPU s of the paper matrix's shear runs in workflow/costs.json, CPU s saved if they ran at the
    fast step instead of make_scenes' shear step): the cost of a run goes as 1 / dt (its steps)."""
    table = table or wcosts.load()
    shear = [e["cpu_s"] for k, e in table.get("cases", {}).items()
             if k.startswith("paper/") and ("_cs_" in k or "_cv_" in k)]
    now = sum(shear)
    return now, now * (1 - ms.COMMON["shear_dt_fraction"] / fast)
