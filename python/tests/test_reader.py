"""python/dem2d: load_run against the files of a real run (reader_scene.toml) and their raw text."""

import csv
import json
import shutil
import tempfile
import unittest
from pathlib import Path

import numpy

import run_fixture
from dem2d import load_run, read_rows


def raw_rows(path):
    with open(path) as f:
        return list(csv.reader(line for line in f if not line.startswith("#")))


class ReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = run_fixture.run_folder()
        cls.dem = load_run(cls.folder)

    def test_timeseries_is_every_column_as_a_numpy_array(self):
        raw = raw_rows(self.folder / "timeseries.csv")
        ts = self.dem.timeseries
        self.assertEqual(list(ts), raw[0])
        for name in ("step", "time_s", "kinetic_J", "floor_fy_N", "breaks"):
            self.assertIsInstance(ts[name], numpy.ndarray)
            self.assertEqual(len(ts[name]), len(raw) - 1)
        col = raw[0].index("kinetic_J")
        self.assertEqual(ts["kinetic_J"].tolist(), [float(r[col]) for r in raw[1:]])
        self.assertTrue(numpy.all(numpy.diff(ts["time_s"]) > 0))

    def test_summary_is_summary_json(self):
        self.assertEqual(self.dem.summary, json.loads((self.folder / "summary.json").read_text()))
        self.assertEqual(self.dem.summary["status"], "completed")
        self.assertEqual(self.dem.summary["discs"], len(self.dem.final_state))

    def test_states_by_time_include_the_final_state(self):
        times = sorted(self.dem.states)
        self.assertEqual(len(times), 3)
        self.assertAlmostEqual(times[0], 4.0e-4)
        self.assertAlmostEqual(times[1], 8.0e-4)
        self.assertAlmostEqual(times[2], self.dem.summary["time_s"], places=15)
        for t, state in self.dem.states.items():
            self.assertAlmostEqual(float(state.meta["time_s"]), t, delta=self.dem.summary["dt_s"])
            self.assertEqual(len(state), self.dem.summary["discs"])
            self.assertTrue(numpy.all(state["radius"] > 0))
        self.assertIs(self.dem.states[times[2]], self.dem.states[max(self.dem.states)])
        self.assertEqual(self.dem.states[times[2]]["x"].tolist(), self.dem.final_state["x"].tolist())

    def test_layers_by_time(self):
        self.assertEqual(len(self.dem.layers), 3)
        final = self.dem.layers[max(self.dem.layers)]
        self.assertEqual(len(final), 3)
        self.assertEqual(int(final["discs"].sum()), self.dem.summary["discs"])

    def test_breakage_events_match_the_breaks_column(self):
        events = self.dem.breakage_events
        self.assertIsNotNone(events)
        self.assertGreater(len(events), 0)
        self.assertEqual(len(events), int(self.dem.timeseries["breaks"][-1]))
        self.assertEqual(len(events), len(raw_rows(self.folder / "breakage_events.csv")) - 1)
        self.assertIn(events["criterion"][0], ("sliding_work", "overstress", "declustering"))  # a text column
        self.assertTrue(numpy.all(events["sliding_work_J"] >= 0))

    def test_a_contacts_file_beside_every_state(self):
        # the run writes contacts_<suffix>.csv beside each state_<suffix>.csv (docs/scene_reference.md)
        self.assertEqual(sorted(self.dem.contacts), sorted(self.dem.states))
        final = self.dem.contacts[max(self.dem.contacts)]
        kinds = set(final["kind"])
        self.assertTrue(kinds <= {"disc", "contact", "wall", "bond", "near"}, kinds)
        self.assertIn("bond", kinds)

    def test_contacts_files_are_read_by_column_name_whatever_the_columns(self):
        folder = Path(tempfile.mkdtemp(prefix="dem2d_contacts_"))
        try:
            shutil.copy(self.folder / "summary.json", folder)
            (folder / "contacts_t1.000000e-04.csv").write_text(
                "# a contacts file\nid_i,id_j,kind,fn_N,ft_N,sliding\n0,1,disc,0.5,0.1,0\n2,-1,wall,1.5,-0.2,1\n")
            (folder / "contacts_final.csv").write_text("# time_s = 0.0003\nid_i,id_j,kind,fn_N,new_column\n0,1,bond,-0.25,7\n")
            run = load_run(folder)
            self.assertEqual(sorted(run.contacts), [1.0e-4, 3.0e-4])
            first = run.contacts[1.0e-4]
            self.assertEqual(first["kind"], ["disc", "wall"])
            self.assertEqual(first["fn_N"].tolist(), [0.5, 1.5])
            self.assertEqual(run.contacts[3.0e-4]["new_column"].tolist(), [7.0])
            with self.assertRaisesRegex(KeyError, "no column 'fx'"):
                first["fx"]
        finally:
            shutil.rmtree(folder)

    def test_a_missing_folder_is_refused_by_name(self):
        with self.assertRaisesRegex(FileNotFoundError, "no_such_run"):
            load_run(self.folder.parent / "no_such_run")

    def test_standard_library_rows_are_floats(self):
        rows = read_rows(self.folder / "state_final.csv")
        self.assertEqual(len(rows), self.dem.summary["discs"])
        self.assertTrue(all(isinstance(v, float) for r in rows for v in r.values()))


if __name__ == "__main__":
    unittest.main()
