"""validation/shear/shear_micromechanics.py on synthetic profiles and rows: the shear-zone thickness of a
uniformly sheared band is its thickness, wherever it lies; the zone's bands; q/p of the mean tensor."""

import math
import unittest
from types import SimpleNamespace

from validation.shear import shear_micromechanics as sm


def band_profile(lo, hi, top=10e-3, n=2001):
    """u = 1 below lo, falling linearly to 0 at hi, 0 above, on n points over [0, top]."""
    ys = [top * k / (n - 1) for k in range(n)]
    return [(y, 1.0 if y <= lo else 0.0 if y >= hi else (hi - y) / (hi - lo)) for y in ys]


class ShearZoneTest(unittest.TestCase):
    def test_a_uniform_band_gives_its_thickness_and_centre(self):
        for lo, hi in ((1e-3, 3e-3), (4e-3, 4.5e-3), (0.5e-3, 9e-3)):
            centre, thickness = sm.shear_zone(band_profile(lo, hi), 0.0)
            self.assertAlmostEqual(thickness, hi - lo, delta=2e-5 * 10)
            self.assertAlmostEqual(centre, 0.5 * (lo + hi), delta=1e-5)

    def test_it_varies_continuously(self):
        widths = [sm.shear_zone(band_profile(1e-3, 1e-3 + w), 0.0)[1] for w in (1.0e-3, 1.1e-3, 1.2e-3)]
        self.assertLess(widths[0], widths[1])
        self.assertLess(widths[1], widths[2])

    def test_below_the_tips_does_not_count(self):
        profile = [(y, u if y > 2e-3 else 1.0 - 0.5 * y / 2e-3) for y, u in band_profile(3e-3, 5e-3)]
        self.assertAlmostEqual(sm.shear_zone(profile, 2e-3)[1], 2e-3, delta=2e-4)

    def test_a_plug_has_no_zone(self):
        centre, thickness = sm.shear_zone([(k * 1e-4, 1.0) for k in range(50)], 0.0)
        self.assertTrue(math.isnan(thickness))

    def test_zone_bands_leave_the_end_bands_out_of_outside(self):
        layers = [{"band_y_low_m": k * 1e-3, "band_y_high_m": (k + 1) * 1e-3} for k in range(10)]
        inside, outside = sm.zone_bands(SimpleNamespace(layers=layers), 3e-3, 2.2e-3)
        self.assertEqual(inside, [2, 3])
        self.assertEqual(outside, [1, 4, 5, 6, 7, 8])
        inside, _ = sm.zone_bands(SimpleNamespace(layers=layers), 6.2e-3, 0.1e-3)
        self.assertEqual(inside, [6])

    def test_q_over_p_of_the_mean_tensor(self):
        row = {}
        for k, (xx, xy, yy) in enumerate(((3.0, 1.0, 1.0), (1.0, -1.0, 3.0))):
            row.update({f"layer{k}_stress_xx_Pa": xx, f"layer{k}_stress_xy_Pa": xy, f"layer{k}_stress_yx_Pa": xy, f"layer{k}_stress_yy_Pa": yy})
        self.assertAlmostEqual(sm.q_over_p(row, [0]), math.sqrt(2) / 2)
        self.assertAlmostEqual(sm.q_over_p(row, [0, 1]), 0.0)  # the mean tensor is isotropic
        self.assertTrue(math.isnan(sm.q_over_p(row, [])))


if __name__ == "__main__":
    unittest.main()
