"""What the documentation states about the committed scenes holds for them (CTest docs.scene_statements):

- every "N teeth of P mm [in W mm]" and "N teeth in W mm" of the Markdown files and of the shear scene
  writer's text (make_scenes.py, which the report prints) matches a committed scene: a sawtooth of
  period P (to the digits stated) in a periodic width W with W / P = N teeth;
- the step presets docs/scene_reference.md lists are solver/scene/step_presets.hpp's;
- the shear report's "step X x the critical step" is the shear scenes' dt_fraction, and its
  preparation step the preparations'.

Scenes: every TOML file under validation/, examples/, reference_data/golden/ and every ```toml block
of docs/*.md. A statement that matches none fails with the file and line. Standard library only."""

import re
import tomllib
import unittest
from pathlib import Path

from validation.shear import shear_report

REPO = Path(__file__).resolve().parents[2]
TEETH_OF = re.compile(r"(?<![\d.])(\d+) teeth of ([0-9.]+) mm(?: in (?:the [\w-]+ profile's |a )?([0-9.]+) mm)?")
TEETH_IN = re.compile(r"(?<![\d.])(\d+) teeth in (?:the [\w-]+ profile's |a )?([0-9.]+) mm")


def documents():
    """(path, text) of the files whose statements are checked."""
    paths = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md")), *sorted((REPO / "examples").glob("*/README.md")),
             REPO / "validation" / "shear" / "make_scenes.py"]
    return [(p, p.read_text(encoding="utf-8")) for p in paths]


def sawtooth_cells():
    """{(period_m, width_m)} of the sawtooth walls of every committed scene and docs/*.md scene block."""
    texts = [p.read_text(encoding="utf-8") for root in ("validation", "examples", "reference_data/golden")
             for p in sorted((REPO / root).rglob("*.toml"))]
    for doc in sorted((REPO / "docs").glob("*.md")):
        texts += re.findall(r"```toml\n(.*?)```", doc.read_text(encoding="utf-8"), re.S)
    cells = set()
    for text in texts:
        try:
            scene = tomllib.loads(text)
        except tomllib.TOMLDecodeError:
            continue
        width = scene.get("domain", {}).get("periodic_width_m")
        for wall in scene.get("wall", []) if isinstance(scene.get("wall"), list) else []:
            if wall.get("shape") == "sawtooth" and width and "tooth_period_m" in wall:
                cells.add((wall["tooth_period_m"], width))
    return cells


def close(stated, value_m):
    """`stated` (mm, as written) equals value_m to the digits written."""
    decimals = len(stated.split(".")[1]) if "." in stated else 0
    return abs(float(stated) - value_m * 1e3) <= 0.5 * 10 ** -decimals * (1 + 1e-9)


def line_of(text, index):
    return text.count("\n", 0, index) + 1


class TeethStatementsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cells = sawtooth_cells()
        cls.docs = documents()

    def test_the_scenes_were_found(self):
        self.assertGreater(len(self.cells), 3)

    def test_every_teeth_statement_matches_a_committed_scene(self):
        checked, wrong = 0, []
        for path, text in self.docs:
            for m in TEETH_OF.finditer(text):
                n, period, width = int(m.group(1)), m.group(2), m.group(3)
                ok = any(close(period, p) and round(w / p) == n and (width is None or close(width, w)) for p, w in self.cells)
                checked += 1
                if not ok:
                    wrong.append(f"{path.relative_to(REPO)}:{line_of(text, m.start())}: '{m.group(0)}'")
            for m in TEETH_IN.finditer(text):
                n, width = int(m.group(1)), m.group(2)
                checked += 1
                if not any(close(width, w) and round(w / p) == n for p, w in self.cells):
                    wrong.append(f"{path.relative_to(REPO)}:{line_of(text, m.start())}: '{m.group(0)}'")
        self.assertGreater(checked, 3, "no statement found: the patterns would check nothing")
        self.assertEqual(wrong, [], "statements that no committed scene has (sawtooth period and width): " + "; ".join(wrong))


class PresetAndStepStatementsTest(unittest.TestCase):
    def test_the_documented_presets_are_the_solvers(self):
        header = (REPO / "solver" / "scene" / "step_presets.hpp").read_text(encoding="utf-8")
        solver = dict((name, float(v)) for name, v in re.findall(r'\{"(\w+)", ([0-9.]+)\}', header))
        doc = (REPO / "docs" / "scene_reference.md").read_text(encoding="utf-8")
        row = next(line for line in doc.splitlines() if line.startswith("| `preset` |"))
        names = re.findall(r'`"(\w+)"`', row)
        values = [float(v) for v in re.search(r"`dt_fraction` ([0-9.]+), ([0-9.]+) and ([0-9.]+)", row).groups()]
        self.assertEqual(dict(zip(names, values)), solver)

    def test_the_shear_report_states_the_scenes_steps(self):
        scenes = REPO / "validation" / "shear" / "scenes"
        for profile in ("quick", "paper"):
            shear = tomllib.loads((scenes / profile / "C5A_dense_cs_damage.toml").read_text())["time"]["dt_fraction"]
            prep = tomllib.loads((scenes / profile / "C5A_dense.toml").read_text())["time"]["dt_fraction"]
            text = shear_report.section_text(profile, [])
            self.assertIn(f"step {shear:g} x the critical step in the shear runs ({prep:g} in the preparations)", text, profile)


if __name__ == "__main__":
    unittest.main()
