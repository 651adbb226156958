"""The paper's claims as honest metrics (validation/shear/paper_comparisons.py), on synthetic runs."""
import math
import unittest

from validation.shear import paper_comparisons as pc
from validation.shear.report_checks import Checks


CLAIMS = pc.load_claims()


class FakeRun:
    """The public methods of shear_metrics.Run over synthetic columns."""

    def __init__(self, shear, normal, work=None, breakage=None, layers_dx=None, dilation=None):
        n = len(shear)
        self.cols = {"floor_dx_m": [1e-3 * k / (n - 1) for k in range(n)], "shear": list(shear), "normal": list(normal),
                     "top_dy_m": list(dilation or [0.0] * n)}
        if work is not None:
            self.cols["sliding_work_per_area_J_m2"] = list(work)
            self.cols["breakage_factor_paper_d50"] = list(breakage)
        dx = layers_dx or [1e-3 * (1 - (k + 0.5) / 10) for k in range(10)]
        self.layers = [{"y_low_m": 1e-3 * k, "y_high_m": 1e-3 * (k + 1), "mean_dx_m": d, "mean_rotation_rad": 0.1 * (k == 0)}
                       for k, d in enumerate(dx)]

    def column(self, key):
        return self.cols[key]

    def has(self, key):
        return key in self.cols

    def shear_displacement(self):
        return self.cols["floor_dx_m"]

    def shear_force(self):
        return self.cols["shear"]

    def floor_normal_force(self):
        return self.cols["normal"]

    def dilation(self):
        return self.cols["top_dy_m"]

    def peak_shear_force(self):
        return max(self.shear_force())

    def peak_normal_force(self):
        return max(self.floor_normal_force())

    def steady_mean(self, values, start_fraction=1 / 3):
        x = self.shear_displacement()
        sel = [v for xi, v in zip(x, values) if xi >= start_fraction * x[-1]]
        return sum(sel) / len(sel)


N = 41
W = [100.0 * k for k in range(N)]


def flat(level, n=N):
    return [level] * n


def damaged(shear_level, normal_level, b_of_w, work=W):
    return FakeRun(flat(shear_level), flat(normal_level), work, [b_of_w(w) for w in work])


def nodamage(shear_level, normal_level):
    return FakeRun(flat(shear_level), flat(normal_level), W, flat(1.0))


def by_id(runs):
    return {m.id: m for m in pc.evaluate(runs, CLAIMS)}


def verdict(metrics, mid):
    m = metrics[mid]
    return pc.verdict(m, CLAIMS[m.claim])


