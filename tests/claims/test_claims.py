"""The claims' metrics (validation/claims/) and the study's verdict rule (validation/study/verdicts.py)
on synthetic runs with known answers. Each metric that gave a false verdict before issue 27 is shown
on an input where the old definition (re-stated here as OLD_*) gives that false verdict and the new
one does not. Standard library only."""

import math
import statistics
import unittest

from validation.claims import angularity, breakage_rate, shear_zone, unique_relation, usability
from validation.claims.claim_table import load_claims, summarise
from validation.claims.cv_cs_ratio import cv_cs_ratios
from validation.claims.damage_effects import damage_shear_drop
from validation.study import scorecard, verdicts


class FakeRun:
    """A shear run: sliding work per area W, breaks(W) and B(W) on the same rows, and forces."""

    def __init__(self, w, breaks, b=None, shear=None, normal=None):
        self.w, self.n = list(w), list(breaks)
        self.b = list(b) if b is not None else [1.0 + 0.002 * k for k in self.n]   # B - 1 proportional to the breaks
        rows = len(self.w)
        self.shear = list(shear) if shear is not None else [10.0] * rows
        self.normal = list(normal) if normal is not None else [20.0] * rows

    def column(self, key):
        return {"sliding_work_per_area_J_m2": self.w, "breaks": self.n, "breakage_factor_paper_d50": self.b,
                "floor_dx_m": [k * 1e-4 for k in range(len(self.w))]}[key]

    def has(self, key):
        return key in ("sliding_work_per_area_J_m2", "breaks", "breakage_factor_paper_d50")

    def shear_force(self):
        return self.shear

    def floor_normal_force(self):
        return self.normal

    def peak_shear_force(self):
        return max(self.shear)

    def steady_mean(self, values, start_fraction=1 / 3):
        k = int(len(values) * start_fraction)
        return statistics.fmean(values[k:])


def constant_rate_run(events, w_end=100.0, rows=101, onset=0.0):
    """Breaks at a constant rate per unit work after `onset` (a fraction of w_end), ending at `events`."""
    w = [w_end * k / (rows - 1) for k in range(rows)]
    return FakeRun(w, [events * max(0.0, (x / w_end - onset) / (1 - onset)) for x in w])


class Verdicts(unittest.TestCase):
    band = (0.7, 0.99)

    def verdict(self, values, kind="ratio"):
        return verdicts.decide(verdicts.interval(values, kind), *self.band)

    def test_inside_outside_straddling_and_too_few(self):
        self.assertEqual(self.verdict([0.80, 0.82, 0.79, 0.81]), "reproduced")
        self.assertEqual(self.verdict([1.10, 1.12, 1.09, 1.11]), "differs")
        self.assertEqual(self.verdict([0.95, 1.02, 0.97, 1.01]), "inconclusive")
        self.assertEqual(self.verdict([0.80, 0.82]), "not tested")

    def test_the_rule_is_symmetric(self):
        # the rule before issue 27: one seed outside the band -> differs, every seed inside -> reproduced
        def old(values):
            return "differs" if any(not self.band[0] <= v <= self.band[1] for v in values) else "reproduced"
        seeds = [0.95, 1.02, 0.97, 1.01]      # two seeds either side of the edge 0.99
        self.assertEqual(old(seeds), "differs")
        self.assertEqual(self.verdict(seeds), "inconclusive")
        mirrored = [0.99 - (v - 0.99) for v in seeds]  # the same spread mirrored about the edge: still undecided
        self.assertEqual(self.verdict(mirrored), "inconclusive")

    def test_t_interval(self):
        mean, lo, hi = verdicts.interval([1.0, 2.0, 3.0], "difference")
        self.assertAlmostEqual(mean, 2.0)
        self.assertAlmostEqual(hi - mean, 4.303 * 1.0 / math.sqrt(3), places=9)   # t(0.975, 2) s / sqrt(n)
        gm, glo, ghi = verdicts.interval([1.0, 2.0, 4.0], "ratio")                  # on the log scale
        self.assertAlmostEqual(gm, 2.0)
        self.assertAlmostEqual(math.log(ghi) - math.log(gm), 4.303 * math.log(2.0) / math.sqrt(3), places=9)

    def test_conjunction(self):
        self.assertEqual(verdicts.combine(["reproduced", "reproduced"]), "reproduced")
        self.assertEqual(verdicts.combine(["reproduced", "differs"]), "differs")
        self.assertEqual(verdicts.combine(["reproduced", "inconclusive"]), "inconclusive")
        self.assertEqual(verdicts.combine(["reproduced", "not tested"]), "not tested")


