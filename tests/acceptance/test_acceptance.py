"""The acceptance harness (docs/acceptance.md) end to end, on real runs:

- dem2d through its adapter gives dem2d-validate's value for every mirrored check (relative 1e-9, or both
  round-off far below an absolute tolerance): the shared measurements restate the C++ ones;
- LAMMPS (only when lmp is installed) through its adapter on two cases: the normal impacts pass, and the
  dragged disc's sliding work fails with the closest mapping by the documented 7.9e-5 (LAMMPS's Coulomb test
  includes the tangential dashpot) and passes with the dashpot off: the adapter reproduces the mismatch its
  mapping documents, and the variant changes the verdict.

Environment: DEM2D, DEM2D_VALIDATE (the binaries), ACCEPTANCE_WORK (a scratch folder)."""
import os
import tempfile
import unittest
from pathlib import Path

from validation.acceptance import harness, lammps_mapping, spec
from validation.acceptance.dem2d_adapter import Dem2dAdapter
from validation.acceptance.lammps_runner import lmp_path
from validation.acceptance.run_acceptance import compare_with_validate

WORK = Path(os.environ.get("ACCEPTANCE_WORK") or tempfile.mkdtemp(prefix="acceptance-"))


def run(adapter, cases, tag):
    return {c.id: harness.run_case(c, adapter, WORK / tag) for c in cases}


class Dem2dEqualsValidate(unittest.TestCase):
    def test_every_mirrored_check(self):
        cases = spec.load_cases()
        res = run(Dem2dAdapter(os.environ["DEM2D"]), cases, "dem2d")
        rows = compare_with_validate(res, cases, os.environ["DEM2D_VALIDATE"])
        self.assertGreater(len(rows), 60)
        bad = [r for r in rows if r[3] > 1e-9]
        self.assertEqual(bad, [], "dem2d through the adapter differs from dem2d-validate")
        for c in cases:
            for r in res[c.id].checks:
                self.assertIn(r["verdict"], ("pass", "info"), f"{c.id}.{r['spec']['id']}: {r}")


@unittest.skipUnless(lmp_path(), "lmp is not installed")
class LammpsSubset(unittest.TestCase):
    def test_mapping_verdicts(self):
        from validation.acceptance.lammps_adapter import LammpsAdapter
        cases = spec.load_cases(["normal_impact", "drag_sliding_work"])
        closest = run(LammpsAdapter(lammps_mapping.CLOSEST), cases, "lammps_closest")
        off = run(LammpsAdapter(lammps_mapping.VARIANTS["no_tangential_dashpot"]), cases, "lammps_off")
        for r in closest["normal_impact"].checks:
            self.assertEqual(r["verdict"], "pass", r)
        work = {r["spec"]["id"]: r for r in closest["drag_sliding_work"].checks}
        self.assertEqual(work["sliding_work"]["verdict"], "fail")
        self.assertTrue(5e-5 < work["sliding_work"]["error"] < 1.2e-4, work["sliding_work"])
        self.assertEqual(work["friction_dissipation"]["verdict"], "not tested")
        self.assertIn("energy ledger", work["friction_dissipation"]["reason"])
        off_work = {r["spec"]["id"]: r for r in off["drag_sliding_work"].checks}
        self.assertEqual(off_work["sliding_work"]["verdict"], "pass", off_work["sliding_work"])
        self.assertTrue(any("Coulomb" in m for m in closest["drag_sliding_work"].mismatches))


if __name__ == "__main__":
    unittest.main()
