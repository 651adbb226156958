"""The trade study's scene generator, statistics, ensembles, presets and measures (validation/trade/),
on synthetic data with known answers. Standard library only."""
import json
import math
import random
import re
import statistics
import subprocess
import sys
import tempfile
import unittest
from collections import defaultdict
from pathlib import Path
from types import SimpleNamespace

from validation.trade import make_trade_scenes as mts
from validation.trade import trade_cases as tc
from validation.trade import trade_ensembles as te
from validation.trade import trade_metrics as tm
from validation.trade import trade_presets as tp
from validation.trade import trade_stats as ts



class Scenes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.factors = {}
        for scene in sorted(mts.STUDY.folder.glob("*.toml")):
            f = tc.read_factors(scene, scene.parent / "no-runs")  # the scenes' own [case] factors
            if f is not None:
                cls.factors[scene.stem] = (f, scene.read_text())

    def test_committed_scenes_are_what_the_generator_writes(self):
        run = subprocess.run([sys.executable, "-m", "validation.trade.make_trade_scenes", "--check"], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)

    def test_every_setting_runs_on_every_seed(self):
        seeds = defaultdict(set)
        for f, _ in self.factors.values():
            for knob in f["member_of"]:
                seeds[(f["family"], knob, str(f["knobs"][knob]))].add(f["seed"])
        self.assertGreaterEqual(len(mts.STUDY.seeds), 5)
        for key, s in seeds.items():
            self.assertEqual(s, set(mts.STUDY.seeds), key)
        for family, knobs in mts.STUDY.family_knobs.items():
            for knob in knobs:
                for setting in mts.STUDY.knobs[knob]:
                    self.assertIn((family, knob, str(setting)), seeds)

    def test_seed_k_starts_from_sample_k_except_the_grain_count(self):
        for name, (f, text) in self.factors.items():
            self.assertEqual(f["sample"], mts.prep_name(f["knobs"]["grains"], f["seed"], "dense"), name)
            self.assertIn(f"/runs/trade-study/{f['sample']}/state_final.csv", text, name)
            if "grains" not in f["member_of"] or f["knobs"]["grains"] == mts.CENTRE["grains"]:
                self.assertEqual(f["sample"], f"prep_n80_s{f['seed']}_dense", name)

    def test_the_factors_are_those_of_the_scene_text(self):
        for name, (f, text) in self.factors.items():
            if f.get("duration_dt_crit"):
                n = round(f["duration_dt_crit"] / f["knobs"]["dt"])
                dt_s = float(re.search(r"^dt_s = (\S+)", text, re.M).group(1))
                self.assertAlmostEqual(dt_s * n / mts.DT_CRIT_S, f["duration_dt_crit"], places=9, msg=name)
                self.assertEqual(math.ceil(float(re.search(r"^duration_s = (\S+)", text, re.M).group(1)) / dt_s), n, name)
            else:
                self.assertIn(f"\ndt_fraction = {f['knobs']['dt']}\n", text, name)
            self.assertEqual(f["damage"], "[damage]" in text, name)
            self.assertEqual(f["bc"] == "cv", 'motion = "velocity"' in text, name)
            density = float(re.search(r"^density_kg_m3 = (\S+)", text, re.M).group(1))
            self.assertAlmostEqual(density, 2650.0 * f["knobs"]["mass"], msg=name)
            self.assertIn(f'declustering = "{f["knobs"]["declustering"]}"' if f["damage"] else "", text)
            self.assertEqual(f["reference"], {k: mts.STUDY.knobs[k][0] for k in f["member_of"]}, name)

    def test_estimated_cost_is_about_two_cpu_hours_at_most(self):
        est = mts.estimated_cpu_s()
        self.assertEqual(set(est), {p.stem for p in mts.STUDY.folder.glob("*.toml")})
        self.assertLess(sum(est.values()), 2.2 * 3600)

    def test_cost_scales_with_discs_and_steps(self):
        table = {"default": {"cpu_s": 1.0}, "cases": {"quick/C5A_dense_cs_nodamage": {"cpu_s": 10.0},
                                                       "quick/C5A_dense_cv_damage": {"cpu_s": 20.0},
                                                       "quick/C5A_loose": {"cpu_s": 2.0}, "quick/C5A_dense": {"cpu_s": 1.0}}}
        est = mts.estimated_cpu_s(table=table)
        self.assertAlmostEqual(est["cs_centre_s19"], 10.0)
        self.assertAlmostEqual(est["cs_dt0p02_s19"], 50.0)           # 5x the steps
        self.assertAlmostEqual(est["cs_velocity0p25_s19"], 40.0)     # 4x the duration
        self.assertAlmostEqual(est["cs_mass100_s19"], 1.0)           # dt_crit x sqrt(100)
        self.assertAlmostEqual(est["cs_grains160_s19"], 20.0)        # 2x the discs
        self.assertAlmostEqual(est["cv_dt0p2_s19"], 10.0)
        self.assertAlmostEqual(est["prep_n160_s19_loose"], 4.0)

    def test_presets_header_parses(self):
        self.assertEqual(set(tp.solver_presets()), {"fast", "balanced", "reference"})