class Concavity(unittest.TestCase):
    def test_a_handful_of_breaks_does_not_decide(self):
        # OLD: B's late rate ratio of any run that broke in both of its last two quarters
        run = constant_rate_run(5)
        self.assertEqual(breakage_rate.late_rate_ratio(run), (None, 2.5))

    def test_decreasing_rate(self):
        w = [float(k) for k in range(101)]
        run = FakeRun(w, [200 * (1 - math.exp(-x / 40)) for x in w])     # fewer breaks per unit work as W grows
        r, events = breakage_rate.late_rate_ratio(run)
        self.assertLess(r, 1.0)
        self.assertAlmostEqual(r, math.exp(-25 / 40), places=6)
        self.assertGreaterEqual(events, 20)

    def test_constant_rate_is_one(self):
        self.assertAlmostEqual(breakage_rate.late_rate_ratio(constant_rate_run(100))[0], 1.0)

    def test_per_boundary_condition(self):
        w = [float(k) for k in range(101)]
        runs = {"C3_dense_cv_damage": FakeRun(w, [300 * (1 - math.exp(-x / 30)) for x in w]),
                "C3_dense_cs_damage": constant_rate_run(6)}
        m = {x.id: x for x in breakage_rate.breakage_concave(runs)}
        self.assertTrue(m["breakage_concave[cv]"].tested)
        self.assertFalse(m["breakage_concave[cs]"].tested)          # 6 breaks: left out, not a coin in the verdict
        self.assertEqual(m["breakage_concave"].sources, ("C3_dense_cv_damage",))


class Angularity(unittest.TestCase):
    def test_noise_breaks_do_not_decide(self):
        # constant stress at the paper's W0: one to three breaks each; C5A a hair above by chance
        runs = {f"{g}_dense_cs_damage": FakeRun([0, 50, 100], [0, 1, n], [1.0, 1.0001, 1.0 + 0.0001 * n])
                for g, n in (("C3", 1), ("C4", 2), ("C5A", 3))}
        # OLD: the median of B(C5A) - max(B(C3), B(C4)) over any run set where one of them broke: +1e-4, "reproduced"
        m = angularity.angular_breaks_more(runs)[0]
        self.assertFalse(m.tested)
        self.assertIn("breaks below the common work", m.untested)

    def test_measurable_breakage_decides_the_sign(self):
        w = [float(k) for k in range(101)]
        runs = {f"{g}_dense_cv_damage": FakeRun(w, [s * x for x in w], [1 + s * 1e-3 * x for x in w])
                for g, s in (("C3", 0.5), ("C4", 0.6), ("C5A", 0.4))}
        m = angularity.angular_breaks_more(runs)[0]
        self.assertTrue(m.tested)
        self.assertLess(m.value, 0)          # C5A breaks less here


