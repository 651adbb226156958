"""python/dem2d/micromechanics: the accessors of the micromechanical columns and of dem2d cg's fields,
against a real run of examples/shear_cell (5 layers, two written states) and the raw files."""

import csv
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy

from dem2d import load_run
from dem2d.micromechanics import cg_fields, cg_profile, invariants, layer_count, layer_series, layer_stress, sample_stress

REPO = Path(__file__).resolve().parents[2]


def raw_columns(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {name: [r[k] for r in rows[1:]] for k, name in enumerate(rows[0])}


class MicromechanicsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        binary = os.environ.get("DEM2D")
        if not binary:
            raise RuntimeError("set DEM2D to the dem2d binary (CTest does)")
        cls.tmp = Path(tempfile.mkdtemp(prefix="dem2d_micro_"))
        shutil.copy(REPO / "examples" / "shear_cell" / "scene.toml", cls.tmp / "scene.toml")
        subprocess.run([binary, "run", "scene.toml", "--out", "run", "--quiet"], cwd=cls.tmp, check=True)
        subprocess.run([binary, "cg", "run", "--width", "1.5e-4", "--cells", "6,20"], cwd=cls.tmp, check=True, capture_output=True)
        cls.dem = load_run(cls.tmp / "run")
        cls.raw = raw_columns(cls.tmp / "run" / "timeseries.csv")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_layer_series_gathers_the_layer_columns(self):
        self.assertEqual(layer_count(self.dem), 5)
        z = layer_series(self.dem, "coordination")
        self.assertEqual(z.shape, (len(self.raw["step"]), 5))
        for k in range(5):
            numpy.testing.assert_array_equal(z[:, k], numpy.array(self.raw[f"layer{k}_coordination"], dtype=float))

    def test_sample_stress_matches_the_written_invariants(self):
        s = sample_stress(self.dem)
        for name, col in (("p", "mean_stress_p_Pa"), ("q", "deviatoric_stress_q_Pa"), ("q_over_p", "stress_ratio_q_p")):
            numpy.testing.assert_allclose(s[name], numpy.array(self.raw[col], dtype=float), rtol=1e-9, atol=1e-6)
        numpy.testing.assert_array_equal(s["contact_yy"], s["yy"] - s["kinetic_yy"])

    def test_invariants_are_mohr_circle_centre_and_radius(self):
        p, q, r = invariants([3.0], [1.0], [1.0], [1.0])
        self.assertAlmostEqual(p[0], 2.0)
        self.assertAlmostEqual(q[0], 2 ** 0.5)
        self.assertAlmostEqual(r[0], 2 ** 0.5 / 2)
        self.assertEqual(invariants([0.0], [0.0], [0.0], [0.0])[2][0], 0.0)

    def test_layer_stress_is_per_band(self):
        s = layer_stress(self.dem)
        numpy.testing.assert_array_equal(s["yy"][:, 2], numpy.array(self.raw["layer2_stress_yy_Pa"], dtype=float))

    def test_cg_fields_and_profiles(self):
        f = cg_fields(self.dem, "final")
        self.assertIsNotNone(f)
        self.assertEqual(len(f), 6 * 20)
        y, rho = cg_profile(f, "density_kg_m3")
        self.assertEqual(len(y), 20)
        rows = numpy.asarray(f["y_m"])
        numpy.testing.assert_allclose(rho[3], numpy.asarray(f["density_kg_m3"])[rows == y[3]].mean())
        y, vx = cg_profile(f, "velocity_x_m_s", weight="density_kg_m3")
        self.assertTrue(numpy.all(numpy.isfinite(vx)))
        self.assertIsNone(cg_fields(self.dem, "t9"))

    def test_no_layers_is_a_clear_error(self):
        ts_only = self.tmp / "nolayers"
        ts_only.mkdir()
        shutil.copy(self.tmp / "run" / "timeseries.csv", ts_only / "timeseries.csv")
        text = (ts_only / "timeseries.csv").read_text().splitlines()
        head = [i for i, line in enumerate(text) if not line.startswith("#")][0]
        keep = [k for k, c in enumerate(text[head].split(",")) if not c.startswith("layer")]
        out = [line if line.startswith("#") else ",".join(line.split(",")[k] for k in keep) for line in text]
        (ts_only / "timeseries.csv").write_text("\n".join(out) + "\n")
        with self.assertRaises(KeyError):
            layer_series(load_run(ts_only), "coordination")


if __name__ == "__main__":
    unittest.main()
