"""The README's table of the paper's claims is the committed study's (reports/study/claims_table.md,
written by validation/study/study_report.py), between the README's study-table markers."""
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


class ReadmeTable(unittest.TestCase):
    def test_the_readme_shows_the_committed_study(self):
        table = REPO / "reports" / "study" / "claims_table.md"
        self.assertTrue(table.exists(), "reports/study/claims_table.md is not committed: run make study")
        readme = (REPO / "README.md").read_text(encoding="utf-8")
        start, end = "<!-- study-table: reports/study/claims_table.md -->\n", "<!-- /study-table -->"
        self.assertIn(start, readme)
        block = readme.split(start, 1)[1].split(end, 1)[0]
        self.assertEqual(block, table.read_text(encoding="utf-8"), "README's claims table differs from reports/study/claims_table.md: copy it")


if __name__ == "__main__":
    unittest.main()
