"""workflow/summarize.py: the campaign totals (CPU seconds of every case, particle-steps = discs x
steps done) that `make paper` prints at its end, on a hand-made campaign of three cases: one resumed
(its CPU is that of all its segments), one without summary.json, one that never ran."""
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SUMMARIZE = ["-m", "workflow.summarize"]


def write(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data))


class Totals(unittest.TestCase):
    def test_totals_in_summary_and_printed(self):
        with tempfile.TemporaryDirectory() as tmp:
            t = Path(tmp)
            for case in ("a", "b", "c", "d"):
                (t / "scenes" / "camp").mkdir(parents=True, exist_ok=True)
                (t / "scenes" / "camp" / f"{case}.toml").write_text("")
            prov = {"status": "completed", "scene": "x", "scene_sha256": "0"}
            write(t / "runs/camp/a/provenance.json", dict(prov, cpu_s=10.0, cpu_s_all_segments=10.5))
            write(t / "runs/camp/a/summary.json", {"discs": 100, "steps_done": 1000})
            write(t / "runs/camp/b/provenance.json", dict(prov, cpu_s=4.0, cpu_s_all_segments=12.0))  # resumed
            write(t / "runs/camp/b/summary.json", {"discs": 50, "steps_done": 3000})
            write(t / "runs/camp/c/provenance.json", dict(prov, status="failed", cpu_s=None, cpu_s_all_segments=1.5))
            out = t / "runs/camp/campaign_summary.json"
            subprocess.run([sys.executable, *SUMMARIZE, "--scenes", t / "scenes", "--runs", t / "runs", "--campaign", "camp",
                            "--out", out], check=True, capture_output=True)
            s = json.loads(out.read_text())
            self.assertEqual(s["totals"], {"cases": 3, "cpu_s": 24.0, "particle_steps": 100 * 1000 + 50 * 3000,
                                           "cases_without_steps": ["c"]})
            self.assertEqual([c.get("particle_steps") for c in s["cases"]], [100000, 150000, None, None])
            text = subprocess.run([sys.executable, *SUMMARIZE, "--totals", out], check=True, capture_output=True, text=True).stdout
            self.assertIn("campaign camp: total CPU 24.0 s (0.4 CPU-minutes) over 3 cases; 2.500e+05 particle-steps", text)
            self.assertIn("without a summary.json: c", text)
            missing = subprocess.run([sys.executable, *SUMMARIZE, "--totals", t / "none.json"], capture_output=True, text=True)
            self.assertEqual(missing.returncode, 1)


if __name__ == "__main__":
    unittest.main()
