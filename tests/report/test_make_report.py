"""Tests of reports/make_report.py on a temporary copy of reports/example.

Run from the repo root:
    python3 -m unittest discover -s tests/report -t . -p 'test_*.py'
Needs python3 with Debian's python3-jinja2 and python3-jsonschema, and gnuplot (Debian: gnuplot-nox) on PATH.
"""

import json
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

# tests/report/test_make_report.py -> the repo root is two folders up.
from reports import make_report  # for the unit tests of the formatting helpers

REPO_ROOT = Path(__file__).resolve().parent.parent.parent
EXAMPLE = REPO_ROOT / "reports" / "example"


def run_assembler(report_dir):
    """Run the assembler as a user would; return the CompletedProcess."""
    return subprocess.run([sys.executable, "-m", "reports.make_report", str(report_dir)],
                          capture_output=True, text=True, timeout=300)


class ExampleReportTest(unittest.TestCase):
    """Assemble the example once; check the outputs."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="dem2d_report_")
        cls.dir = Path(cls.tmp.name) / "example"
        shutil.copytree(EXAMPLE, cls.dir,
                        ignore=shutil.ignore_patterns("index.html", "report.md", "figures"))
        cls.results = json.loads((cls.dir / "results.json").read_text(encoding="utf-8"))
        cls.proc = run_assembler(cls.dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_exit_zero_even_with_a_failing_check(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        self.assertTrue(any(not c["pass"] for c in self.results["checks"]))

    def test_prints_path_of_index_html(self):
        self.assertEqual(self.proc.stdout.strip().splitlines()[-1],
                         str((self.dir / "index.html").resolve()))

    def html(self):
        """The page, without the <wbr> marks that let ids wrap after '_' and '.'."""
        return (self.dir / "index.html").read_text(encoding="utf-8").replace("<wbr>", "")

    def test_the_page_leads_with_the_claims_then_the_checks_verdict(self):
        # issue 27 item 8: the first screen is the paper's claims as the study decides them, then the checks' counts
        body = self.html().split("<body>", 1)[1].lstrip()
        self.assertTrue(body.startswith('<h2 id="claims" class="first">The paper'), body[:120])
        failing = sum(c["verdict"] == "fail" for c in self.results["checks"])
        banner = body[body.index('<p class="banner'):]
        self.assertTrue(banner.startswith('<p class="banner v-bad">FAIL: '), banner[:120])
        self.assertIn(f"FAIL: {failing} check" if failing == 1 else f"FAIL: {failing} checks", banner.splitlines()[0])

    def test_index_html_contains_every_check_id(self):
        html = self.html()
        for check in self.results["checks"]:
            self.assertIn(check["id"], html)

    def test_fail_verdict_is_marked_as_fail(self):
        self.assertIn('<td class="verdict v-bad">fail</td>', self.html())
        self.assertIn('<td class="verdict v-good">pass</td>', self.html())
        self.assertIn('<p class="summary">2 checks: 1 pass, 1 fail</p>', self.html())   # only the words that occur
        # the example's own checks hold no claim of the paper: no word of them after the study's claims table
        own = self.html().split("<body>", 1)[1].split('<p class="banner', 1)[1]
        self.assertNotIn("differ", own)

    def test_one_stylesheet_inlined(self):
        css = (REPO_ROOT / "reports" / "templates" / "report.css").read_text(encoding="utf-8")
        self.assertIn(css, self.html())
        self.assertNotIn("<link", self.html())

    def test_text_is_escaped(self):
        html = self.html()
        self.assertIn("a &lt; b &amp; c | d.", html)
        self.assertNotIn("<b>this</b>", html)

    def test_png_exists_and_is_embedded(self):
        png = self.dir / "figures" / "example-damped-xy.png"
        self.assertTrue(png.is_file())
        self.assertGreater(png.stat().st_size, 1000)
        self.assertEqual(png.read_bytes()[:8], b"\x89PNG\r\n\x1a\n")
        self.assertIn('src="figures/example-damped-xy.png"', self.html())

    def test_markdown_has_the_same_content(self):
        md = (self.dir / "report.md").read_text(encoding="utf-8")
        for check in self.results["checks"]:
            self.assertIn(check["id"], md)
        self.assertIn("![Damped oscillation](figures/example-damped-xy.png)", md)
        self.assertIn("**fail**", md)
        self.assertIn("\n\nIt has two checks", md)   # a paragraph of its own
        self.assertIn("a &lt; b &amp; c \\| d.", md)   # escaped, and the pipe does not split the cell


class FirstScreenTest(unittest.TestCase):
    """What results.json's first_screen names opens the page: a section's table (the trade report's presets)."""

    def test_a_section_table_first_and_lists_in_the_text(self):
        results = json.loads((EXAMPLE / "results.json").read_text(encoding="utf-8"))
        results["first_screen"] = ["example.presets"]
        results["sections"][0]["tables"] = [{"id": "presets", "title": "Step presets", "columns": ["preset", "dt / dt_crit"],
                                             "rows": [["fast", 0.2], ["balanced", 0.1]], "notes": "0.3 is not free"}]
        results["sections"][0]["text"] = "Lead line:\n- first item\n  continued\n- second item"
        view = make_report.build_view(results, {f["id"]: "x.png" for f in results["figures"]})
        html = make_report.render.html("report.html.j2", **view)
        body = html.split("<body>", 1)[1].lstrip()
        self.assertTrue(body.startswith('<h2 id="first-table-example-presets" class="first">Step presets</h2>'), body[:120])
        self.assertIn("<td>fast</td><td>0.2</td>", body)
        self.assertTrue("<p>Lead line:</p><ul>\n<li>first item continued</li>\n<li>second item</li>" in html)
        self.assertNotIn("The paper's claims", html)
        md = make_report.render.markdown("report.md.j2", **view)
        self.assertTrue(md.startswith('<a id="first-table-example-presets"></a>\n\n## Step presets'), md[:120])
        self.assertIn("- first item continued\n- second item", md)

    def test_an_unknown_first_screen_is_an_error(self):
        results = json.loads((EXAMPLE / "results.json").read_text(encoding="utf-8"))
        results["first_screen"] = ["example.nothing"]
        with self.assertRaises(make_report.ReportError):
            make_report.build_view(results, {f["id"]: "x.png" for f in results["figures"]})


class MalformedResultsTest(unittest.TestCase):
    """Broken inputs give exit 1 and a message naming the problem."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="dem2d_report_")
        self.dir = Path(self.tmp.name) / "example"
        shutil.copytree(EXAMPLE, self.dir,
                        ignore=shutil.ignore_patterns("index.html", "report.md", "figures"))
        self.results = json.loads((self.dir / "results.json").read_text(encoding="utf-8"))

    def tearDown(self):
        self.tmp.cleanup()

    def run_with(self, results):
        (self.dir / "results.json").write_text(json.dumps(results), encoding="utf-8")
        run = run_assembler(self.dir)
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        self.assertFalse((self.dir / "index.html").exists())
        return run.stderr

    def test_missing_checks(self):
        del self.results["checks"]
        self.assertIn('missing top-level key "checks"', self.run_with(self.results))

    def test_check_without_id(self):
        del self.results["checks"][1]["id"]
        stderr = self.run_with(self.results)
        self.assertIn('checks[1] (no id; title "Amplitude after one period"): '
                      'missing key "id"', stderr)

    def test_check_missing_key_names_the_check(self):
        del self.results["checks"][0]["verdict"]
        self.assertIn('checks[0] (id "example.damped.period"): missing key "verdict"',
                      self.run_with(self.results))

    def test_not_json(self):
        (self.dir / "results.json").write_text("{ not json", encoding="utf-8")
        run = run_assembler(self.dir)
        self.assertEqual(run.returncode, 1)
        self.assertIn("not valid JSON", run.stderr)

    def test_missing_results_json(self):
        (self.dir / "results.json").unlink()
        run = run_assembler(self.dir)
        self.assertEqual(run.returncode, 1)
        self.assertIn("results.json: file not found", run.stderr)

    def test_gnuplot_failure_names_figure_and_shows_stderr(self):
        broken = self.dir / "broken.gp"  # an absolute "script" path is allowed
        broken.write_text("plot datadir.'/no_such_file.csv' using 1:2\n", encoding="utf-8")
        self.results["figures"][0]["script"] = str(broken)
        stderr = self.run_with(self.results)
        self.assertIn('figure "example.damped.xy": gnuplot exited with status', stderr)
        self.assertIn("no_such_file.csv", stderr)  # gnuplot's own message


class FormattingTest(unittest.TestCase):
    def test_four_significant_digits(self):
        cases = {1.0012e-5: "1.001e-5", 0.0012: "0.0012", 1.23456: "1.235", 123.456: "123.5",
                 12345.6: "12350", 1e5: "1e5", -3.14159e7: "-3.142e7", 0: "0", 7: "7"}
        for x, text in cases.items():
            self.assertEqual(make_report.format_number(x), text, x)

    def test_values_and_tolerances(self):
        self.assertEqual(make_report.format_value(None), "\u2014")
        self.assertEqual(make_report.format_value("n/a"), "n/a")
        self.assertEqual(make_report.format_tolerance(
            {"tolerance": 0.005, "tolerance_mode": "relative"}), "\u2264 0.005 (relative)")
        self.assertEqual(make_report.format_tolerance(
            {"tolerance": [0.9, 1.1], "tolerance_mode": "band"}), "[0.9, 1.1] (band)")

    def test_file_safe_names(self):
        self.assertEqual(make_report.file_safe("analytic.normal_impact.force"),
                         "analytic-normal_impact-force")


if __name__ == "__main__":
    unittest.main()