class UniqueRelation(unittest.TestCase):
    @staticmethod
    def old_scatter(cs_run, cv_run):
        """The metric before issue 27: the coefficient of variation of the work each run needs to reach
        B - 1 = f x the smaller final B - 1, f = 1/4 .. 1 (which stops at the constant-stress run's
        few breaks)."""
        def work_to(run, level):
            for k, b in enumerate(run.b):
                if b - 1 >= level:
                    return run.w[k]
            return None
        top = min(cs_run.b[-1], cv_run.b[-1]) - 1
        cvs = []
        for f in (0.25, 0.5, 0.75, 1.0):
            ws = [work_to(cs_run, f * top), work_to(cv_run, f * top)]
            cvs.append(statistics.pstdev(ws) / statistics.fmean(ws))
        return statistics.fmean(cvs)

    def test_cv_breaking_far_more_at_equal_work_is_not_unique(self):
        # constant stress: 12 discs break early (W 400-800 J/m^2), then nothing up to its 5 kJ/m^2;
        # constant volume: the same onset, then breaking on to its 40 kJ/m^2
        w_cs = [50.0 * k for k in range(101)]
        w_cv = [400.0 * k for k in range(101)]
        cs_breaks = [12 * min(1.0, max(0.0, (x - 400) / 400)) for x in w_cs]
        cs = FakeRun(w_cs, cs_breaks, [1 + 1e-4 * n for n in cs_breaks])
        cv_b = [1 + 4e-6 * max(0.0, x - 400) for x in w_cv]
        cv = FakeRun(w_cv, [(b - 1) / 1e-4 for b in cv_b], cv_b)
        self.assertLess(self.old_scatter(cs, cv), 0.5)     # OLD: "reproduced" (band [0, 0.5]): it sees only the onset
        m = {x.id: x for x in unique_relation.unique_relation({"C4_dense_cs_damage": cs, "C4_dense_cv_damage": cv})}
        q = m["unique_relation[cv/cs]"].value
        self.assertGreater(q, 5.0)                          # at equal work CV's B - 1 is several times CS's
        claim = load_claims()["unique_relation"]
        self.assertFalse(claim["low"] <= q <= claim["high"])

    def test_few_breaks_do_not_decide(self):
        w = [float(k) for k in range(101)]
        runs = {"C3_dense_cs_damage": FakeRun(w, [0.05 * x for x in w]), "C3_dense_cv_damage": FakeRun(w, [0.5 * x for x in w])}
        self.assertFalse(unique_relation.unique_relation(runs)[0].tested)


class Usability(unittest.TestCase):
    def test_threshold_is_twice_the_twin_noise_over_the_effect(self):
        quiet = [(0.001 * k, e) for k, e in enumerate([0.07, -0.07] * 5, 1)]          # a handful of breaks: noise only
        active = [(0.05 * k, -2.0 * 0.05 * k) for k in range(1, 7)]                   # the effect: -2 per unit B - 1
        t = usability.threshold("cs", quiet + active, "steady shear force")
        self.assertAlmostEqual(t.noise, 0.07)
        self.assertAlmostEqual(t.slope, -2.0)
        self.assertAlmostEqual(t.b_min, 2 * 0.07 / 2.0)
        self.assertEqual((t.noise_pairs, t.pairs), (10, 6))

    def test_too_few_pairs_no_usable_run(self):
        t = usability.threshold("cs", [(0.001, 0.05), (0.002, -0.05), (0.1, -0.2)], "x")
        self.assertTrue(math.isinf(t.b_min))

    def test_a_run_that_broke_a_little_does_not_test_a_damage_claim(self):
        # OLD: any break made a damage run usable: B = 1.0004 decided "damage lowers the steady shear by >= 1 %"
        th = usability.Thresholds({"cs": usability.Threshold("cs", 0.05, -2.0, 0.05, 20, 20, "steady shear force")})
        rows = 30
        runs = {"C3_dense_cs_damage": FakeRun(range(rows), [0] * (rows - 1) + [1], [1.0] * (rows - 1) + [1.0004], shear=[10.3] * rows),
                "C3_dense_cs_nodamage": FakeRun(range(rows), [0] * rows, [1.0] * rows, shear=[10.0] * rows)}
        m = damage_shear_drop(runs, th)[0]
        self.assertFalse(m.tested)
        self.assertIn("below the usable 0.05", m.untested)

    def test_no_effect_no_usable_run(self):
        self.assertTrue(math.isinf(usability.threshold("cs", [(0.001 * k, 0.01) for k in range(1, 5)] + [(0.1 * k, 0.0) for k in range(1, 5)], "x").b_min))

    def test_a_cv_run_needs_measurable_breakage(self):
        th = usability.Thresholds()
        self.assertFalse(th.usable(FakeRun(range(3), [0, 2, 9]), "cv"))
        self.assertTrue(th.usable(FakeRun(range(3), [0, 5, 10]), "cv"))


