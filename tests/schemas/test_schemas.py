"""docs/schemas/*.schema.json against real outputs, with Debian's python3-jsonschema.

summary.json: runs of two scenes (clusters with damage and every optional output, with and without
the energy audit; a bonded pair that blows up) written now by the dem2d binary (DEM2D). results.json: the
output of dem2d-validate (C++, DEM2D_VALIDATE) for a few cases, and the committed reports written by
the Python report scripts (reports/paper, reports/example, reports/acceptance/lammps). reports/results_schema.py reads the same
schema file: a document it refuses, jsonschema refuses too.
"""

import copy
import json
import os
import subprocess
import tempfile
import unittest
from pathlib import Path

import jsonschema

from reports import results_schema

ROOT = Path(__file__).resolve().parents[2]

SCHEMAS = ROOT / "docs" / "schemas"


def schema(name):
    s = json.loads((SCHEMAS / name).read_text())
    jsonschema.Draft202012Validator.check_schema(s)
    return jsonschema.Draft202012Validator(s)


def run_dem2d(scene, out, edit=lambda text: text):
    text = edit(Path(scene).read_text())
    path = out.parent / (out.name + ".toml")
    path.write_text(text)
    code = subprocess.run([os.environ["DEM2D"], "run", str(path), "--out", str(out), "--quiet"],
                          stderr=subprocess.DEVNULL).returncode
    return code, json.loads((out / "summary.json").read_text())


class SummarySchemaTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="dem2d_schema_"))
        cls.validator = schema("summary.schema.json")

    def test_a_run_with_clusters_damage_and_every_output(self):
        code, summary = run_dem2d(ROOT / "python" / "tests" / "reader_scene.toml", self.tmp / "reader")
        self.assertEqual(code, 0)
        self.validator.validate(summary)
        self.assertTrue(summary["energy_J"]["audit"])

    def test_a_blow_up(self):
        scene = (ROOT / "validation" / "analytic" / "scenes" / "bonded_pair.toml").read_text()
        lines = [line for line in scene.splitlines() if not line.startswith(("dt_fraction", "duration_s"))]
        text = "\n".join(lines).replace("[time]", "[time]\nduration_s = 1e-3\ndt_fraction = 1.0")
        (self.tmp / "bonded.toml").write_text(text)
        dt_crit = float(subprocess.run([os.environ["DEM2D"], "check", str(self.tmp / "bonded.toml")], capture_output=True,
                                       text=True, check=True).stdout.split("dt_crit (")[1].split(" s)")[0])
        unstable = text.replace("dt_fraction = 1.0", f"dt_s = {1.05 * dt_crit!r}\nallow_unstable_dt = true")
        (self.tmp / "unstable_src.toml").write_text(unstable)
        code, summary = run_dem2d(self.tmp / "unstable_src.toml", self.tmp / "unstable")
        self.assertEqual(code, 3)
        self.assertEqual(summary["status"], "blow-up")
        self.validator.validate(summary)
        broken = {k: v for k, v in summary.items() if k != "blow_up_reason"}
        self.assertFalse(self.validator.is_valid(broken), "a blow-up without its reason must be refused")

    def test_without_the_energy_audit(self):
        code, summary = run_dem2d(ROOT / "python" / "tests" / "reader_scene.toml", self.tmp / "noaudit",
                                  lambda text: text.replace("[output]\n", "[output]\nenergy_audit = false\n"))
        self.assertEqual(code, 0)
        self.assertFalse(summary["energy_J"]["audit"])
        self.validator.validate(summary)
        self.assertNotIn("residual_relative", summary["energy_J"])
        summary["energy_J"]["audit"] = True
        self.assertFalse(self.validator.is_valid(summary), "an audited run without its residual must be refused")

    def test_new_fields_are_allowed_wrong_types_are_not(self):
        _, summary = run_dem2d(ROOT / "python" / "tests" / "reader_scene.toml", self.tmp / "again")
        grown = dict(summary, run_json="run.json", walls=[dict(w, new_N=1.0) for w in summary["walls"]])
        self.validator.validate(grown)
        for key, bad in (("discs", "19"), ("status", "done"), ("files", [{"name": "x"}])):
            self.assertFalse(self.validator.is_valid(dict(summary, **{key: bad})), key)


class ResultsSchemaTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.validator = schema("results.schema.json")

    def test_dem2d_validate_writes_valid_results(self):
        out = Path(tempfile.mkdtemp(prefix="dem2d_validate_"))
        subprocess.run([os.environ["DEM2D_VALIDATE"], "--out", str(out), "--case", "analytic.incline",
                        "--case", "clusters.table1"], check=True, stdout=subprocess.DEVNULL)
        results = json.loads((out / "results.json").read_text())
        self.assertGreater(len(results["checks"]), 0)
        self.validator.validate(results)
        self.assertEqual(results_schema.validate(results), [])

    def test_the_committed_reports_are_valid(self):
        for path in (ROOT / "reports" / "paper" / "results.json", ROOT / "reports" / "example" / "results.json",
                     ROOT / "reports" / "acceptance" / "lammps" / "results.json"):
            results = json.loads(path.read_text())
            self.validator.validate(results)
            self.assertEqual(results_schema.validate(results), [], str(path))

    def test_both_validators_refuse_the_same_defects(self):
        good = json.loads((ROOT / "reports" / "example" / "results.json").read_text())
        defects = {
            "a check without verdict": lambda r: r["checks"][0].pop("verdict"),
            "no figures": lambda r: r.pop("figures"),
            "pass not a boolean": lambda r: r["checks"][0].__setitem__("pass", "yes"),
            "a section without text": lambda r: r["sections"][0].pop("text"),
            "solver without git": lambda r: r["solver"].pop("git"),
        }
        for name, spoil in defects.items():
            bad = copy.deepcopy(good)
            spoil(bad)
            self.assertFalse(self.validator.is_valid(bad), name)
            self.assertNotEqual(results_schema.validate(bad), [], name)


if __name__ == "__main__":
    unittest.main()
