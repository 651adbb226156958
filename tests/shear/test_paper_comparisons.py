"""A shear campaign's report of the paper's claims (validation/shear/paper_comparisons.py), on synthetic runs."""
import math
import unittest

from validation.claims.claim_table import load_claims
from validation.shear import paper_comparisons as pc
from validation.shear.report_checks import Checks


CLAIMS = load_claims()


class FakeRun:
    """The public methods of shear_metrics.Run over synthetic columns."""

    def __init__(self, shear, normal, work=None, breakage=None, layers_dx=None, dilation=None):
        n = len(shear)
        self.cols = {"floor_dx_m": [1e-3 * k / (n - 1) for k in range(n)], "shear": list(shear), "normal": list(normal),
                     "top_dy_m": list(dilation or [0.0] * n)}
        if work is not None:
            self.cols["sliding_work_per_area_J_m2"] = list(work)
            self.cols["breakage_factor_paper_d50"] = list(breakage)
        dx = layers_dx or [1e-3 * (1 - (k + 0.5) / 10) for k in range(10)]
        self.layers = [{"y_low_m": 1e-3 * k, "y_high_m": 1e-3 * (k + 1), "mean_dx_m": d, "mean_rotation_rad": 0.1 * (k == 0)}
                       for k, d in enumerate(dx)]

    def column(self, key):
        return self.cols[key]

    def has(self, key):
        return key in self.cols

    def shear_displacement(self):
        return self.cols["floor_dx_m"]

    def shear_force(self):
        return self.cols["shear"]

    def floor_normal_force(self):
        return self.cols["normal"]

    def dilation(self):
        return self.cols["top_dy_m"]

    def peak_shear_force(self):
        return max(self.shear_force())

    def peak_normal_force(self):
        return max(self.floor_normal_force())

    def steady_mean(self, values, start_fraction=1 / 3):
        x = self.shear_displacement()
        sel = [v for xi, v in zip(x, values) if xi >= start_fraction * x[-1]]
        return sum(sel) / len(sel)


N = 41
W = [100.0 * k for k in range(N)]


def flat(level, n=N):
    return [level] * n


def damaged(shear_level, normal_level, b_of_w, work=W):
    return FakeRun(flat(shear_level), flat(normal_level), work, [b_of_w(w) for w in work])


def nodamage(shear_level, normal_level):
    return FakeRun(flat(shear_level), flat(normal_level), W, flat(1.0))


class Report(unittest.TestCase):
    def test_every_claim_is_information_from_one_realisation(self):
        # a campaign runs one seed per case: its report gives each claim's value, never a verdict
        ck = Checks("paper", "paper comparison")
        pc.compare(ck, {"C3_dense_cs_damage": damaged(0.9, 30.0, lambda w: 1 + 1e-5 * w), "C3_dense_cs_nodamage": nodamage(1.0, 30.0)})
        claims = [c for c in ck.checks if c["case"].startswith("paper.")]
        ids = {c["case"].split(".")[1] for c in claims}
        self.assertTrue(set(CLAIMS) <= ids, set(CLAIMS) - ids)
        for c in claims:
            self.assertEqual(c["verdict"], "info", c["id"])
            if c["case"].split(".")[1] in CLAIMS:
                self.assertIn("one realisation", c["notes"], c["id"])
        self.assertIn("not tested", next(c for c in claims if c["case"] == "paper.W0_match")["notes"])


if __name__ == "__main__":
    unittest.main()
