"""The step presets derived from the ensembles, and the check that solver/scene/step_presets.hpp agrees.

  reference  the step the others are measured against: the smallest step of the study
             (make_trade_scenes.STUDY.knobs["dt"][0])
  fast       the largest step such that it and every step between it and the reference completed
             on every seed and are "indistinguishable" (trade_stats.verdict) from the reference in
             every macroscopic measure of every family the step is studied on (PRESET_KNOBS:
             constant stress without damage, constant volume with damage); the reference when none is
  balanced   the largest step from the reference to fast at which the energy audit also stays within
             the shear campaigns' tolerance in every family (audit_within): free in every macroscopic
             measure AND in the audit, the step the campaigns may use; fast trades the audit's
             precision (its residual is reported beside it)

A measure is free at a step when the step's pairs show no bias (the paired t test at ALPHA divided
by the step's number of macroscopic measures, Bonferroni: a chance "biased" among nine 95 % intervals
is expected in a third of the ensembles of a step without bias, and would end the search) and either
the paired shift or the trend over all steps is indistinguishable. On a chaotic measure ten seeds give
a paired half-width of about one seed spread, so it is the trend (trade_ensembles.trend_rows: one line
in the step through every run, blocked by seed; trade_stats.trend_shift) that can show such a measure
free. Claiming "free" needs every measure to pass (an intersection of tests, each at 95 %: no
correction). The search ends at the first step that is not free. Standard library only.
"""

import math
import re
from pathlib import Path

from validation.shear import make_scenes as ms
from validation.trade import make_trade_scenes as mts
from validation.trade import trade_stats as ts
from workflow import costs as wcosts

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

PRESET_KNOBS = ["cs.dt", "cv.dt"]
ALPHA = 1 - ts.LEVEL  # the test level of a bias claim, before the Bonferroni division
# the shear campaigns' energy-audit check (validation/shear/shear_report.py, check 4): every run's
# largest |residual| below 1e-3 of the input
AUDIT_TOLERANCE = 1e-3
HEADER = REPO / "solver" / "scene" / "step_presets.hpp"


def trend_of(rows, row):
    """The trend row (knob <knob>.trend) of the same step and measure, or None."""
    return next((t for t in rows if t.knob == row.knob + ".trend" and t.setting == row.setting and t.measure == row.measure), None)


def bias_shown(row, tests):
    """The step's pairs show a bias in this measure: its paired t test rejects a zero shift at
    ALPHA / tests (Bonferroni over the step's `tests` macroscopic measures: with nine measures at 5 %
    each, a step without any bias would show one in about a third of the ensembles)."""
    p = ts.shift_p_value(row.shift, row.shift_ci_low, row.shift_ci_high, row.seeds)
    return not math.isnan(p) and p < ALPHA / max(tests, 1)


def measure_free(rows, row, tests=1):
    """A macroscopic measure is free at a step when its pairs show no bias (bias_shown) and either its
    paired shift or the trend over all steps (trade_ensembles.trend_rows) is indistinguishable."""
    if bias_shown(row, tests):
        return False
    trend = trend_of(rows, row)
    return row.verdict == "indistinguishable" or (trend is not None and trend.verdict == "indistinguishable")


def free(rows, step, knobs=PRESET_KNOBS):
    """(free, reasons): whether every macroscopic measure of the step is free (measure_free) and complete."""
    mine = [r for r in rows if r.knob in knobs and r.setting == step and r.kind == "macroscopic"]
    tests = len(mine)
    reasons = [f"{r.knob} {r.measure}: {'bias shown, ' if bias_shown(r, tests) else ''}pairs {r.verdict or 'no interval'}"
               + (f", trend {trend_of(rows, r).verdict or 'no interval'}" if trend_of(rows, r) else "")
               for r in mine if not measure_free(rows, r, tests)]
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
    within = [s for s in steps if ref <= s <= fast and audit_within(rows, s, knobs)]
    balanced = max(within) if within else ref
    return {"reference": ref, "balanced": balanced, "fast": fast}, why


def audit_within(rows, step, knobs=PRESET_KNOBS, tolerance=AUDIT_TOLERANCE):
    """Every family's energy audit at the step within the shear campaigns' tolerance: the upper end of
    the 95 % interval of the ensemble mean of the runs' largest |residual| at most `tolerance`."""
    mine = [r for r in rows if r.knob in knobs and r.setting == step and r.measure == "energy_residual"]
    return len(mine) == len(knobs) and all(r.ci_high <= tolerance for r in mine)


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
