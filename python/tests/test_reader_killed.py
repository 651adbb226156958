"""python/dem2d on runs that did not end: a time series cut inside its last row (at every kind of cut
position) loses that row with a warning naming the file and the line; a run killed with SIGKILL, one
stopped by SIGTERM and one still running are told apart by run.status."""

import json
import shutil
import signal
import subprocess
import tempfile
import time
import unittest
import warnings
from pathlib import Path

import numpy

import run_fixture
from dem2d import PartialRowWarning, load_run

SHEAR_CELL = Path(__file__).resolve().parents[2] / "examples" / "shear_cell" / "scene.toml"


def dead_pid():
    child = subprocess.Popen(["true"])
    child.wait()
    return child.pid


def start_run(out):
    """dem2d run of the shear cell example (seconds long) in the background, once it has written rows."""
    proc = subprocess.Popen([run_fixture.dem2d(), "run", str(SHEAR_CELL), "--out", str(out), "--quiet"])
    series = out / "timeseries.csv"
    deadline = time.time() + 60
    while time.time() < deadline and proc.poll() is None:
        if series.exists() and series.read_text().count("\n") > 12:
            return proc
        time.sleep(0.01)
    proc.kill()
    raise AssertionError("the shear cell run ended or wrote no rows before it could be stopped")


class CutTimeSeriesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.source = run_fixture.run_folder() / "timeseries.csv"
        cls.text = cls.source.read_text()
        cls.complete = load_run(run_fixture.run_folder()).timeseries

    def cut_folder(self, text):
        folder = Path(tempfile.mkdtemp(prefix="dem2d_cut_"))
        self.addCleanup(shutil.rmtree, folder)
        (folder / "timeseries.csv").write_text(text)
        (folder / "run.json").write_text(json.dumps({"scene": "x.toml", "status": "running"}))
        (folder / "run.lock").write_text(f"{dead_pid()}\n")
        return folder

    def test_a_row_cut_anywhere_is_left_out_with_its_file_and_line(self):
        last_start = self.text.rstrip("\n").rfind("\n") + 1
        last_line_number = self.text.count("\n")
        last_row = self.text[last_start:].rstrip("\n")
        cuts = {"inside the first number": last_start + 1, "after a comma": last_start + last_row.index(",") + 1,
                "inside the last number": len(self.text) - 3, "before the line end": len(self.text) - 1}
        for where, cut in cuts.items():
            with self.subTest(where):
                folder = self.cut_folder(self.text[:cut])
                with warnings.catch_warnings(record=True) as caught:
                    warnings.simplefilter("always")
                    ts = load_run(folder).timeseries
                messages = [str(w.message) for w in caught if issubclass(w.category, PartialRowWarning)]
                self.assertEqual(len(messages), 1, where)
                self.assertIn(f"{folder / 'timeseries.csv'}:{last_line_number}:", messages[0])
                rows = len(self.complete["step"]) - 1
                for name, values in ts.items():
                    self.assertEqual(len(values), rows, name)
                    numpy.testing.assert_array_equal(values, self.complete[name][:rows])

    def test_a_complete_file_gives_no_warning(self):
        folder = self.cut_folder(self.text)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            self.assertEqual(len(load_run(folder).timeseries["step"]), len(self.complete["step"]))

    def test_a_row_with_missing_cells_before_the_end_is_an_error_naming_the_line(self):
        lines = self.text.split("\n")
        header = next(k for k, line in enumerate(lines) if not line.startswith("#"))
        lines[header + 2] = lines[header + 2].rsplit(",", 1)[0]
        folder = self.cut_folder("\n".join(lines))
        with self.assertRaisesRegex(ValueError, rf"timeseries.csv:{header + 3}: .* cells, but the header has"):
            load_run(folder).timeseries

    def test_status_of_a_folder_whose_run_is_gone(self):
        run = load_run(self.cut_folder(self.text))
        self.assertEqual(run.status, "incomplete")
        self.assertFalse(run.complete)
        with self.assertRaisesRegex(FileNotFoundError, r"summary.json: none, the run did not end \(status: incomplete\)"):
            run.summary


class StoppedRunTest(unittest.TestCase):
    def setUp(self):
        self.folder = Path(tempfile.mkdtemp(prefix="dem2d_stopped_"))
        self.addCleanup(shutil.rmtree, self.folder)

    def test_a_run_killed_with_sigkill(self):
        out = self.folder / "out"
        proc = start_run(out)
        status = load_run(out).status
        alive = proc.poll() is None
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        if alive:
            self.assertEqual(status, "running")
        run = load_run(out)
        self.assertEqual(run.status, "incomplete")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", PartialRowWarning)  # the kill may or may not cut a row
            ts = run.timeseries
        self.assertGreater(len(ts["step"]), 10)
        self.assertTrue(all(len(v) == len(ts["step"]) for v in ts.values()))
        self.assertTrue(numpy.all(numpy.diff(ts["step"]) > 0))
        self.assertAlmostEqual(run.dt, ts["time_s"][-1] / ts["step"][-1], delta=1e-9 * run.dt)
        self.assertEqual(run.snapshots, [])
        with self.assertRaises(FileNotFoundError):
            run.summary

    def test_a_run_stopped_by_sigterm(self):
        out = self.folder / "out"
        proc = start_run(out)
        proc.send_signal(signal.SIGTERM)
        self.assertEqual(proc.wait(), 128 + signal.SIGTERM)
        run = load_run(out)
        self.assertEqual(run.status, f"stopped by signal {int(signal.SIGTERM)}")
        self.assertFalse(run.complete)


if __name__ == "__main__":
    unittest.main()