class DamageClaimsNeedBreakage(unittest.TestCase):
    def test_a_damage_run_that_broke_nothing_tests_nothing(self):
        runs = {"C3_dense_cs_damage": nodamage(1.0, 30.0), "C3_dense_cs_nodamage": nodamage(1.0, 30.0),
                "C3_dense_cv_damage": nodamage(2.0, 60.0), "C3_dense_cv_nodamage": nodamage(2.0, 60.0),
                "C3_loose_cv_damage": FakeRun(flat(2.0), [60.0] * 20 + [0.0] * 21, W, flat(1.0)),
                "C3_loose_cv_nodamage": FakeRun(flat(2.0), [60.0] * 20 + [0.0] * 21, W, flat(1.0))}
        m = by_id(runs)
        for mid in ("damage_shear_drop", "damage_localises", "cv_cs_peak_ratio_damage", "lab_cv_cs_ratio",
                    "loose_cv_damage_unloads", "breakage_monotone", "breakage_concave", "unique_relation_scatter"):
            self.assertEqual(verdict(m, mid), "not tested", mid)
            self.assertEqual(m[mid].runs, 0, mid)
        self.assertIn("broke nothing", m["damage_shear_drop"].untested)
        # the old metric passed here: final / peak normal force 0 is inside [0, 0.2]
        self.assertIn("broke nothing", m["loose_cv_damage_unloads"].untested)

    def test_a_damage_run_equal_to_its_twin_tests_nothing(self):
        twin = nodamage(1.0, 30.0)
        same = FakeRun(twin.shear_force(), twin.floor_normal_force(), W, [1.0] * (N - 1) + [1.01])
        m = by_id({"C3_dense_cs_damage": same, "C3_dense_cs_nodamage": twin})
        self.assertEqual(verdict(m, "damage_shear_drop"), "not tested")
        self.assertIn("equals its no-damage twin", m["damage_shear_drop"].untested)

    def test_a_damage_run_that_broke_is_measured_against_its_twin(self):
        runs = {"C3_dense_cs_damage": damaged(0.9, 30.0, lambda w: 1 + 1e-5 * w), "C3_dense_cs_nodamage": nodamage(1.0, 30.0),
                "C4_dense_cs_damage": damaged(1.2, 30.0, lambda w: 1 + 1e-5 * w), "C4_dense_cs_nodamage": nodamage(1.0, 30.0)}
        m = by_id(runs)["damage_shear_drop"]
        self.assertAlmostEqual(m.value, statistics_median([0.9, 1.2]))
        self.assertEqual(m.runs, 4)

    def test_loose_cv_unloading_counts_only_when_the_twin_keeps_its_load(self):
        unloads = FakeRun(flat(2.0), [60.0] * 20 + [1.0] * 21, W, [1 + 1e-5 * w for w in W])
        both = by_id({"C3_loose_cv_damage": unloads, "C3_loose_cv_nodamage": FakeRun(flat(2.0), [60.0] * 20 + [0.0] * 21, W, flat(1.0))})
        self.assertEqual(verdict(both, "loose_cv_damage_unloads"), "not tested")
        self.assertIn("twin unloads as well", both["loose_cv_damage_unloads"].untested)
        kept = by_id({"C3_loose_cv_damage": unloads, "C3_loose_cv_nodamage": nodamage(2.0, 60.0)})
        self.assertEqual(verdict(kept, "loose_cv_damage_unloads"), "reproduced")
        self.assertAlmostEqual(kept["loose_cv_damage_unloads"].value, 1.0 / 60.0)


