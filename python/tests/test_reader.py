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
        self.assertEqual(ts["step"].dtype, numpy.int64)
        self.assertEqual(ts["step"].tolist(), [int(r[0]) for r in raw[1:]])
        self.assertTrue(numpy.all(numpy.diff(ts["time_s"]) > 0))

    def test_summary_status_and_provenance(self):
        self.assertEqual(self.dem.summary, json.loads((self.folder / "summary.json").read_text()))
        self.assertEqual(self.dem.status, "completed")
        self.assertTrue(self.dem.complete)
        self.assertEqual(self.dem.summary["discs"], len(self.dem.final_state))
        self.assertEqual(self.dem.provenance, json.loads((self.folder / "run.json").read_text()))
        self.assertEqual(self.dem.provenance["status"], "completed")
        self.assertEqual(self.dem.dt, self.dem.summary["dt_s"])

    def test_state_columns_are_typed(self):
        state = self.dem.final_state
        for name in ("id", "cluster", "x_image"):
            self.assertEqual(state[name].dtype, numpy.int64, name)
        for name in ("x", "y", "theta", "radius", "sliding_work"):
            self.assertEqual(state[name].dtype, numpy.float64, name)
        raw = raw_rows(self.folder / "state_final.csv")
        self.assertEqual(state["id"].tolist(), [int(r[0]) for r in raw[1:]])
        self.assertEqual(state["x"].tolist(), [float(r[1]) for r in raw[1:]])

    def test_states_by_time_include_the_final_state(self):
        times = sorted(self.dem.states)
        self.assertEqual(len(times), 3)
        self.assertAlmostEqual(times[0], 4.0e-4, delta=self.dem.dt)
        self.assertAlmostEqual(times[1], 8.0e-4, delta=self.dem.dt)
        self.assertEqual(times[2], self.dem.summary["time_s"])
        for t, state in self.dem.states.items():
            self.assertEqual(float(state.meta["time_s"]), t)
            self.assertEqual(len(state), self.dem.summary["discs"])
            self.assertTrue(numpy.all(state["radius"] > 0))
        self.assertEqual(self.dem.states[times[2]]["x"].tolist(), self.dem.final_state["x"].tolist())

    def test_state_at_looks_up_by_time_within_a_tolerance(self):
        dt = self.dem.dt
        written = self.folder / "state_t4.000000e-04.csv"
        actual = float(self.dem.snapshot_at(4.0e-4).state.meta["time_s"])  # the step at or just after the requested time
        self.assertLess(abs(actual - 4.0e-4), dt)
        for t in (4.0e-4, actual + 0.9 * dt, actual - 0.9 * dt):
            self.assertEqual(self.dem.state_at(t).path, written, t)
        self.assertEqual(self.dem.snapshot_at(4.0e-4).suffix, "t4.000000e-04")
        self.assertEqual(self.dem.state_at(self.dem.summary["time_s"]).path, self.folder / "state_final.csv")
        self.assertEqual(self.dem.state_at(self.dem.summary["time_s"] + 0.5 * dt).path, self.folder / "state_final.csv")
        with self.assertRaisesRegex(KeyError, r"no state within .* \(written at"):
            self.dem.state_at(actual + 1.1 * dt)
        self.assertEqual(self.dem.state_at(actual + 3 * dt, tolerance=4 * dt).path, written)
        with self.assertRaisesRegex(KeyError, "no state within"):
            self.dem.state_at(6.0e-4)

    def test_layers_by_time(self):
        self.assertEqual(len(self.dem.layers), 3)
        final = self.dem.layers_at(self.dem.summary["time_s"])
        self.assertEqual(len(final), 3)
        self.assertEqual(final["layer"].tolist(), [0, 1, 2])
        self.assertEqual(int(final["discs"].sum()), self.dem.summary["discs"])
        self.assertIs(final, self.dem.layers[max(self.dem.layers)])

    def test_breakage_events_match_the_breaks_column(self):
        events = self.dem.breakage_events
        self.assertIsNotNone(events)
        self.assertGreater(len(events), 0)
        self.assertEqual(len(events), int(self.dem.timeseries["breaks"][-1]))
        self.assertEqual(len(events), len(raw_rows(self.folder / "breakage_events.csv")) - 1)
        self.assertIn(events["criterion"][0], ("sliding_work", "overstress", "declustering"))  # a text column
        self.assertEqual(events["disc_id"].dtype, numpy.int64)
        self.assertTrue(numpy.all(events["sliding_work_J"] >= 0))

    def test_contacts_are_the_contact_wall_and_bond_rows_with_nan_for_empty_cells(self):
        self.assertEqual(sorted(self.dem.contacts), sorted(self.dem.states))
        final_time = self.dem.summary["time_s"]
        contacts = self.dem.contacts_at(final_time)
        raw = raw_rows(self.folder / "contacts_final.csv")
        kind_col = raw[0].index("kind")
        expected = [r for r in raw[1:] if r[kind_col] in ("contact", "wall", "bond")]
        self.assertEqual(len(contacts), len(expected))
        self.assertEqual(set(contacts["kind"]), {"contact", "wall", "bond"})
        # the contact and wall rows are the contacts the time series counts at the last row
        touching = int(numpy.sum(contacts["kind"] != "bond"))
        self.assertEqual(touching, int(self.dem.timeseries["contacts"][-1]))
        for name in ("id_i", "id_j", "feature", "slot"):
            self.assertEqual(contacts[name].dtype, numpy.int64, name)
        walls = contacts.select(contacts["kind"] == "wall")
        self.assertGreater(len(walls), 0)
        self.assertTrue(numpy.all(walls["id_j"] == -1))  # empty cell: -1
        self.assertEqual(set(walls["wall"]), {"floor"})
        pairs = contacts.select(contacts["kind"] == "contact")
        self.assertEqual(pairs["fn"].dtype, numpy.float64)
        self.assertTrue(numpy.all(numpy.isnan(pairs["rest_length"])))  # empty cell: NaN
        self.assertTrue(numpy.all(pairs["fn"] >= 0))
        bonds = contacts.select(contacts["kind"] == "bond")
        self.assertTrue(numpy.all(bonds["rest_length"] > 0))
        row = expected[[r[kind_col] for r in expected].index("contact")]
        self.assertEqual(pairs["fn"][0], float(row[raw[0].index("fn")]))
        self.assertEqual(pairs["id_j"][0], int(row[raw[0].index("id_j")]))

    def test_contacts_files_are_read_by_column_name_whatever_the_columns(self):
        folder = Path(tempfile.mkdtemp(prefix="dem2d_contacts_"))
        try:
            shutil.copy(self.folder / "summary.json", folder)
            (folder / "state_t1.000000e-04.csv").write_text("# step = 1\n# time_s = 0.0001\nid,x\n0,1\n")
            (folder / "state_final.csv").write_text("# integrity = 3 rows\n# step = 3\n# time_s = 0.0003\nid,x\n0,2\n")
            (folder / "contacts_t1.000000e-04.csv").write_text(
                "# a contacts file\nid_i,id_j,kind,fn_N,ft_N,sliding\n0,1,disc,0.5,0.1,0\n2,,wall,1.5,-0.2,1\n1,0,contact,,3e-3,0\n")
            (folder / "contacts_final.csv").write_text("# time_s = 0.0003\nid_i,id_j,kind,fn_N,new_column\n0,1,bond,-0.25,7\n")
            run = load_run(folder)
            self.assertEqual(sorted(run.contacts), [1.0e-4, 3.0e-4])
            first = run.contacts_at(1.0e-4, tolerance=1e-9)
            self.assertEqual(first["kind"].tolist(), ["wall", "contact"])  # a "disc" row is not a contact
            self.assertEqual(first["id_j"].tolist(), [-1, 0])
            numpy.testing.assert_equal(first["fn_N"], [1.5, numpy.nan])
            self.assertEqual(run.contacts_at(3.0e-4)["new_column"].tolist(), [7.0])
            with self.assertRaisesRegex(KeyError, "no column 'fx'"):
                first["fx"]
        finally:
            shutil.rmtree(folder)

    def test_clusters_beside_every_state(self):
        self.assertEqual(sorted(self.dem.clusters), sorted(self.dem.states))
        final_time = self.dem.summary["time_s"]
        clusters = self.dem.clusters_at(final_time)
        state = self.dem.state_at(final_time)
        self.assertEqual(len(clusters["cluster"]), 4)
        self.assertEqual([c["index"] for c in clusters["cluster"]], [0, 1, 2, 3])
        for c in clusters["cluster"]:
            if c["alive"]:
                members = numpy.array(c["members"])
                self.assertTrue(numpy.all(state["cluster"][members] == c["index"]))  # ids are the row order
        bonds_in_file = len(clusters.get("bond", []))
        contacts = self.dem.contacts_at(final_time)
        self.assertEqual(bonds_in_file, int(numpy.sum(contacts["kind"] == "bond")))

    def test_scene_toml_is_read_when_the_run_wrote_one(self):
        folder = Path(tempfile.mkdtemp(prefix="dem2d_scene_"))
        try:
            self.assertIsNone(load_run(folder).scene)  # an older run folder
            (folder / "scene.toml").write_text('[scene]\nname = "x"\n[case]\ngrain = "C3"\nW0_J_m3 = 1e7\ndamage = true\n')
            scene = load_run(folder).scene
            self.assertEqual(scene["case"], {"grain": "C3", "W0_J_m3": 1e7, "damage": True})
            self.assertEqual(scene["scene"]["name"], "x")
        finally:
            shutil.rmtree(folder)
        if (self.folder / "scene.toml").exists():  # a solver that writes it (the lead's scene.toml)
            self.assertEqual(self.dem.scene["output"]["layers"], 3)

    def test_a_missing_folder_is_refused_by_name(self):
        with self.assertRaisesRegex(FileNotFoundError, "no_such_run"):
            load_run(self.folder.parent / "no_such_run")

    def test_standard_library_rows_are_floats(self):
        rows = read_rows(self.folder / "state_final.csv")
        self.assertEqual(len(rows), self.dem.summary["discs"])
        self.assertTrue(all(isinstance(v, float) for r in rows for v in r.values()))


if __name__ == "__main__":
    unittest.main()
