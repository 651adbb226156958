"""The reproduction study's machinery (validation/study/): its scenes, its scorecard rule, and the
whole chain on a toy campaign (scenes -> dem2d runs -> scorecard.csv and index.html).
The end-to-end test needs the solver: environment DEM2D (CTest passes it); skipped without it."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from validation.cases import scene_factors, write_campaign
from validation.claims.claim_table import load_claims
from validation.study import make_study_scenes as mss
from validation.study import study_choice, verdicts


CLAIMS = load_claims()
ROOT = Path(__file__).resolve().parents[2]


class Scenes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cases = {c.name: c for c in mss.study_cases("study")}

    def test_committed_scenes_are_what_the_generator_writes(self):
        run = subprocess.run([sys.executable, "-m", "validation.study.make_study_scenes", "--check"], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)

    def test_every_scene_states_its_factors_and_configurations(self):
        seen = {}
        for name, c in self.cases.items():
            f = c.factors
            for key in ("kind", "role", "seed", "size_scale", "grains_per_15mm", "load_N_per_m", "preparation", "configurations"):
                self.assertIn(key, f, name)
            damage = f["role"].endswith("_damage")
            self.assertEqual(damage, "W0_J_m3" in f and "volume" in f, name)
            for config, levels in f["configurations"].items():
                for key in ("size_scale", "grains_per_15mm", "load_N_per_m", "preparation") + (("W0_J_m3", "volume") if damage else ()):
                    self.assertEqual(levels[key], f[key], f"{name}: {config}.{key}")
                seen.setdefault(config, set()).add(f["seed"])
        # the configurations that can change the choice of profile at 8 seeds, the others at 5 (issue 27 item 6)
        for config, seeds in seen.items():
            self.assertGreaterEqual(len(seeds), 8 if config in ("base", "sphere_volume", "W0_2p5e6", "scale1") else 5, config)
        # a no-damage run of the base serves every configuration that changes only damage factors
        shared = self.cases["base_s1001_C3_dense_cs_nodamage"].factors["configurations"]
        self.assertEqual(set(shared), {"base", "sphere_volume", "W0_2p5e6", "W0_5e6"})

    def test_sphere_volume_runs_read_eq1_with_the_sphere(self):
        for name, c in self.cases.items():
            if c.factors["role"].endswith("_damage"):
                sphere = c.factors["volume"] == "sphere"
                self.assertEqual(sphere, name.startswith("sphere_volume_"), name)
                self.assertEqual(c.scene["damage"].get("volume"), "sphere" if sphere else None, name)

    def test_angular_damage_runs_have_their_no_damage_twins(self):
        for name, c in self.cases.items():
            f = c.factors
            grain, state, *rest = f["role"].split("_")
            if grain in ("C4", "C5A") and rest and rest[1] == "damage":
                for config in f["configurations"]:
                    twin = [o for o in self.cases.values() if o.factors["role"] == f"{grain}_{state}_cs_nodamage"
                            and o.factors["seed"] == f["seed"] and config in o.factors["configurations"]]
                    self.assertEqual(len(twin), 1, f"{name} in {config}")

    def test_tooth_period_is_3D_at_both_scales(self):
        for scale, period in ((2.0, 1.8e-3), (1.0, 0.9e-3)):
            p = mss.profile(mss.DESIGNS["study"], mss.config_factors(mss.DESIGNS["study"], {"size_scale": scale}))
            self.assertAlmostEqual(mss.sc.tooth_period({**mss.sc.DEFAULTS, **p}), period, delta=1e-12)


class Choice(unittest.TestCase):
    stated = study_choice.stated_numbers(mss.sc.PAPER)
    paper = {"W0_J_m3": 1e7, "grains_per_15mm": 500, "load_N_per_m": 2220.0}

    def ok(self, levels, heights=(0.013,)):
        return {k: good for k, good, _ in study_choice.consistency({**self.paper, **levels}, list(heights), self.stated)}

    def test_the_stated_numbers(self):
        self.assertTrue(all(self.ok({}).values()))
        self.assertTrue(all(self.ok({"load_N_per_m": 35.0}).values()))       # "35 kPa" over 1 mm is stated too
        self.assertFalse(self.ok({"load_N_per_m": 280.0})["load"])
        self.assertFalse(self.ok({"W0_J_m3": 5e6})["W0"])
        self.assertFalse(self.ok({"grains_per_15mm": 2250})["grains"])
        self.assertFalse(self.ok({}, heights=(0.0031,))["height"])           # 500 grains at size scale 1
        self.assertFalse(self.ok({}, heights=())["height"])                  # unmeasured is not consistent

    def rows(self, verdicts):
        return [{"claim": f"c{k}", "base_claim": f"c{k}", "configuration": c, "verdict": v, "role": "claim"}
                for c, vs in verdicts.items() for k, v in enumerate(vs)]

    def test_fewest_inconsistencies_then_most_reproduced_then_fewest_differing_and_ties_keep_the_base(self):
        good = [("W0", True, "")]
        bad = [("W0", False, "W0 = 5e6")]
        rows = self.rows({"base": ["reproduced", "differs"], "a": ["reproduced", "reproduced"], "b": ["reproduced", "inconclusive"]})
        self.assertEqual(study_choice.choose(rows, ["base", "a", "b"], {"base": good, "a": bad, "b": good})[0], "b")  # fewer differ than base
        self.assertEqual(study_choice.choose(rows, ["base", "a", "b"], {"base": good, "a": good, "b": good})[0], "a")
        tie = self.rows({"base": ["reproduced", "differs"], "c": ["reproduced", "differs"]})
        self.assertEqual(study_choice.choose(tie, ["base", "c"], {"base": good, "c": good})[0], "base")
        # nothing fully consistent: the fewest inconsistencies decide first
        two_bad = [("W0", False, ""), ("height", False, "")]
        self.assertEqual(study_choice.choose(rows, ["base", "a", "b"], {"base": bad, "a": two_bad, "b": bad})[0], "b")
        # a partial seed ensemble is no candidate, however consistent; none complete: nothing chosen
        self.assertEqual(study_choice.choose(rows, ["base", "a", "b"], {"base": good, "a": good, "b": good}, {"a"})[0], "b")
        self.assertIsNone(study_choice.choose(rows, ["base", "a", "b"], {"base": good, "a": good, "b": good}, {"base", "a", "b"})[0])

    def test_classify(self):
        rows = self.rows({"base": ["reproduced", "differs", "inconclusive", "reproduced"],
                          "a": ["not tested", "differs", "not tested", "differs"]})
        got = {k: v[0] for k, v in study_choice.classify(rows, ["base", "a"]).items()}
        self.assertEqual(got, {"c0": "every reading", "c1": "none", "c2": "undecided", "c3": "hinges"})


@unittest.skipUnless(os.environ.get("DEM2D"), "DEM2D (the solver binary) not given")
class ToyCampaign(unittest.TestCase):
    def test_scenes_runs_scorecard_report(self):
        design = mss.DESIGNS["toy"]
        with tempfile.TemporaryDirectory() as tmp:
            tree = Path(tmp)
            scenes = tree / "validation" / "shear" / "scenes" / design["campaign"]
            write_campaign(mss.study_cases("toy"), scenes, mss.GENERATOR, design["campaign"])
            self.assertEqual(write_campaign(mss.study_cases("toy"), scenes, mss.GENERATOR, design["campaign"], check=True), [])
            metas = {p.stem: scene_factors(p) for p in scenes.glob("*.toml")}
            stage = lambda m: 0 if m["role"].endswith("_loose") else 1 if m["role"].endswith("_dense") else 2  # noqa: E731

            def run(name):
                out = subprocess.run([os.environ["DEM2D"], "run", str(scenes.relative_to(tree) / f"{name}.toml"), "--out",
                                      f"runs/{design['campaign']}/{name}", "--quiet"], cwd=tree, capture_output=True, text=True)
                return name, out.returncode, out.stderr

            for k in range(3):   # preparations (loose, then dense), then the shear runs: as the workflow orders them
                with ThreadPoolExecutor(2) as pool:
                    for name, rc, err in pool.map(run, sorted(n for n, m in metas.items() if stage(m) == k)):
                        self.assertEqual(rc, 0, f"{name}: {err}")
            report = tree / "report"
            out = subprocess.run([sys.executable, "-m", "validation.study.study_report", "--runs", str(tree / "runs" / design["campaign"]),
                                  "--report", str(report), "--scenes", str(scenes), "--configuration", "base"], capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            with open(report / "scorecard.csv") as f:
                rows = list(csv.reader(f))
            self.assertEqual(rows[0], ["claim", "configuration", "seeds", "mean", "ci_low", "ci_high", "band_low", "band_high", "band_source", "verdict"])
            configs = {c[0] for c in design["configurations"]}
            for claim in CLAIMS:
                self.assertEqual({r[1] for r in rows[1:] if r[0] == claim}, configs, claim)
            self.assertTrue(all(r[9] in verdicts.VERDICTS + ("holds", "violated") for r in rows[1:]))
            self.assertTrue(all(int(r[2]) <= 3 for r in rows[1:]))
            # no decided verdict on fewer than 3 seeds
            self.assertTrue(all(r[9] in ("not tested", "holds", "violated") for r in rows[1:] if int(r[2]) < 3))
            by = {(r[0], r[1]): r for r in rows[1:]}
            self.assertEqual(by[("angular_breaks_more", "W0_1e5")][9], "not tested")   # no C4 or C5A there
            self.assertEqual(by[("W0_match", "base")][9], "not tested")
            self.assertIn(by[("breakage_monotone", "base")][9], ("holds", "not tested"))
            page = (report / "index.html").read_text()
            body = page.split("<body>", 1)[1].lstrip()
            self.assertTrue(body.startswith('<h2 id="claims" class="first">The answer'), body[:120])   # the claims table first
            self.assertLess(body.index('<table class="claims">'), body.index('<h2 id="scorecard">Scorecard'))
            self.assertLess(body.index('<h2 id="scorecard">Scorecard'), body.index("The paper's figures"))
            self.assertIn((ROOT / "reports" / "templates" / "report.css").read_text(), page)   # the one stylesheet
            self.assertIn("What each factor does", page)
            self.assertIn("The choice of the paper profile", page)
            with open(report / "choice.csv") as f:
                choice = list(csv.DictReader(f))
            self.assertEqual({r["configuration"] for r in choice}, configs)
            self.assertEqual(sum(r["chosen"] == "yes" for r in choice), 1)
            # the toy's W0 is not the paper's: every toy configuration is inconsistent with the stated W0
            self.assertTrue(all(int(r["inconsistencies"]) >= 1 and "W0" in r["inconsistent_with"] for r in choice))
            for fig in ("fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10"):
                self.assertGreater((report / "figures" / f"{fig}.png").stat().st_size, 0, fig)


if __name__ == "__main__":
    unittest.main()
