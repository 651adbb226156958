"""The ensembles of the trade study: per knob, setting and measure the mean over the seeds with its
interval, the shift against the knob's reference setting with its interval, the seed spread and the
verdict (trade_stats.py), and their CSV `ensembles.csv`.

A knob is named `<family>.<knob>` (cs.dt, cv.dt, short120.dt, cs.velocity, ...): the same knob on
another family is another ensemble. The setting of seed k is paired with the reference setting of
seed k when both start from the same prepared sample (the factor `sample`); otherwise (the number of
grains) the two ensembles are independent and the shift is Welch's. Only completed runs enter; a
setting with a run that did not complete says so in `complete` (and trade_presets.py never picks it).
Standard library only.
"""

import math
import statistics
from dataclasses import dataclass
from pathlib import Path

from validation.trade import make_trade_scenes as mts
from validation.trade import trade_metrics as tm
from validation.trade import trade_stats as ts

HEADER = "knob,setting,seeds,measure,mean,ci_low,ci_high,shift,shift_ci_low,shift_ci_high,verdict"


@dataclass
class Row:
    knob: str          # <family>.<knob>
    setting: object
    reference: object  # the knob's reference setting
    seeds: int         # seeds in the shift (pairs when paired)
    measure: str
    mean: float
    ci_low: float
    ci_high: float
    shift: float
    shift_ci_low: float
    shift_ci_high: float
    spread: float      # standard deviation over the seeds of the reference setting
    paired: bool
    verdict: object    # trade_stats.VERDICTS, or None without an interval
    cost_s: float      # mean CPU s of the setting's runs
    complete: bool     # every run of the setting completed

    @property
    def kind(self):
        return tm.kind(self.measure)

    def csv(self):
        num = lambda v: "" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.6g}"  # noqa: E731
        return ",".join([self.knob, str(self.setting), str(self.seeds), self.measure] + [num(v) for v in (
            self.mean, self.ci_low, self.ci_high, self.shift, self.shift_ci_low, self.shift_ci_high)] + [self.verdict or ""])


def settings_of(cases, family, knob):
    """{setting: {seed: Case}} of every case of `family` that is a setting of `knob`."""
    out = {}
    for c in cases.values():
        if c.family == family and knob in c.member_of:
            out.setdefault(c.knobs[knob], {})[c.seed] = c
    return out


def knobs_of(cases):
    """{(family, knob): reference setting} over the cases' factors, in the order of the scenes."""
    out = {}
    for c in cases.values():
        for knob in c.member_of:
            out.setdefault((c.family, knob), c.factors["reference"][knob])
    return out


def ordered(settings, ref):
    """The reference first, then the others (numbers ascending)."""
    return [ref] + sorted((s for s in settings if s != ref), key=lambda s: (isinstance(s, str), s))


def add_divergence(cases):
    """The short runs' distance to the reference step's run of the same family and seed."""
    for (family, knob), ref_setting in knobs_of(cases).items():
        by_setting = settings_of(cases, family, knob)
        ref = by_setting.get(ref_setting, {})
        for runs in by_setting.values():
            for seed, c in runs.items():
                r = ref.get(seed)
                if c.factors.get("duration_dt_crit") and c.completed and r is not None and r.completed:
                    c.obs["divergence"] = tm.divergence(c.folder, r.folder, mts.grain_diameter())


def ensembles(cases):
    """Rows of every (family.knob, setting, measure) with at least one completed run."""
    add_divergence(cases)
    rows = []
    for (family, knob), ref_setting in knobs_of(cases).items():
        by_setting = settings_of(cases, family, knob)
        ref = {s: c for s, c in by_setting.get(ref_setting, {}).items() if c.completed}
        for setting in ordered(by_setting, ref_setting):
            runs = by_setting[setting]
            done = {s: c for s, c in runs.items() if c.completed}
            if not done:
                continue
            costs = [c.cost for c in done.values() if c.cost is not None]
            cost = statistics.fmean(costs) if costs else math.nan
            measures = sorted({m for c in done.values() for m in c.obs}, key=(tm.MACROSCOPIC + tm.DETERMINISTIC).index)
            for m in measures:
                x = {s: c.obs[m] for s, c in done.items() if m in c.obs}
                r = {s: c.obs[m] for s, c in ref.items() if m in c.obs}
                mean, lo, hi = ts.mean_interval(list(x.values()))
                common = set(x) & set(r)
                paired = bool(common) and all(ref[s].sample == done[s].sample for s in common)
                shift, slo, shi, n = ts.paired_shift(x, r) if paired else ts.welch_shift(x.values(), r.values())
                spread = ts.seed_spread(r.values())
                rows.append(Row(f"{family}.{knob}", setting, ref_setting, n, m, mean, lo, hi, shift, slo, shi, spread,
                                paired, ts.verdict(slo, shi, spread), cost, len(done) == len(runs)))
        rows += trend_rows(family, knob, ref_setting, by_setting, rows)
    return rows


def trend_rows(family, knob, ref_setting, by_setting, rows):
    """Knob `<family>.<knob>.trend`: for each numeric setting beyond the reference and each macroscopic
    measure, the shift at that setting predicted by one straight line in the setting fitted to every
    run of every numeric setting of the knob, blocked by seed (trade_stats.trend_shift), with its
    verdict. The line assumes the shift grows linearly in the setting (a consistent integrator's
    leading error term): it leans towards a bias at the largest settings (conservative at the smaller
    ones) but underestimates a step-like shift present from the smallest settings on, which only the
    pairs of each setting (the knob's own rows) can show.
    Only for paired knobs (the seeds of every setting start from the same samples); the grain count
    makes new samples and has none."""
    if not isinstance(ref_setting, (int, float)) or isinstance(ref_setting, bool):
        return []
    out = []
    mine = [r for r in rows if r.knob == f"{family}.{knob}" and r.kind == "macroscopic" and r.setting != ref_setting]
    for r in mine:
        if not r.paired or not isinstance(r.setting, (int, float)):
            continue
        points = [(seed, setting, c.obs[r.measure]) for setting, runs in by_setting.items() if isinstance(setting, (int, float))
                  for seed, c in runs.items() if c.completed and r.measure in c.obs]
        shift, slo, shi, df = ts.trend_shift(points, ref_setting, r.setting)
        seeds = len({k for k, _, _ in points})
        out.append(Row(f"{family}.{knob}.trend", r.setting, ref_setting, seeds, r.measure, r.mean, r.ci_low, r.ci_high,
                       shift, slo, shi, r.spread, True, ts.verdict(slo, shi, r.spread), r.cost_s, r.complete))
    return out


def incomplete(cases):
    """The cases that did not complete, with why."""
    return [(c.name, c.status, c.reason) for c in cases.values() if not c.completed]


def write_csv(rows, path):
    Path(path).write_text(HEADER + "\n" + "".join(r.csv() + "\n" for r in rows))