class Student(unittest.TestCase):
    def test_t_quantiles_of_the_tables(self):
        # two-sided 95 % critical values (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2)
        for df, t in ((1, 12.706), (2, 4.303), (4, 2.776), (9, 2.262), (10, 2.228), (30, 2.042), (100, 1.984)):
            self.assertAlmostEqual(ts.t_critical(df), t, places=3)
        self.assertAlmostEqual(ts.t_quantile(0.95, 5), 2.015, places=3)
        self.assertAlmostEqual(ts.t_quantile(0.05, 5), -2.015, places=3)
        self.assertGreater(ts.t_critical(4.5), ts.t_critical(5))  # real df (Welch) lies between

    def test_mean_interval_by_hand(self):
        m, lo, hi = ts.mean_interval([1.0, 2.0, 3.0, 4.0, 5.0])
        half = 2.7764451 * math.sqrt(2.5) / math.sqrt(5)
        self.assertAlmostEqual(m, 3.0)
        self.assertAlmostEqual(lo, 3.0 - half, places=6)
        self.assertAlmostEqual(hi, 3.0 + half, places=6)

    def test_paired_shift_of_a_constructed_set(self):
        # large seed-to-seed variation, a known shift 0.3 and small per-seed noise: the paired interval
        # is that of the noise alone (sd 0.01), not of the seeds (sd ~ 3)
        ref = {k: v for k, v in zip(range(6), [1.0, 7.0, -3.0, 4.0, 0.5, 2.0])}
        noise = [0.01, -0.01, 0.0, 0.02, -0.02, 0.0]
        x = {k: ref[k] + 0.3 + e for k, e in zip(range(6), noise)}
        shift, lo, hi, n = ts.paired_shift(x, ref)
        half = ts.t_critical(5) * statistics.stdev(noise) / math.sqrt(6)
        self.assertEqual(n, 6)
        self.assertAlmostEqual(shift, 0.3, places=12)
        self.assertAlmostEqual(hi - lo, 2 * half, places=12)
        self.assertEqual(ts.verdict(lo, hi, ts.seed_spread(ref.values())), "biased")
        # only the seeds present in both count
        del x[0]
        self.assertEqual(ts.paired_shift(x, ref)[3], 5)

    def test_welch_by_hand(self):
        a, b = [1.0, 2.0, 3.0, 4.0], [2.0, 4.0, 6.0]
        va, vb = statistics.variance(a) / 4, statistics.variance(b) / 3
        df = (va + vb) ** 2 / (va ** 2 / 3 + vb ** 2 / 2)
        shift, lo, hi, n = ts.welch_shift(a, b)
        self.assertAlmostEqual(shift, 2.5 - 4.0)
        self.assertAlmostEqual((hi - lo) / 2, ts.t_critical(df) * math.sqrt(va + vb), places=9)
        self.assertEqual(n, 3)

    def test_verdicts(self):
        self.assertEqual(ts.verdict(-0.1, 0.1, 1.0), "indistinguishable")
        self.assertEqual(ts.verdict(-0.1, 0.1, 0.1), "inconclusive")   # half-width 0.1 > 0.5 x 0.1
        self.assertEqual(ts.verdict(0.05, 0.1, 1.0), "biased")
        self.assertEqual(ts.verdict(-0.1, -0.05, 1.0), "biased")
        self.assertEqual(ts.verdict(0.0, 0.0, 0.0), "indistinguishable")
        self.assertIsNone(ts.verdict(math.nan, math.nan, 1.0))

    def test_trend_shift_by_hand_and_its_coverage(self):
        # two seeds with their own levels, an exact line of slope 2: shift 2 (0.2 - 0.02), zero width
        pts = [(k, x, 5.0 * k + 2.0 * x) for k in (0, 1) for x in (0.02, 0.1, 0.2)]
        shift, lo, hi, df = ts.trend_shift(pts, 0.02, 0.2)
        self.assertAlmostEqual(shift, 2.0 * 0.18, places=12)
        self.assertAlmostEqual(hi - lo, 0.0, places=12)
        self.assertEqual(df, 6 - 2 - 1)
        # a seed with one setting only carries no slope; too few points give no interval
        self.assertEqual(ts.trend_shift(pts + [(9, 0.1, 100.0)], 0.02, 0.2)[3], 3)
        self.assertTrue(math.isnan(ts.trend_shift([(0, 0.02, 1.0), (0, 0.2, 2.0)], 0.02, 0.2)[1]))
        # seed levels far larger than the noise do not widen it; the 95 % interval covers the truth
        # about 95 % of the time (400 synthetic ensembles of 10 seeds x 4 steps, noise sd 0.5)
        rng, covered = random.Random(1), 0
        for _ in range(400):
            pts = [(k, x, a + 2.0 * x + rng.gauss(0, 0.5)) for k, a in enumerate(rng.gauss(0, 30) for _ in range(10))
                   for x in (0.02, 0.05, 0.1, 0.2)]
            lo, hi = ts.trend_shift(pts, 0.02, 0.2)[1:3]
            covered += lo <= 0.36 <= hi
        self.assertGreater(covered / 400, 0.92)
        self.assertLess(covered / 400, 0.98)

    def test_loglog_slope(self):
        self.assertAlmostEqual(ts.loglog_slope([0.1, 0.2, 0.4], [3e-4, 1.2e-3, 4.8e-3]), 2.0)


