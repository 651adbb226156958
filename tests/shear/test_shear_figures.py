"""The shear report's figure data and tables (validation/shear/shear_figures.py) on a tiny synthetic
campaign: the stress in kPa and tau/sigma_n beside the forces (montage, cases.csv), the force-chain
pictures' lines from a contacts file, the break map's positions (validation/shear/break_map.py), and the
figures drawn by gnuplot from that data."""
import csv
import json
import math
import subprocess
import tempfile
import unittest
from pathlib import Path

from dem2d.scene import Scene
from validation.shear import break_map, shear_figures
from validation.shear.report_checks import Checks
from validation.shear.shear_metrics import load_runs

REPO = Path(__file__).resolve().parents[2]

WIDTH, THICKNESS = 0.004, 0.002  # m: not the shear scenes' 6 mm x 1 mm, so nothing hard-coded passes
AREA = WIDTH * THICKNESS
ROWS = 21


def shear_of(k):
    return 0.5 + 0.1 * k  # N


def normal_of(k, bc):
    return 10.0 if bc == "cs" else (0.2 if k < 3 else 4.0 + k)  # N: small at first in CV (no ratio there)


def write_state(folder, discs, name="state_final.csv", time_s=0.02, images=None):
    with open(folder / name, "w") as f:
        f.write(f"# dem2d disc state\n# time_s = {time_s!r}\n# periodic_width_m = {WIDTH!r}\n# wall top y_m = 0.003\n")
        f.write("id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image\n")
        for i, (x, y) in enumerate(discs):
            f.write(f"{i},{x},{y},0,0,0,0,0.0003,{0 if i < 2 else -1},0,{(images or {}).get(i, 0)}\n")


def write_run(root, name, bc, breakage_rate=None):
    folder = root / "runs" / name
    folder.mkdir(parents=True)
    grain, state = name.split("_")[:2]  # the test's own case names
    factors = {"role": "shear", "grain": grain, "state": state, "bc": bc, "damage": name.endswith("_damage"),
               "variant": "", "preparation": f"{grain}_{state}"}
    # the scene as the run read it (dem2d writes scene.toml into every run folder): the factors, the cross-section
    scene = Scene(["synthetic scene as read"])
    scene.table("case", **factors)
    scene.table("domain", periodic_width_m=WIDTH)
    scene.table("material", thickness_m=THICKNESS)
    scene.write(folder / "scene.toml")
    (folder / "summary.json").write_text(json.dumps({"scene": f"elsewhere/{name}.toml", "name": name, "discs": 3,
                                                     "time_s": 0.01, "cpu_s": 1.0, "wall_s": 1.0}))
    with open(folder / "timeseries.csv", "w") as f:
        f.write("step,time_s,floor_dx_m,floor_fx_N,floor_fy_N,top_fy_N,top_dy_m,sliding_work_per_area_J_m2,energy_residual_rel"
                + (",breakage_factor_paper_d50" if breakage_rate else "") + "\n")
        for k in range(ROWS):
            b = f",{1 + breakage_rate * max(0, k - 10)!r}" if breakage_rate else ""  # B = 1 up to row 10, then rising
            f.write(f"{k},{1e-3 * k},{1e-4 * k},{-shear_of(k)},{-normal_of(k, bc)},10.0,{1e-6 * k},{10.0 * k},1e-5{b}\n")
    with open(folder / "layers_final.csv", "w") as f:
        f.write("layer,y_low_m,y_high_m,discs,mean_dx_m,mean_rotation_rad\n")
        for k in range(2):
            f.write(f"{k},{0.0015 * k},{0.0015 * (k + 1)},{k + 1},{1e-4 * k},0.01\n")
    # disc 2 near the right edge: its bond with disc 0 crosses the periodic seam
    write_state(folder, [(0.0002, 0.001), (0.0008, 0.001), (0.0038, 0.0012)])
    with open(folder / "contacts_final.csv", "w") as f:
        f.write("# time_s = 0.01\n")
        f.write("kind,id_i,id_j,wall,feature,slot,x,y,nx,ny,overlap,fn,ft,sliding,xi,rest_length,vx,vy,omega,fx,fy,torque\n")
        f.write("disc,0,,,,,,,,,,,,,,,0,0,0,0,0,0\n")
        f.write("contact,0,1,,,,0.0005,0.001,1,0,1e-9,3.0,4.0,0,0,,,,,,,\n")          # |F| = 5 N
        f.write("near,1,2,,,,,,,,,,,,0,,,,,,,\n")
        f.write("bond,2,0,,,,0.0,0.0011,1,0,-1e-10,-0.6,0.8,,0,0.0006,,,,,,\n")       # |F| = 1 N
        f.write("wall,1,,floor,0,0,0.0008,0.0007,0,1,1e-9,0.2,,0,0,,,,,,,\n")         # |F| = 0.2 N
    return folder