class ShearZone(unittest.TestCase):
    def test_participation_width(self):
        y = [k / 20 for k in range(21)]
        self.assertAlmostEqual(shear_zone.participation_width(y, [1 - v for v in y]), 1.0)   # uniform shear: the whole bed
        band = [1.0 if v <= 0.25 else 0.0 for v in y]                                         # all in one interval of 0.05
        self.assertAlmostEqual(shear_zone.participation_width(y, band), 0.05)

    def test_continuous_not_half_layer_steps(self):
        # OLD: the fewest intervals carrying 80 % of the change, in whole intervals (steps of 1/11 of the bed here)
        y = [0.0] + [(k + 0.5) / 10 for k in range(10)] + [1.0]
        widths = []
        for k in range(11):
            h = 0.3 + 0.01 * k                                      # a linear band widening by 1 % of the bed at a time
            u = [max(0.0, 1.0 - v / h) for v in y]
            widths.append(shear_zone.participation_width(y, u))
        steps = [b - a for a, b in zip(widths, widths[1:])]
        self.assertTrue(all(s > 0 for s in steps))                  # it grows with the band at every step
        self.assertLess(max(steps), 0.05)                           # never by a half layer at once


class Ratios(unittest.TestCase):
    def test_per_state_rows_are_sub_rows_of_one_claim(self):
        runs = {r: FakeRun(range(5), [0] * 5, shear=[s] * 5) for r, s in (("C3_dense_cv_nodamage", 80.0), ("C3_dense_cs_nodamage", 10.0),
                                                                           ("C3_loose_cv_nodamage", 20.0), ("C3_loose_cs_nodamage", 10.0))}
        ms = cv_cs_ratios(runs, False, usability.Thresholds())
        self.assertEqual([m.id for m in ms], ["cv_cs_peak_ratio_nodamage", "cv_cs_peak_ratio_nodamage[dense]", "cv_cs_peak_ratio_nodamage[loose]"])
        self.assertAlmostEqual(ms[0].value, 4.0)     # geometric mean of 8 and 2
        self.assertEqual({m.claim for m in ms}, {"cv_cs_peak_ratio_nodamage"})

    def test_summarise(self):
        self.assertAlmostEqual(summarise([2.0, 8.0], "ratio"), 4.0)
        self.assertAlmostEqual(summarise([2.0, 8.0], "difference"), 5.0)


class Scorecard(unittest.TestCase):
    def test_tally_counts_claims_not_rows_and_not_invariants(self):
        from validation.claims.claim_table import Metric
        claims = load_claims()
        per = {}
        for seed in (1, 2, 3):
            for config in ("base", "W0_2p5e6"):
                runs = ("C3_dense_cv_nodamage", "C3_dense_cs_nodamage")
                per.setdefault((config, "cv_cs_peak_ratio_nodamage"), {})[seed] = Metric("cv_cs_peak_ratio_nodamage", "cv_cs_peak_ratio_nodamage", 8.0 + 0.1 * seed, 2, "", "", runs)
                per.setdefault((config, "cv_cs_peak_ratio_nodamage[dense]"), {})[seed] = Metric("cv_cs_peak_ratio_nodamage[dense]", "cv_cs_peak_ratio_nodamage", 8.0 + 0.1 * seed, 2, "", "", runs)
                per.setdefault((config, "breakage_monotone"), {})[seed] = Metric("breakage_monotone", "breakage_monotone", 0.0, 1, "", "", ("x",))
        rows = scorecard.rows_of(per, ["base", "W0_2p5e6"], claims)
        self.assertEqual(scorecard.tally(rows, "base")["reproduced"], 1)     # the claim once: not its [dense] row, widened row or the invariant
        w0 = next(r for r in rows if r["configuration"] == "W0_2p5e6" and r["claim"] == "cv_cs_peak_ratio_nodamage")
        self.assertEqual(w0["same_runs_as"], "base")                        # the same runs: no new evidence
        inv = next(r for r in rows if r["claim"] == "breakage_monotone" and r["configuration"] == "base")
        self.assertEqual((inv["role"], inv["verdict"]), ("invariant", "holds"))
        widened = next(r for r in rows if r["claim"] == "cv_cs_peak_ratio_nodamage:widened" and r["configuration"] == "base")
        self.assertEqual(widened["role"], "widened")
        self.assertTrue(widened["band_source"].startswith("widened band"))


if __name__ == "__main__":
    unittest.main()