def fake_case(family, seed, knob, setting, obs, sample=None, reference=0.02, completed=True):
    return SimpleNamespace(name=f"{family}_{knob}{setting}_s{seed}", family=family, seed=seed, member_of=[knob],
                           knobs={knob: setting}, obs=dict(obs), completed=completed, cost=1.0 / setting if isinstance(setting, float) else 1.0,
                           sample=sample or f"s{seed}", factors={"reference": {knob: reference}}, folder=None,
                           status="completed" if completed else "blow-up", reason="")


class Ensembles(unittest.TestCase):
    def cases(self):
        spread = [0.0, 1.0, -1.0, 0.5, -0.5]   # the seeds' own variation, sd 0.79
        noise = [1.0, -1.0, 0.0, 2.0, -2.0]    # a setting's own variation, mean 0
        out = {}
        for k, (e, z) in enumerate(zip(spread, noise)):
            for dt, bias in ((0.02, 0.0), (0.1, 0.0), (0.4, 0.2)):
                c = fake_case("cs", k, "dt", dt, {"peak": 1.0 + e + bias + 0.001 * z * dt})
                out[c.name] = c
            for n, bias in ((160, 0.0), (40, 0.1)):
                c = fake_case("cs", k, "grains", n, {"peak": 1.0 + 0.3 * e + bias}, sample=f"n{n}s{k}", reference=160)
                out[c.name] = c
        return out

    def test_paired_and_unpaired_rows(self):
        rows = {(r.knob, r.setting): r for r in te.ensembles(self.cases())}
        ref = rows[("cs.dt", 0.02)]
        self.assertEqual((ref.shift, ref.shift_ci_low, ref.shift_ci_high, ref.verdict), (0.0, 0.0, 0.0, "indistinguishable"))
        self.assertTrue(ref.paired)
        self.assertAlmostEqual(ref.spread, statistics.stdev([e + 0.001 * z * 0.02 for e, z in zip([0.0, 1.0, -1.0, 0.5, -0.5], [1.0, -1.0, 0.0, 2.0, -2.0])]), places=12)
        self.assertEqual(rows[("cs.dt", 0.1)].verdict, "indistinguishable")
        self.assertEqual(rows[("cs.dt", 0.4)].verdict, "biased")
        self.assertAlmostEqual(rows[("cs.dt", 0.4)].shift, 0.2, places=12)
        half = ts.t_critical(4) * statistics.stdev([0.001 * z * (0.4 - 0.02) for z in [1.0, -1.0, 0.0, 2.0, -2.0]]) / math.sqrt(5)
        self.assertAlmostEqual(rows[("cs.dt", 0.4)].shift_ci_high - 0.2, half, places=12)
        g = rows[("cs.grains", 40)]
        self.assertFalse(g.paired)   # other samples: Welch
        self.assertAlmostEqual(g.shift, 0.1, places=12)
        self.assertEqual(g.verdict, "inconclusive")   # independent samples: the interval is that of the seeds
        self.assertEqual([r.setting for r in te.ensembles(self.cases()) if r.knob == "cs.grains"], [160, 40])

    def test_csv_header_and_rows(self):
        with tempfile.TemporaryDirectory() as tmp:
            rows = te.ensembles(self.cases())
            te.write_csv(rows, Path(tmp) / "e.csv")
            lines = (Path(tmp) / "e.csv").read_text().splitlines()
        self.assertEqual(lines[0], "knob,setting,seeds,measure,mean,ci_low,ci_high,shift,shift_ci_low,shift_ci_high,verdict")
        self.assertEqual(len(lines), 1 + len(rows))
        self.assertTrue(lines[1].startswith("cs.dt,0.02,5,peak,"))

    def test_trend_rows_for_paired_numeric_knobs_only(self):
        rows = te.ensembles(self.cases())
        trend = {r.setting: r for r in rows if r.knob == "cs.dt.trend"}
        self.assertEqual(sorted(trend), [0.1, 0.4])
        self.assertFalse(any(r.knob == "cs.grains.trend" for r in rows))   # other samples: no blocking by seed
        # one line through all steps: the bias 0.2 at 0.4 leans it, so 0.1 looks biased too (conservative
        # for a bias that grows with the step; a step-like one, present from the smallest step on, the
        # line underestimates there, and it is the pairs that must show it)
        self.assertEqual(trend[0.4].verdict, "biased")
        self.assertGreater(trend[0.4].shift, 0.1)
        self.assertEqual(trend[0.1].verdict, "biased")
        self.assertLess(trend[0.1].shift, trend[0.4].shift)
        # without that bias, no trend: indistinguishable at both
        flat = self.cases()
        for c in flat.values():
            if c.knobs.get("dt") == 0.4:
                c.obs["peak"] -= 0.2
        trend = {r.setting: r for r in te.ensembles(flat) if r.knob == "cs.dt.trend"}
        self.assertEqual((trend[0.1].verdict, trend[0.4].verdict), ("indistinguishable", "indistinguishable"))

    def test_a_blown_up_seed_leaves_the_setting_incomplete(self):
        cases = self.cases()
        cases["cs_dt0.1_s0"].completed = False
        row = next(r for r in te.ensembles(cases) if r.knob == "cs.dt" and r.setting == 0.1)
        self.assertFalse(row.complete)
        self.assertEqual(row.seeds, 4)