def read_data(path):
    with open(path) as f:
        return [[float(v) for v in row] for row in csv.reader(line for line in f if not line.startswith("#"))]


class Campaign(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)
        for bc in ("cs", "cv"):
            write_run(self.root, f"C5A_dense_{bc}_damage", bc)
        self.runs = load_runs(self.root / "runs")
        self.out = self.root / "report" / "shear"
        self.out.mkdir(parents=True)

    def tearDown(self):
        self.tmp.cleanup()

    def test_montage_has_stress_and_ratio(self):
        figs = shear_figures.montage_data(self.runs, self.out)
        self.assertEqual(sorted((bc, d) for bc, d, _ in figs), [("cs", "damage"), ("cv", "damage")])
        for bc, _, folder in figs:
            self.assertAlmostEqual(float((folder / "kPa_per_N.txt").read_text()), 1e-3 / AREA, delta=1e-9)
            rows = read_data(folder / "C5A_dense.csv")
            self.assertEqual(len(rows), ROWS)
            for k, (x, s, third, tau, ratio) in enumerate(rows):
                self.assertAlmostEqual(s, shear_of(k))
                self.assertAlmostEqual(tau, shear_of(k) / AREA * 1e-3, delta=1e-9 * tau)
                n = normal_of(k, bc)
                if n < shear_figures.RATIO_FLOOR * max(normal_of(j, bc) for j in range(ROWS)):
                    self.assertTrue(math.isnan(ratio), f"{bc} row {k}: a ratio over a vanishing normal force")
                else:
                    self.assertAlmostEqual(ratio, shear_of(k) / n)

    def test_case_table_gives_kPa_and_ratio(self):
        shear_figures.write_case_table(self.runs, self.out, [])
        with open(self.out / "cases.csv") as f:
            rows = {r["case"]: r for r in csv.DictReader(f)}
        cs, cv = rows["C5A_dense_cs_damage"], rows["C5A_dense_cv_damage"]
        peak = shear_of(ROWS - 1)
        self.assertAlmostEqual(float(cs["peak_shear_kPa"]), peak / AREA * 1e-3, delta=1e-3)
        self.assertAlmostEqual(float(cs["ratio_at_peak_shear"]), peak / 10.0, places=3)
        self.assertAlmostEqual(float(cv["ratio_at_peak_shear"]), peak / normal_of(ROWS - 1, "cv"), places=3)
        self.assertAlmostEqual(float(cv["peak_normal_kPa"]), normal_of(ROWS - 1, "cv") / AREA * 1e-3, delta=1e-2)
        steady = [k for k in range(ROWS) if 1e-4 * k >= (1e-4 * (ROWS - 1)) / 3]
        self.assertAlmostEqual(float(cs["steady_ratio"]), sum(shear_of(k) for k in steady) / len(steady) / 10.0, places=3)

    def test_force_chain_lines(self):
        folder = shear_figures.force_chain_pictures(self.runs, self.out)
        self.assertIsNotNone(folder)
        self.assertAlmostEqual(float((folder / "largest_force_N.txt").read_text()), 5.0)
        for bc in ("cs", "cv"):
            self.assertEqual(len(read_data(folder / f"{bc}_discs.csv")), 3)
            (contact,), (bond,), (wall,) = (read_data(folder / f"{bc}_{k}s.csv") for k in ("contact", "bond", "wall"))
            for got, want in zip(contact, [0.0002, 0.001, 0.0006, 0.0, 5.0, 4]):  # centre 0 to centre 1, the largest class
                self.assertAlmostEqual(got, want)
            x0, y0, dx, dy, force, cls = bond                                       # disc 2 to disc 0's image across the seam
            self.assertEqual((x0, y0), (0.0038, 0.0012))
            self.assertAlmostEqual(dx, 0.0004)
            self.assertAlmostEqual(dy, -0.0002)
            self.assertEqual((force, cls), (1.0, 2))                                # 1 N of 5: up to 0.25 of the largest
            self.assertEqual(wall[:2], [0.0008, 0.001])                             # centre 1 to the contact point
            self.assertAlmostEqual(wall[3], -0.0003)
            self.assertEqual(wall[5], 1)

    def test_figures_are_drawn(self):
        figs = shear_figures.montage_data(self.runs, self.out)
        chains = shear_figures.force_chain_pictures(self.runs, self.out)
        for script, data in [("shear_montage.gp", figs[0][2]), ("shear_montage.gp", figs[1][2]), ("shear_force_chains.gp", chains)]:
            png = self.root / f"{script}_{data.name}.png"
            proc = subprocess.run(["gnuplot", "-e", f"datadir='{data}'; outfile='{png}'", str(REPO / "reports/figures/preamble.gp"),
                                   str(REPO / "reports/figures" / script)], capture_output=True, text=True, timeout=120)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertGreater(png.stat().st_size, 1000)

    def test_break_map_places_each_break_between_the_states_that_bracket_it(self):
        # the preparation (the run's start, t = 0), a state at t = 0.01 s and the final one at t = 0.02 s; disc 2 moves
        # right across the periodic seam (x_image 1 in the last state); breaks at t = 0.005 and 0.015 s
        prep = self.root / "runs" / "C5A_dense"
        prep.mkdir()
        write_state(prep, [(0.0002, 0.001), (0.0008, 0.001), (0.0030, 0.0010)], time_s=0.5)  # its own clock: not the run's
        folder = self.root / "runs" / "C5A_dense_cs_damage"
        write_state(folder, [(0.0002, 0.001), (0.0008, 0.001), (0.0036, 0.0014)], name="state_t0.01.csv", time_s=0.01)
        write_state(folder, [(0.0002, 0.001), (0.0008, 0.001), (0.0006, 0.0018)], time_s=0.02, images={2: 1})
        with open(folder / "breakage_events.csv", "w") as f:
            f.write("# dem2d breakage events\nstep,time_s,disc_id,cluster,cluster_type,criterion,sliding_work_J,threshold_J,"
                    "max_bond_tension_N,max_bond_shear_N\n5,0.005,2,0,C5A,sliding_work,1,1,0,0\n15,0.015,2,0,C5A,sliding_work,1,1,0,0\n")
        figs = break_map.break_map_data(load_runs(self.root / "runs"), self.out)
        self.assertEqual([(bc, counts) for bc, _, counts in figs], [("cs", {"C5A": 2}), ("cv", {"C5A": 0})])
        folder_cs = figs[0][1]
        (x1, y1, dx1, t1), (x2, y2, dx2, t2) = read_data(folder_cs / "C5A_breaks.csv")
        self.assertAlmostEqual(x1, 0.0033)                  # halfway from 3.0 mm to 3.6 mm
        self.assertAlmostEqual(y1, 0.0012)
        self.assertAlmostEqual(x2, 0.0001)                  # halfway from 3.6 mm to 4.6 mm (0.6 mm + one width): 4.1 mm, wrapped
        self.assertAlmostEqual(y2, 0.0016)
        self.assertAlmostEqual(dx1, 1e-4 * 5)               # floor_dx_m at t = 0.005 s (1e-4 m per ms)
        self.assertAlmostEqual(dx2, 1e-4 * 15)
        self.assertEqual((t1, t2), (0.005, 0.015))
        self.assertEqual((folder_cs / "state_times.txt").read_text().split(), ["0.01"])
        self.assertEqual(len(read_data(folder_cs / "C5A_discs.csv")), 3)
        for _, data, _ in figs:                             # drawn, also with no break at all (cv)
            png = self.root / f"break_map_{data.name}.png"
            proc = subprocess.run(["gnuplot", "-e", f"datadir='{data}'; outfile='{png}'", str(REPO / "reports/figures/preamble.gp"),
                                   str(REPO / "reports/figures/shear_break_map.gp")], capture_output=True, text=True, timeout=120)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertGreater(png.stat().st_size, 1000)

    def test_breakage_figures_with_B_minus_1_and_the_w0_axis_from_the_first_break(self):
        # B - 1 spans 1e-4 .. 1e-1: the panels below B show it on a log axis; the W0 sweep's work axis starts at
        # half the work of the first break (row 11: 110 J/m^2), not at the first positive work
        root = self.root / "sweep"
        for bc in ("cs", "cv"):
            for w0, rate in (("1e6", 1e-2), ("1e7", 1e-4)):
                write_run(root, f"C5A_dense_{bc}_damage_W0_{w0}", bc, breakage_rate=rate)
            write_run(root, f"C3_loose_{bc}_damage", bc, breakage_rate=1e-3)
        report = root / "report"
        ck = Checks("shear", "test")
        shear_figures.w0_sweep(ck, root / "runs", report / "shear", report)
        self.assertEqual([c["verdict"] for c in ck.checks], ["pass", "pass"])  # a larger W0 breaks less
        (fig,) = ck.figures
        w0 = report / fig["data"]
        (w_first, b_first), *_ = read_data(w0 / "C5A_dense_cs_damage_W0_1e6.csv")
        self.assertEqual((w_first, b_first), (10.0, 1.0))                       # positive work only (a log axis)
        breakage = shear_figures.breakage_data(load_runs(root / "runs"), report / "shear")
        self.assertEqual((breakage / "series.txt").read_text().split(), ["C3_loose_cs_damage", "C3_loose_cv_damage"])
        for script, data in (("w0_sweep.gp", w0), ("breakage_vs_work.gp", breakage)):
            png = root / f"{script}.png"
            proc = subprocess.run(["gnuplot", "-e", f"datadir='{data}'; outfile='{png}'",
                                   str(REPO / "reports/figures/preamble.gp"), str(REPO / "reports/figures" / script)],
                                  capture_output=True, text=True, timeout=120)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertGreater(png.stat().st_size, 1000)
        # the ranges the W0 sweep chose (its variables, printed after the script)
        ranges = subprocess.run(["gnuplot", "-e", f"datadir='{w0}'; outfile='{root / 'x.png'}'", str(REPO / "reports/figures/preamble.gp"),
                                 str(REPO / "reports/figures/w0_sweep.gp"), "-e", "print wlow, rows, bpos"],
                                capture_output=True, text=True, timeout=120)
        wlow, rows, bpos = (float(v) for v in ranges.stderr.split()[-3:])
        self.assertAlmostEqual(wlow, 110.0 / 1e3 / 2)   # kJ/m^2: half the work of the first break
        self.assertEqual(rows, 2)                       # B - 1 drawn
        self.assertAlmostEqual(bpos, 1e-4)

    def test_a_run_folder_without_its_scene_is_named(self):
        # the cross-section comes from the run folder alone: a folder without scene.toml is refused, named
        from validation.shear.shear_metrics import Run, cross_section
        (self.root / "runs" / "C5A_dense_cs_damage" / "scene.toml").unlink()
        run = Run(self.root / "runs" / "C5A_dense_cs_damage")
        self.assertIsNone(run.factors)
        with self.assertRaisesRegex(FileNotFoundError, "C5A_dense_cs_damage: no scene.toml"):
            cross_section(run)


if __name__ == "__main__":
    unittest.main()