def statistics_median(v):
    v = sorted(v)
    return 0.5 * (v[(len(v) - 1) // 2] + v[len(v) // 2])


class CvCsPerState(unittest.TestCase):
    def test_dense_and_loose_are_scored_apart_and_pooled(self):
        runs = {}
        for g, dense_ratio, loose_ratio in (("C3", 10.0, 0.5), ("C4", 8.0, 0.6)):
            runs[f"{g}_dense_cs_nodamage"], runs[f"{g}_dense_cv_nodamage"] = nodamage(1.0, 30.0), nodamage(dense_ratio, 300.0)
            runs[f"{g}_loose_cs_nodamage"], runs[f"{g}_loose_cv_nodamage"] = nodamage(1.0, 30.0), nodamage(loose_ratio, 10.0)
        m = by_id(runs)
        self.assertAlmostEqual(m["cv_cs_peak_ratio_nodamage[dense]"].value, 9.0)
        self.assertEqual(verdict(m, "cv_cs_peak_ratio_nodamage[dense]"), "reproduced")
        self.assertAlmostEqual(m["cv_cs_peak_ratio_nodamage[loose]"].value, 0.55)
        self.assertEqual(verdict(m, "cv_cs_peak_ratio_nodamage[loose]"), "differs")
        self.assertAlmostEqual(m["cv_cs_peak_ratio_nodamage"].value, statistics_median([10.0, 0.5, 8.0, 0.6]))
        self.assertEqual(m["cv_cs_peak_ratio_nodamage"].runs, 8)
        self.assertEqual(m["cv_cs_peak_ratio_nodamage[dense]"].runs, 4)


class Concavity(unittest.TestCase):
    def ratio(self, f):
        return pc.late_rate_ratio(W, [f(w) for w in W])

    def test_concave_convex_linear(self):
        self.assertLess(self.ratio(lambda w: 1 + 1e-3 * math.sqrt(w)), 1.0)
        self.assertGreater(self.ratio(lambda w: 1 + 1e-9 * w * w), 1.0)
        self.assertAlmostEqual(self.ratio(lambda w: 1 + 1e-5 * w), 1.0)

    def test_the_threshold_onset_does_not_decide(self):
        # no break until W = 1000, then a saturating growth: one power law from the first break is
        # convex-looking (exponent > 1 in log(B - 1) vs log W), the late rate is decreasing
        f = lambda w: 1.0 if w < 1000 else 1 + 0.1 * (1 - math.exp(-(w - 1000) / 800))
        self.assertLess(self.ratio(f), 1.0)
        m = by_id({"C3_dense_cs_damage": damaged(1.0, 30.0, f)})
        self.assertEqual(verdict(m, "breakage_concave"), "reproduced")
        self.assertEqual(m["breakage_concave"].runs, 1)

    def test_breakage_that_stopped_does_not_test_it(self):
        self.assertIsNone(self.ratio(lambda w: 1 + 1e-5 * min(w, 1000)))
        # breakage that only began in the last quarter measures the onset, not the rate's change
        self.assertIsNone(self.ratio(lambda w: 1 + 1e-5 * max(0, w - 3500)))
        # breakage that stopped in the last quarter (ratio 0) is a lull, not a decreasing rate
        self.assertIsNone(self.ratio(lambda w: 1 + 1e-5 * min(w, 2800)))
        m = by_id({"C3_dense_cs_damage": damaged(1.0, 30.0, lambda w: 1 + 1e-5 * min(w, 2800))})
        self.assertEqual(verdict(m, "breakage_concave"), "not tested")


class OneRelation(unittest.TestCase):
    def runs(self, slopes):
        names = [f"C3_{s}_{b}_damage" for s in ("loose", "dense") for b in ("cs", "cv")]
        return {n: damaged(1.0, 30.0, lambda w, k=k: 1 + k * w) for n, k in zip(names, slopes)}

    def test_one_curve_has_no_scatter(self):
        m = by_id(self.runs([1e-5] * 4))["unique_relation_scatter"]
        self.assertAlmostEqual(m.value, 0.0)
        self.assertEqual(m.runs, 4)

    def test_work_scatter_at_equal_breakage(self):
        # B - 1 = k W with k = 1e-5 and 2e-5: W at a level differs by a factor 2, CV = 1/3
        m = by_id(self.runs([1e-5, 2e-5, 1e-5, 2e-5]))["unique_relation_scatter"]
        self.assertAlmostEqual(m.value, 1 / 3)
        self.assertEqual(pc.verdict(m, CLAIMS["unique_relation_scatter"]), "reproduced")


class Angularity(unittest.TestCase):
    def test_c5a_above_c3_and_c4(self):
        runs = {f"{g}_dense_cs_damage": damaged(1.0, 30.0, lambda w, k=k: 1 + k * w) for g, k in (("C3", 1e-5), ("C4", 2e-5), ("C5A", 3e-5))}
        m = by_id(runs)["angular_breaks_more"]
        self.assertGreater(m.value, 0)
        self.assertEqual(m.runs, 3)
        self.assertEqual(pc.verdict(m, CLAIMS["angular_breaks_more"]), "reproduced")
        runs["C5A_dense_cs_damage"] = damaged(1.0, 30.0, lambda w: 1 + 0.5e-5 * w)
        self.assertEqual(pc.verdict(by_id(runs)["angular_breaks_more"], CLAIMS["angular_breaks_more"]), "differs")


class Report(unittest.TestCase):
    def test_every_claim_has_a_row_with_an_honest_verdict(self):
        ck = Checks("paper", "paper comparison")
        pc.compare(ck, {"C3_dense_cs_damage": damaged(0.9, 30.0, lambda w: 1 + 1e-5 * w), "C3_dense_cs_nodamage": nodamage(1.0, 30.0)})
        claims = [c for c in ck.checks if c["case"].startswith("paper.") and c["case"].split(".")[1].split("_dense")[0].split("_loose")[0] in CLAIMS]
        self.assertEqual({c["case"].split(".")[1] for c in claims} >= set(CLAIMS), True)
        for c in claims:
            self.assertIn(c["verdict"], pc.VERDICTS, c["id"])
            self.assertEqual(c["pass"], c["verdict"] == "reproduced", c["id"])
            self.assertRegex(c.get("notes", ""), r"^\d+ runs", c["id"])
        self.assertEqual(next(c for c in claims if c["case"] == "paper.W0_match")["verdict"], "not tested")


if __name__ == "__main__":
    unittest.main()