def row(knob, setting, verdict, measure="peak", complete=True):
    return te.Row(knob, setting, 0.02, 5, measure, 1.0, 0.9, 1.1, 0.0, -0.01, 0.01, 0.1, True, verdict, 1.0 / setting, complete)


class Presets(unittest.TestCase):
    steps = [0.02, 0.05, 0.1, 0.2, 0.3, 0.4]

    def rows(self, verdicts, cv_verdicts=None, audit=None):
        """audit: per step, the upper bound of the energy residual's mean in both families (1e-4: within)."""
        out = []
        for s, v, a in zip(self.steps, verdicts, audit or [1e-4] * 6):
            e = row("cs.dt", s, "biased", measure="energy_residual")  # deterministic: not a macroscopic verdict
            e.ci_high = a
            out += [row("cs.dt", s, v), e]
        for s, v, a in zip(self.steps, cv_verdicts or verdicts, audit or [1e-4] * 6):
            e = row("cv.dt", s, "biased", measure="energy_residual")
            e.ci_high = a
            out += [row("cv.dt", s, v, measure="B"), e]
        return out

    def test_fast_is_the_largest_free_step_before_the_first_that_is_not(self):
        I, B, N = "indistinguishable", "biased", "inconclusive"
        derived, why = tp.derive(self.rows([I, I, I, I, B, I]), self.steps)
        self.assertEqual(derived, {"reference": 0.02, "balanced": 0.2, "fast": 0.2})  # the audit within everywhere
        self.assertIn(0.3, why)
        # balanced: the largest free step whose audit stays within 1e-3 in every family
        audit = [1e-5, 1e-4, 5e-4, 1.2e-3, 2e-3, 4e-3]
        self.assertEqual(tp.derive(self.rows([I] * 6, audit=audit), self.steps)[0], {"reference": 0.02, "balanced": 0.1, "fast": 0.4})
        self.assertEqual(tp.derive(self.rows([I] * 6, audit=[2e-3] * 6), self.steps)[0]["balanced"], 0.02)
        self.assertEqual(tp.derive(self.rows([I, I, N, I, I, I]), self.steps)[0]["fast"], 0.05)  # inconclusive stops it
        self.assertEqual(tp.derive(self.rows([I] * 6, [I, I, I, B, I, I]), self.steps)[0]["fast"], 0.1)  # every family counts
        self.assertEqual(tp.derive(self.rows([I, B, I, I, I, I]), self.steps)[0], {"reference": 0.02, "balanced": 0.02, "fast": 0.02})
        derived = tp.derive(self.rows([I] * 6), self.steps)[0]
        self.assertEqual(derived, {"reference": 0.02, "balanced": 0.4, "fast": 0.4})

    def test_an_inconclusive_pair_is_free_only_with_an_indistinguishable_trend(self):
        I, B, N = "indistinguishable", "biased", "inconclusive"
        rows = self.rows([I, I, N, I, I, I], [I] * 6)
        self.assertEqual(tp.derive(rows, self.steps)[0]["fast"], 0.05)   # no trend row: stops
        with_trend = rows + [row("cs.dt.trend", 0.1, I)]
        self.assertEqual(tp.derive(with_trend, self.steps)[0]["fast"], 0.4)
        self.assertEqual(tp.derive(rows + [row("cs.dt.trend", 0.1, N)], self.steps)[0]["fast"], 0.05)
        # pairs that show a bias (p below 5 % / measures) are never free, whatever the trend
        shown = self.rows([I] * 6, [I] * 6)
        shown[2 * 2] = te.Row("cs.dt", 0.1, 0.02, 10, "peak", 1.0, 0.9, 1.1, 0.05, 0.04, 0.06, 0.1, True, B, 10.0, True)
        self.assertEqual(tp.derive(shown + [row("cs.dt.trend", 0.1, I)], self.steps)[0]["fast"], 0.05)
        # a chance "biased" that Bonferroni over the step's two measures does not confirm (p ~ 0.04) is
        # not a bias shown: the trend decides
        chance = self.rows([I] * 6, [I] * 6)
        chance[2 * 2] = te.Row("cs.dt", 0.1, 0.02, 10, "peak", 1.0, 0.9, 1.1, 0.05, 0.002, 0.098, 0.1, True, B, 10.0, True)
        self.assertEqual(tp.derive(chance + [row("cs.dt.trend", 0.1, I)], self.steps)[0]["fast"], 0.4)
        self.assertEqual(tp.derive(chance, self.steps)[0]["fast"], 0.05)

    def test_an_incomplete_step_is_not_free(self):
        rows = self.rows(["indistinguishable"] * 6)
        rows[4 * 2] = row("cs.dt", 0.2, "indistinguishable", complete=False)
        derived, why = tp.derive(rows, self.steps)
        self.assertEqual(derived["fast"], 0.1)
        self.assertTrue(any("completed" in r for r in why[0.2]))

    def test_a_family_without_results_is_not_free(self):
        rows = [r for r in self.rows(["indistinguishable"] * 6) if r.knob == "cs.dt"]
        self.assertEqual(tp.derive(rows, self.steps)[0]["fast"], 0.02)
        self.assertEqual(tp.derive(rows, self.steps, ["cs.dt"])[0]["fast"], 0.4)

    def test_disagreement_with_the_header_is_named(self):
        derived = {"fast": 0.3, "balanced": 0.1, "reference": 0.02}
        with tempfile.TemporaryDirectory() as tmp:
            header = Path(tmp) / "p.hpp"
            header.write_text('{"fast", 0.2},\n{"balanced", 0.1},\n{"reference", 0.05},\n')
            solver = tp.solver_presets(header)
        self.assertEqual(solver, {"fast": 0.2, "balanced": 0.1, "reference": 0.05})
        lines = tp.disagreement(derived, solver)
        self.assertEqual(len(lines), 2)
        self.assertIn("fast", lines[0])
        self.assertIn("0.3", lines[0])
        self.assertEqual(tp.disagreement(solver, solver), [])


    def test_paper_saving_goes_as_one_over_the_step(self):
        table = {"cases": {"paper/C3_dense": {"cpu_s": 5.0}, "paper/C3_dense_cs_damage": {"cpu_s": 100.0},
                           "paper/C4_loose_cv_nodamage": {"cpu_s": 300.0}, "quick/C3_dense_cs_damage": {"cpu_s": 7.0}}}
        self.assertEqual(tp.paper_saving(0.2, table), (400.0, 200.0))   # twice the step: half the CPU
        self.assertEqual(tp.paper_saving(0.1, table), (400.0, 0.0))


