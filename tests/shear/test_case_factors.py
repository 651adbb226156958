"""A case's factors are data: every generated scene carries them in its [case] table
(validation/cases.py), dem2d copies them into the run folder's scene.toml, and the reports read them
from there (validation.cases.run_factors), never out of a case's name or the scene tree."""

import tempfile
import tomllib
import unittest
from pathlib import Path

from dem2d.scene import Scene
from validation import cases
from validation.shear import make_scenes


class FactorsOfEveryScene(unittest.TestCase):
    def test_generated_scenes_state_their_factors(self):
        for profile in make_scenes.PROFILES:
            for case in make_scenes.profile_cases(profile):
                text = cases.scene_text(case, make_scenes.GENERATOR, profile)
                scene = tomllib.loads(text)
                f = scene["case"]
                self.assertIn(f["role"], ("preparation", "shear"), case.name)
                self.assertTrue(case.name.startswith(f"{f['grain']}_{f['state']}"), case.name)
                if f["role"] == "shear":
                    self.assertEqual(f["damage"], "damage" in scene, case.name)
                    self.assertIn(f"/{f['preparation']}/state_final.csv", scene["discs_file"]["path"], case.name)
                    self.assertEqual(f["preparation"], case.depends[0], case.name)
                    self.assertEqual(scene["wall"][1].get("motion") == "load", f["bc"] == "cs", case.name)

    def test_a_name_is_not_read(self):
        # a run folder whose name says one thing and whose factors another: the factors win
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp) / "C3_dense_cs_damage"
            s = Scene(["as read"])
            s.table("case", role="shear", grain="C4", state="loose", bc="cv", damage=False)
            s.write(folder / "scene.toml")
            self.assertEqual(cases.run_factors(folder)["grain"], "C4")

    def test_a_folder_without_scene_toml_has_no_factors(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.assertIsNone(cases.run_factors(Path(tmp)))

    def test_no_none_in_a_case_table(self):
        # TOML has no null: a factor that is None (W0 of a no-damage run) is left out
        self.assertEqual(cases.without_none({"a": None, "b": {"c": None, "d": 1}}), {"b": {"d": 1}})


if __name__ == "__main__":
    unittest.main()
