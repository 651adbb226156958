"""Every report's page at 1280 px in Debian's headless chromium: no horizontal overflow (no table
wider than the page, so the tolerance and verdict columns are on screen), with the collapsed tables
closed and opened; and its first screen: the page opens with the heading of what it leads with and the
first row of that table is visible without scrolling (900 px):

  latest      dem2d-validate's report of two cases (DEM2D_VALIDATE) assembled by make_report: the claims
  paper       the committed paper report's results.json (269 real checks with long notes; its figure
              data is not committed, so the figures point at placeholder files): the claims
  example     reports/example assembled whole: the claims
  trade       the trade study's toy campaign (tests/report/fixtures/trade_toy/results.json, written by
              validation/trade/trade_report.py --new on tests/trade's toy): the presets table
  study       the study page of a synthetic scorecard over the real claims (validation/study/study_html.py):
              the claims at the defended profile
  acceptance  every committed reports/acceptance/<solver>/results.json (reports/acceptance_page.py): the
              pass counts per case
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from reports import acceptance_page, make_report, render, vocabulary
from tests.report import layout_probe

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SCREEN = 900  # px: the first screen of a 1280 x 900 window


def page_from_results(results, path):
    figures = {f["id"]: f"figures/{make_report.file_safe(f['id'])}.png" for f in results["figures"]}
    path.write_text(render.html("report.html.j2", **make_report.build_view(results, figures)), encoding="utf-8")
    return path


def synthetic_study(folder):
    """The study page of a synthetic scorecard: every claim of reference_data/paper_claims.csv in three
    configurations, the verdicts cycling through the vocabulary (a layout test, not a result)."""
    from validation.claims.claim_table import load_claims  # tests may import validation
    from validation.study import study_html
    claims = load_claims()
    order = ["base", "W0_2p5e6", "scale1_tall"]
    configurations = {"base": {"W0": 1e7, "size_scale": 2}, "W0_2p5e6": {"W0": 2.5e6, "size_scale": 2, "varies": ["W0"]},
                      "scale1_tall": {"W0": 1e7, "size_scale": 1, "varies": ["size_scale"]}}
    rows = []
    for k, (cid, c) in enumerate(claims.items()):
        for j, config in enumerate(order):
            role = "invariant" if c["kind"] == "invariant" else "claim"
            rows.append({"claim": cid, "base_claim": cid, "configuration": config, "role": role, "same_runs_as": "base" if j == 1 else "",
                         "values": {}, "seeds": 3, "mean": 1.25 + k, "ci_low": None if role == "invariant" else 1.0 + k,
                         "ci_high": None if role == "invariant" else 1.5 + k, "band_low": c["low"], "band_high": c["high"],
                         "band_source": c["band_source"], "verdict": "holds" if role == "invariant" else vocabulary.CLAIM[(k + j) % 4]})
    table = [(c, {v: 2 for v in vocabulary.CLAIM}, int(c != "base"), [("W0", c == "base", "the paper's W0 is 1e7 J/m^3")]) for c in order]
    choice = study_html.choice_html(table, "base", {cid: ("hinges", ["base"], ["scale1_tall"], []) for cid in claims}, configurations)
    folder.mkdir(parents=True, exist_ok=True)
    study_html.write_html(folder / "index.html", rows, order, claims, configurations, [], "base", [], "runs/study", choice, chosen="base")
    return folder / "index.html"


class ReportLayoutTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not layout_probe.chromium():
            raise unittest.SkipTest("no chromium")  # never silently: the CTest test fails on a skip (see CMake)
        cls.tmp = Path(tempfile.mkdtemp(prefix="dem2d_layout_"))
        cls.paper_results = json.loads((ROOT / "reports" / "paper" / "results.json").read_text(encoding="utf-8"))
        cls.pages = {"paper": page_from_results(cls.paper_results, cls.tmp / "paper.html")}
        example = cls.tmp / "example"
        shutil.copytree(ROOT / "reports" / "example", example, ignore=shutil.ignore_patterns("index.html", "report.md", "figures"))
        subprocess.run([sys.executable, "-m", "reports.make_report", str(example)], check=True, capture_output=True)
        cls.pages["example"] = example / "index.html"
        latest = cls.tmp / "latest"
        subprocess.run([os.environ["DEM2D_VALIDATE"], "--out", str(latest), "--case", "analytic.incline", "--case", "clusters.angularity"],
                       check=True, capture_output=True)
        subprocess.run([sys.executable, "-m", "reports.make_report", str(latest)], check=True, capture_output=True)
        cls.pages["latest"] = latest / "index.html"
        cls.trade_results = json.loads((HERE / "fixtures" / "trade_toy" / "results.json").read_text(encoding="utf-8"))
        cls.pages["trade"] = page_from_results(cls.trade_results, cls.tmp / "trade.html")
        cls.pages["study"] = synthetic_study(cls.tmp / "study")
        for path in sorted((ROOT / "reports" / "acceptance").glob("*/results.json")):
            page = cls.tmp / f"acceptance_{path.parent.name}.html"
            page.write_text(acceptance_page.html(json.loads(path.read_text(encoding="utf-8"))), encoding="utf-8")
            cls.pages[f"acceptance {path.parent.name}"] = page
        cls.measured = {name: layout_probe.measure(page, width=1280, height=SCREEN) for name, page in cls.pages.items()}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def assert_fits(self, name, m):
        self.assertGreater(m["tables"], 0, name)
        self.assertEqual(m["wide_tables"], [], f"{name}: tables wider than their box at 1280 px")
        self.assertLessEqual(m["scroll_width"], m["inner_width"], f"{name}: the page scrolls sideways")

    def test_every_page_fits_1280_px_closed_and_open(self):
        for name, page in self.pages.items():
            with self.subTest(name):
                self.assert_fits(name, self.measured[name])
                self.assert_fits(name + " (details open)", layout_probe.measure(page, width=1280, open_details=True))

    def test_every_first_screen(self):
        leads = {"paper": "claims", "example": "claims", "latest": "claims", "trade": "first-table-trade-presets", "study": "claims"}
        leads.update({name: "per-case" for name in self.pages if name.startswith("acceptance")})
        for name, m in self.measured.items():
            with self.subTest(name):
                first = m["first_screen"][0]
                self.assertEqual(m["first_element"], f"H2#{leads[name]}", f"{name}: the page opens with something else")
                self.assertEqual(first["id"], leads[name])
                if first["rows"]:  # the claims table exists only where the study was run (reports/study)
                    self.assertLess(first["first_row_bottom"], SCREEN, f"{name}: the first row of its first table is below the first screen")

    def test_the_trade_report_leads_with_its_presets_and_never_says_differ(self):
        m = self.measured["trade"]["first_screen"][0]
        self.assertEqual(m["rows"], 3)   # fast, balanced, reference
        html = self.pages["trade"].read_text(encoding="utf-8").split("<body>", 1)[1]
        self.assertNotRegex(html.lower(), r"\bdiffers?\b")   # the verdict word ("the per-seed differences" is statistics)
        self.assertNotIn("The paper's claims", html)

    def test_the_paper_report_order(self):
        html = self.pages["paper"].read_text(encoding="utf-8")
        order = [html.index(marker) for marker in
                 ('id="claims"', '<p class="banner', 'id="summary"', 'id="attention"', 'id="figures"', '<details><summary>All ')]
        self.assertEqual(order, sorted(order))
        attention = html[html.index('id="attention"'):html.index('id="figures"')]
        for c in self.paper_results["checks"]:
            listed = f'>{c["id"].replace(".", ".<wbr>").replace("_", "_<wbr>")}<' in attention
            self.assertEqual(listed, c["verdict"] in vocabulary.ATTENTION, c["id"])

    def test_counts_per_section_add_up(self):
        view = make_report.build_view(self.paper_results, {f["id"]: "x.png" for f in self.paper_results["figures"]})
        for s in view["sections"]:
            self.assertEqual(sum(s["counts"].values()), len(s["checks"]), s["id"])
        self.assertEqual(sum(view["totals"].values()), len(self.paper_results["checks"]))

    def test_invariants_are_counted_apart(self):
        marked = [c for c in self.paper_results["checks"] if c.get("invariant")]
        self.assertGreater(len(marked), 0)
        self.assertTrue(all(c["verdict"] in vocabulary.INVARIANT for c in marked))
        view = make_report.build_view(self.paper_results, {f["id"]: "x.png" for f in self.paper_results["figures"]})
        self.assertEqual(sum(view["totals"].get(v, 0) for v in vocabulary.INVARIANT), len(marked))
        html = self.pages["paper"].read_text(encoding="utf-8")
        self.assertIn(f"{len(marked)} invariants: ", html)
        self.assertEqual(html.count('<span class="invariant">invariant</span>'), len(marked))


if __name__ == "__main__":
    unittest.main()