class Provenance(unittest.TestCase):
    def test_measured_cpu_counts_the_campaign_s_cases_only(self):
        with tempfile.TemporaryDirectory() as tmp:
            scenes, runs = Path(tmp) / "scenes", Path(tmp) / "runs"
            scenes.mkdir()
            for name, cpu, segments in (("a", 2.0, [1.0, 1.5]), ("b", 3.0, [2.0]), ("stale", 100.0, [100.0])):
                (runs / name).mkdir(parents=True)
                (runs / name / "provenance.json").write_text(json.dumps(
                    {"cpu_s": cpu, "cpu_s_all_segments": sum(segments), "segments": [{"wall_s": 2 * x} for x in segments]}))
                if name != "stale":
                    (scenes / f"{name}.toml").write_text('[case]\nfamily = "cs"\nseed = 1\n\n[time]\n')
            self.assertEqual(tc.campaign_cpu(scenes, runs), (4.5, 9.0, 2))
            self.assertEqual(tc.read_factors(scenes / "a.toml", runs), {"family": "cs", "seed": 1})


class Measures(unittest.TestCase):
    def test_divergence_takes_the_minimum_image(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name, xs in (("a", [0.0001, 0.003]), ("b", [0.0059, 0.003])):
                folder = Path(tmp) / name
                folder.mkdir()
                (folder / "state_final.csv").write_text(
                    "# dem2d disc state\n# periodic_width_m = 0.006\nid,x,y\n" + "".join(f"{i},{x},0.001\n" for i, x in enumerate(xs)))
            # disc 0 is 0.2 mm apart across the seam, disc 1 in place: rms = 0.2 mm / sqrt(2)
            self.assertAlmostEqual(tm.divergence(Path(tmp) / "a", Path(tmp) / "b", 1e-3), 0.2 / math.sqrt(2), places=9)

    def test_kinds(self):
        self.assertEqual({tm.kind(m) for m in tm.MACROSCOPIC}, {"macroscopic"})
        self.assertEqual({tm.kind(m) for m in tm.DETERMINISTIC}, {"deterministic"})


if __name__ == "__main__":
    unittest.main()
