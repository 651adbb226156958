"""The VTK frames and run.pvd of a real run (reader_scene.toml), opened with VTK itself (Debian's
python3-vtk9): vtkXMLDataParser for the collection, vtkXMLPolyDataReader for every frame. Checks the
counts (discs, contacts against the time series, bonds, wall and cell lines), the times (run.pvd's
timestep = step x dt = each frame's TimeValue), the arrays (names, sizes, forces consistent), the
final state as the last frame (its discs and forces are the state and contacts files' numbers, bit
for bit), the binary encoding (appended, zlib) and the ASCII option giving the same numbers.
"""

import math
import re
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkIOXMLParser import vtkXMLDataParser

import run_fixture
from dem2d import load_run, read_rows


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def cell_array(poly, name):
    array = poly.GetCellData().GetArray(name)
    if array is None:
        raise AssertionError(f"no cell array {name}")
    return vtk_to_numpy(array) if array.GetNumberOfTuples() else numpy.array([])


def lines(poly):
    """[(point indices of each line)] of a polydata's line cells."""
    out = []
    ids = poly.GetLines()
    ids.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList
    cell = vtkIdList()
    while ids.GetNextCell(cell):
        out.append([cell.GetId(k) for k in range(cell.GetNumberOfIds())])
    return out


class VtkTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = run_fixture.run_folder()
        cls.dem = load_run(cls.folder)
        parser = vtkXMLDataParser()
        parser.SetFileName(str(cls.folder / "run.pvd"))
        if not parser.Parse():
            raise AssertionError("VTK cannot parse run.pvd")
        root = parser.GetRootElement()
        cls.root_type = root.GetAttribute("type")
        collection = root.GetNestedElement(0)
        cls.datasets = [collection.GetNestedElement(k) for k in range(collection.GetNumberOfNestedElements())]
        cls.entries = [(float(d.GetAttribute("timestep")), int(d.GetAttribute("part")), d.GetAttribute("file"))
                       for d in cls.datasets]

    def test_the_collection_lists_three_parts_per_frame_at_step_times_dt(self):
        self.assertEqual(self.root_type, "Collection")
        dt = self.dem.summary["dt_s"]
        steps = sorted({int(re.search(r"_(\d{9})\.vtp$", f).group(1)) for _, _, f in self.entries})
        done = self.dem.summary["steps_done"]
        self.assertNotEqual(done % 12000, 0)  # so that the final frame is one of its own
        self.assertEqual(steps, list(range(12000, done + 1, 12000)) + [done])  # vtk_interval_steps, then the final state
        self.assertEqual(len(self.entries), 3 * len(steps))
        for time, part, name in self.entries:
            step = int(name[-13:-4])
            self.assertEqual(name, f"vtk/{['discs', 'forces', 'walls'][part]}_{step:09d}.vtp")
            self.assertAlmostEqual(time, step * dt, delta=1e-15 * time)
            self.assertTrue((self.folder / name).exists(), name)
        self.assertIn("run.pvd", [f["path"] for f in self.dem.summary["files"]])

    def test_every_frame_carries_its_time(self):
        for time, _, name in self.entries:
            poly = read_vtp(self.folder / name)
            self.assertEqual(poly.GetFieldData().GetArray("TimeValue").GetValue(0), time, name)

    def test_disc_frames(self):
        for _, part, name in self.entries:
            if part != 0:
                continue
            poly = read_vtp(self.folder / name)
            n = self.dem.summary["discs"]
            self.assertEqual(poly.GetNumberOfPoints(), n)
            self.assertEqual(poly.GetNumberOfVerts(), n)
            data = poly.GetPointData()
            for array in ("id", "radius", "theta", "velocity", "omega", "force", "torque", "cluster", "sliding_work"):
                self.assertEqual(data.GetArray(array).GetNumberOfTuples(), n, array)
            self.assertEqual(sorted(vtk_to_numpy(data.GetArray("id")).astype(int)), list(range(n)))
            self.assertTrue(numpy.all(vtk_to_numpy(data.GetArray("radius")) > 0))

    def test_force_chains_match_the_contacts_and_the_discs(self):
        series = self.dem.timeseries
        dt = self.dem.summary["dt_s"]
        bonds_seen = []
        for time, part, name in self.entries:
            if part != 1:
                continue
            step = int(name[-13:-4])
            forces = read_vtp(self.folder / name)
            discs = read_vtp(self.folder / name.replace("forces", "discs"))
            kind = cell_array(forces, "kind")
            fn, ft, force = cell_array(forces, "fn"), cell_array(forces, "ft"), cell_array(forces, "force")
            self.assertEqual(forces.GetNumberOfLines(), len(kind))
            for a in (fn, ft, force, cell_array(forces, "id_i"), cell_array(forces, "id_j"), cell_array(forces, "wall"),
                      cell_array(forces, "normal"), cell_array(forces, "point"), cell_array(forces, "overlap"), cell_array(forces, "sliding")):
                self.assertEqual(len(a), len(kind))
            type(self).wall_ft = numpy.concatenate([getattr(self, "wall_ft", numpy.array([])), ft[kind == 2]])
            # the time series counts touching disc-disc pairs and disc-wall features: the same lines
            row = int(numpy.flatnonzero(series["step"] == step)[0])
            self.assertEqual(int(numpy.sum(kind != 1)), int(series["contacts"][row]), name)
            type(self).contact_lines = getattr(self, "contact_lines", 0) + int(numpy.sum(kind == 0))
            self.assertTrue(numpy.all(fn[kind != 1] >= 0))  # no tension in a contact (the dashpot never pulls)
            numpy.testing.assert_allclose(force, numpy.hypot(fn, ft), rtol=1e-15)
            # every line starts at its first disc's centre and is no longer than the two radii
            ids = vtk_to_numpy(discs.GetPointData().GetArray("id")).astype(int)
            radius = vtk_to_numpy(discs.GetPointData().GetArray("radius"))
            centre = {int(i): (discs.GetPoint(k)[:2], radius[k]) for k, i in enumerate(ids)}
            id_i, id_j = cell_array(forces, "id_i").astype(int), cell_array(forces, "id_j").astype(int)
            for c, pts in enumerate(lines(forces)):
                a, b = forces.GetPoint(pts[0])[:2], forces.GetPoint(pts[1])[:2]
                (cx, cy), ri = centre[id_i[c]]
                self.assertAlmostEqual(a[0], cx, delta=1e-9 * 2e-3)
                self.assertAlmostEqual(a[1], cy, delta=1e-9 * 2e-3)
                reach = ri + (centre[id_j[c]][1] if id_j[c] >= 0 else 0.0)
                self.assertLessEqual(math.dist(a, b), reach * (1 + 1e-6) if kind[c] != 1 else reach * 1.01)
            bonds_seen.append(int(numpy.sum(kind == 1)))
            self.assertAlmostEqual(forces.GetFieldData().GetArray("TimeValue").GetValue(0), step * dt, delta=1e-15)
        # clusters break during the run: bonds only disappear
        self.assertEqual(bonds_seen, sorted(bonds_seen, reverse=True))
        self.assertGreater(bonds_seen[0], bonds_seen[-1])
        self.assertGreater(self.contact_lines, 0, "no frame with a contact: the test would check nothing")
        # the sawtooth's wall contacts carry their tangential force, signed along t = (-ny, nx)
        self.assertGreater(len(self.wall_ft), 0)
        self.assertTrue(numpy.any(self.wall_ft > 0) and numpy.any(self.wall_ft < 0), self.wall_ft)

    def test_the_last_frame_is_the_final_state_and_its_contacts_bit_for_bit(self):
        last = self.dem.frames[-1]
        self.assertEqual(last.step, self.dem.summary["steps_done"])
        discs, state = last.discs, self.dem.final_state
        numpy.testing.assert_array_equal(discs["id"], state["id"])
        for vtk_name, column in (("theta", "theta"), ("radius", "radius"), ("omega", "omega"), ("sliding_work", "sliding_work"),
                                 ("cluster", "cluster")):
            numpy.testing.assert_array_equal(discs[vtk_name], state[column], vtk_name)
        numpy.testing.assert_array_equal(discs["points"][:, 0], state["x"])
        numpy.testing.assert_array_equal(discs["velocity"][:, 1], state["vy"])
        self.assertTrue(numpy.any(discs["theta"] != 0))
        # force and torque: those the step applied, as the contacts file's "disc" rows give them
        disc_rows = [r for r in read_rows(self.folder / "contacts_final.csv") if r["kind"] == "disc"]
        if disc_rows:  # the layout before the continuation's rows moved to a file of their own
            by_id = {int(r["id_i"]): r for r in disc_rows}
            numpy.testing.assert_array_equal(discs["force"][:, 0], [by_id[i]["fx"] for i in discs["id"]])
            numpy.testing.assert_array_equal(discs["torque"], [by_id[i]["torque"] for i in discs["id"]])
        # the force chains: the contacts file's rows, with its fn (spring and dashpot) and signed ft
        forces, contacts = last.forces, self.dem.contacts_at(self.dem.summary["time_s"])
        self.assertEqual(len(forces["kind"]), len(contacts))
        code = {"contact": 0, "bond": 1, "wall": 2}
        numpy.testing.assert_array_equal(forces["kind"], [code[k] for k in contacts["kind"]])
        for name in ("id_i", "fn", "ft", "overlap"):
            numpy.testing.assert_array_equal(forces[name], contacts[name], name)
        numpy.testing.assert_array_equal(forces["normal"][:, 0], contacts["nx"])
        numpy.testing.assert_array_equal(forces["point"][:, 1], contacts["y"])
        numpy.testing.assert_array_equal(forces["id_j"], contacts["id_j"])  # -1 for a wall contact in both

    def test_frames_are_binary_and_zlib_compressed_by_default(self):
        head = (self.folder / self.entries[0][2]).read_bytes()[:1000].decode("latin-1")
        version = subprocess.run([run_fixture.dem2d(), "--version"], capture_output=True, text=True, check=True).stdout
        zlib = "VTK frame compression zlib " in version  # dem2d built with zlib (scripts/install_deps.sh installs it)
        self.assertIn("VTK frame compression ", version)
        self.assertEqual('compressor="vtkZLibDataCompressor"' in head, zlib, version)
        self.assertIn('format="appended"', head)
        self.assertIn('<AppendedData encoding="raw">', (self.folder / self.entries[0][2]).read_bytes().decode("latin-1"))

    def test_the_ascii_option_writes_the_same_numbers(self):
        folder = Path(tempfile.mkdtemp(prefix="dem2d_vtk_ascii_"))
        try:
            scene = (run_fixture.HERE / "reader_scene.toml").read_text().replace("[output]\n", '[output]\nvtk_format = "ascii"\n')
            (folder / "scene.toml").write_text(scene)
            subprocess.run([run_fixture.dem2d(), "run", str(folder / "scene.toml"), "--out", str(folder / "out"), "--quiet"], check=True)
            ascii_run = load_run(folder / "out")
            self.assertEqual(len(ascii_run.frames), len(self.dem.frames))
            text = ascii_run.frames[-1].files["forces"].read_text()
            self.assertIn('format="ascii"', text)
            self.assertNotIn("AppendedData", text)
            for mine, theirs in zip(ascii_run.frames, self.dem.frames):
                for part in ("discs", "forces", "walls"):
                    a, b = getattr(mine, part), getattr(theirs, part)
                    self.assertEqual(sorted(a), sorted(b))
                    for name in a:
                        numpy.testing.assert_array_equal(a[name], b[name], f"{part} {name} at step {mine.step}")
            (folder / "bad.toml").write_text(scene.replace('vtk_format = "ascii"', 'vtk_format = "xml"'))
            refused = subprocess.run([run_fixture.dem2d(), "check", str(folder / "bad.toml")], capture_output=True, text=True)
            self.assertEqual(refused.returncode, 2)
            self.assertIn("output.vtk_format", refused.stderr)
        finally:
            shutil.rmtree(folder)

    def test_walls_and_the_periodic_cell(self):
        width = float(self.dem.final_state.meta["periodic_width_m"])
        for _, part, name in self.entries:
            if part != 2:
                continue
            poly = read_vtp(self.folder / name)
            kind = cell_array(poly, "kind")
            self.assertEqual(sorted(kind.tolist()), [0, 1, 1])  # the floor, the cell's two sides
            cells = lines(poly)
            floor = [poly.GetPoint(k)[:2] for k in cells[kind.tolist().index(0)]]
            self.assertEqual(len(floor), 2 * 4 + 1)  # 4 teeth: valleys and tips
            self.assertAlmostEqual(floor[0][0], 0.0)
            self.assertAlmostEqual(floor[-1][0], width)
            self.assertAlmostEqual(max(p[1] for p in floor), 0.5 * 4.0e-4 * math.tan(math.radians(45)))
            sides = sorted(poly.GetPoint(cells[c][0])[0] for c in range(len(cells)) if kind[c] == 1)
            self.assertAlmostEqual(sides[0], 0.0)
            self.assertAlmostEqual(sides[1], width)


if __name__ == "__main__":
    unittest.main()
