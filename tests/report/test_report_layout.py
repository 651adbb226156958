"""The report's page at 1280 px in Debian's headless chromium: no horizontal overflow (no table
wider than the page, so the tolerance and verdict columns are on screen), with the per-section
tables collapsed (the first screen) and opened; and the first screen's order: the verdict counts,
then the failing and "differs" checks, then the figures, then the collapsed sections.

Pages: the committed paper report's results.json (263 real checks with long notes) rendered by
reports/make_report.py's view and report_html.py (its figure data is not committed, so the figures
point at placeholder files), and the example report assembled whole.
"""

import json
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from reports import make_report, report_html
from tests.report import layout_probe

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def page_from_results(results, folder):
    figures = {f["id"]: f"figures/{make_report.file_safe(f['id'])}.png" for f in results["figures"]}
    path = folder / "index.html"
    path.write_text(report_html.render(make_report.build_view(results, figures)), encoding="utf-8")
    return path


class ReportLayoutTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not layout_probe.chromium():
            raise unittest.SkipTest("no chromium")  # never silently: the CTest test fails on a skip (see CMake)
        cls.tmp = Path(tempfile.mkdtemp(prefix="dem2d_layout_"))
        cls.paper_results = json.loads((ROOT / "reports" / "paper" / "results.json").read_text(encoding="utf-8"))
        cls.paper = page_from_results(cls.paper_results, cls.tmp)
        example = cls.tmp / "example"
        shutil.copytree(ROOT / "reports" / "example", example, ignore=shutil.ignore_patterns("index.html", "report.md", "figures"))
        subprocess.run([sys.executable, "-m", "reports.make_report", str(example)], check=True, capture_output=True)
        cls.example = example / "index.html"

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def assert_fits(self, page, open_details):
        m = layout_probe.measure(page, width=1280, open_details=open_details)
        self.assertGreater(m["tables"], 0)
        self.assertEqual(m["wide_tables"], [], f"{page.name}: tables wider than their box at 1280 px")
        self.assertLessEqual(m["scroll_width"], m["inner_width"], f"{page.name}: the page scrolls sideways")

    def test_the_paper_report_fits_1280_px(self):
        self.assert_fits(self.paper, open_details=False)
        self.assert_fits(self.paper, open_details=True)

    def test_the_example_report_fits_1280_px(self):
        self.assert_fits(self.example, open_details=True)

    def test_the_first_screen_order(self):
        html = self.paper.read_text(encoding="utf-8")
        order = [html.index(marker) for marker in
                 ('id="summary"', 'id="attention"', 'id="figures"', '<details><summary>All ')]
        self.assertEqual(order, sorted(order))
        attention = html[html.index('id="attention"'):html.index('id="figures"')]
        for c in self.paper_results["checks"]:
            listed = f'>{c["id"]}<' in attention
            # a failed check and every verdict that the paper is not matched: the run checks' "differs
            # from the paper" and the scored claims' "differs" (validation/shear/paper_comparisons.py)
            self.assertEqual(listed, c["verdict"] in ("fail", "differs from the paper", "differs"), c["id"])

    def test_counts_per_section_add_up(self):
        view = make_report.build_view(self.paper_results, {f["id"]: "x.png" for f in self.paper_results["figures"]})
        for s in view["sections"]:
            n = sum(sum(v.values()) for v in s["counts"].values())
            self.assertEqual(n, len(s["checks"]), s["id"])
        self.assertEqual(sum(sum(v.values()) for v in view["totals"].values()), len(self.paper_results["checks"]))

    def test_invariants_are_counted_apart(self):
        results = json.loads(json.dumps(self.paper_results))
        for c in results["checks"]:
            c.pop("invariant", None)
        marked = [c for c in results["checks"] if c["id"].endswith((".top_fixed", ".glued_exact"))]
        self.assertGreater(len(marked), 0)
        for c in marked:
            c["invariant"] = True
        view = make_report.build_view(results, {f["id"]: "x.png" for f in results["figures"]})
        self.assertEqual(sum(view["totals"]["invariants"].values()), len(marked))
        self.assertEqual(sum(view["totals"]["comparisons"].values()), len(results["checks"]) - len(marked))
        html = report_html.render(view)
        self.assertIn(f"{len(marked)} of them invariants", html)
        self.assertEqual(html.count('<span class="invariant">invariant</span>'), len(marked))


if __name__ == "__main__":
    unittest.main()
