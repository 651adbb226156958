"""One vocabulary of verdicts (reports/vocabulary.py) everywhere: the results schema enforces it, the C++
harness writes and prints its words (validation/harness/verdict.hpp, dem2d-validate's console lines:
DEM2D_VALIDATE), the study decides claims in it (validation/study/verdicts.py), the Python checks
(validation/shear/report_checks.py) and reports/report_verdict.py count failures by it.

Run from the repo root: python3 -m unittest tests.report.test_vocabulary
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from reports import results_schema, vocabulary
from validation.shear.report_checks import Checks
from validation.study import verdicts as study_verdicts

ROOT = Path(__file__).resolve().parents[2]


class VocabularyTest(unittest.TestCase):
    def test_the_schema_enforces_the_vocabulary(self):
        self.assertEqual(tuple(results_schema.SCHEMA["$defs"]["check"]["properties"]["verdict"]["enum"]), vocabulary.VERDICTS)
        example = json.loads((ROOT / "reports" / "example" / "results.json").read_text())
        example["checks"][0]["verdict"] = "differs from the paper"   # the old word of the paper comparisons
        self.assertIn("is not in the vocabulary", " ".join(results_schema.validate(example)))

    def test_the_cpp_harness_has_the_same_words_in_the_same_order(self):
        header = (ROOT / "validation" / "harness" / "verdict.hpp").read_text()
        named = dict(re.findall(r'(\w+) = "([a-z ]+)"', header))
        order = re.search(r"o = \{(.*?)\};", header, re.S).group(1)
        words = tuple(named.get(w.strip(), w.strip().strip('"')) for w in order.split(","))
        self.assertEqual(words, vocabulary.VERDICTS)

    def test_the_study_decides_claims_in_it(self):
        self.assertEqual(tuple(study_verdicts.VERDICTS), vocabulary.CLAIM)
        self.assertIn(study_verdicts.decide((1.0, 0.5, 1.5), 0, 2), vocabulary.CLAIM)
        self.assertIn(study_verdicts.decide(None, 0, 2), vocabulary.CLAIM)

    def test_counts_text_names_only_what_occurs(self):
        self.assertEqual(vocabulary.counts_text(["pass"] * 9 + ["info"] * 2), "11 checks: 9 pass, 2 info")
        self.assertEqual(vocabulary.counts_text(["pass", "differs", "holds"]),
                         "1 check: 1 pass; 1 claim of the paper: 1 differs; 1 invariant: 1 holds")
        self.assertNotIn("differ", vocabulary.counts_text(["pass", "fail", "info"]))

    def test_the_python_checks_write_it(self):
        ck = Checks("s", "kind")
        self.assertEqual(ck.band("c", "b", "inside", 1.5, 1, 2, "-", "r", "t")["verdict"], "reproduced")
        outside = ck.band("c", "o", "outside", 3.0, 1, 2, "-", "r", "t")
        self.assertEqual((outside["verdict"], outside["pass"]), ("differs", False))
        self.assertEqual(ck.invariant(ck.at_most("c", "i", "kept", 0.0, 0.0, "-", "r", "t"))["verdict"], "holds")
        violated = ck.invariant(ck.at_most("c", "v", "broken", 1.0, 0.0, "-", "r", "t"))
        self.assertEqual((violated["verdict"], violated["invariant"]), ("violated", True))
        untested = ck.info("c", "n", "no value", float("nan"), "-")
        self.assertEqual((untested["verdict"], untested["pass"]), ("info", True))
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "results.json"
            from validation.shear.report_checks import new_results
            new_results(path, "t", "p")
            self.assertEqual(ck.merge_into(path, "S", "text"), ["c.v"])   # a violated invariant is a failure, a "differs" is not

    def test_an_acceptance_report_counts_checks_not_claims(self):
        from reports import acceptance_page
        results = json.loads((ROOT / "reports" / "acceptance" / "lammps" / "results.json").read_text())
        self.assertEqual(results_schema.validate(results), [])
        verdicts = [c["verdict"] for c in results["checks"]]
        summary = acceptance_page.view(results)["summary"]
        self.assertTrue(summary.startswith(f"{len(verdicts)} checks: "), summary)
        self.assertIn(f"{verdicts.count('not tested')} not tested", summary)
        self.assertNotIn("claim", summary)

    def test_report_verdict_fails_on_fail_and_violated_only(self):
        example = json.loads((ROOT / "reports" / "example" / "results.json").read_text())
        with tempfile.TemporaryDirectory() as tmp:
            def run(verdicts):
                for c, (v, passed) in zip(example["checks"], verdicts):
                    c["verdict"], c["pass"] = v, passed
                (Path(tmp) / "results.json").write_text(json.dumps(example))
                return subprocess.run([sys.executable, "-m", "reports.report_verdict", tmp], capture_output=True, text=True)
            self.assertEqual(run([("pass", True), ("differs", False)]).returncode, 0)
            ok = run([("pass", True), ("differs", False)]).stdout
            self.assertIn("1 check: 1 pass; 1 claim of the paper: 1 differs; none failed", ok)
            self.assertIn("  differs example.damped.peak_decay", ok)
            self.assertEqual(run([("pass", True), ("fail", False)]).returncode, 1)


@unittest.skipUnless(os.environ.get("DEM2D_VALIDATE"), "DEM2D_VALIDATE (the dem2d-validate binary) not given")
class ConsoleTest(unittest.TestCase):
    def test_dem2d_validate_prints_the_words_of_its_results(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = subprocess.run([os.environ["DEM2D_VALIDATE"], "--out", tmp, "--case", "clusters.angularity", "--case", "analytic.incline"],
                                 capture_output=True, text=True)
            results = json.loads((Path(tmp) / "results.json").read_text())
        self.assertEqual(results_schema.validate(results), [])
        lines = run.stdout.splitlines()
        for case in ("clusters.angularity", "analytic.incline"):
            mine = [c["verdict"] for c in results["checks"] if c["case"] == case]
            line = next(x for x in lines if x.startswith(case + " "))
            self.assertIn(" " + vocabulary.counts_text(mine) + "  (", line)
        for c in results["checks"]:
            printed = any(x.startswith(f"   {c['verdict']} {c['id']}:") for x in lines)
            self.assertEqual(printed, c["verdict"] in ("fail", "differs"), c["id"])
        self.assertNotIn("FAIL", run.stdout)
        failed = sum(c["verdict"] == "fail" for c in results["checks"])
        self.assertTrue(lines[-1].startswith(vocabulary.counts_text(c["verdict"] for c in results["checks"])
                                             + ("; none failed" if not failed else f"; {failed} failed")), lines[-1])
        self.assertEqual(run.returncode, 1 if failed else 0)


if __name__ == "__main__":
    unittest.main()
