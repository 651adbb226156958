"""A shear case's factors come from its scene's own metadata line (validation/shear/case_factors.py),
which make_scenes.py writes; the reports never parse them out of a case's name."""

import json
import tempfile
import unittest
from pathlib import Path

from validation.shear import case_factors, make_scenes



class FactorsOfEveryScene(unittest.TestCase):
    def test_tags_agree(self):
        self.assertEqual(case_factors.TAG, make_scenes.FACTORS_TAG)

    def test_generated_scenes_state_their_factors(self):
        for profile in make_scenes.PROFILES:
            for name, text in make_scenes.profile_scenes(profile):
                f = case_factors.parse(text)
                self.assertIsNotNone(f, name)
                self.assertIn(f["role"], ("preparation", "shear"), name)
                self.assertTrue(name.startswith(f"{f['grain']}_{f['state']}"), name)
                if f["role"] == "shear":
                    self.assertEqual(f["damage"], "[damage]" in text, name)
                    self.assertIn(f"/{f['preparation']}/state_final.csv", text, name)
                    self.assertEqual(f'motion = "load"' in text.split("name = \"top\"")[1], f["bc"] == "cs", name)

    def test_a_name_is_not_read(self):
        # a scene whose name says one thing and whose factors another: the factors win
        text = ('# dem2d scene\n' + case_factors.TAG + json.dumps({"role": "shear", "grain": "C4", "state": "loose", "bc": "cv",
                                                                  "damage": False, "preparation": "C4_loose"}) + '\n[scene]\nname = "C3_dense_cs_damage"\n')
        self.assertEqual(case_factors.parse(text)["grain"], "C4")

    def test_run_folder_finds_its_scene_from_the_campaign_root(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            scene = root / "validation/shear/scenes/quick/X.toml"
            scene.parent.mkdir(parents=True)
            scene.write_text("# x\n" + case_factors.TAG + '{"role": "preparation", "grain": "C3", "state": "loose"}\n[scene]\n')
            folder = root / "runs/quick/X"
            folder.mkdir(parents=True)
            f = case_factors.of_run(folder, {"scene": "validation/shear/scenes/quick/X.toml"})
            self.assertEqual(f["role"], "preparation")
            self.assertIsNone(case_factors.of_run(folder, {"scene": "validation/shear/scenes/quick/missing.toml"}))

    def test_no_factors_line(self):
        self.assertIsNone(case_factors.parse('# dem2d scene\n[scene]\nname = "x"\n'))


if __name__ == "__main__":
    unittest.main()
