"""The layer check itself: it passes on the tree and fails on an include that runs up."""
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from tests.architecture import check_layers

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]


class Layers(unittest.TestCase):
    def test_the_tree_includes_only_downwards(self):
        self.assertEqual(check_layers.violations(REPO), [])

    def test_an_upward_include_and_an_unplaced_folder_fail(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            (root / "docs").mkdir()
            shutil.copy(REPO / "docs" / "architecture.md", root / "docs")
            (root / "solver" / "io").mkdir(parents=True)
            (root / "solver" / "sim").mkdir()
            (root / "solver" / "io" / "a.cpp").write_text('#include "io/b.hpp"\n#include "sim/simulation.hpp"\n')
            (root / "solver" / "sim" / "s.cpp").write_text('#include "io/a.hpp"\n')
            (root / "solver" / "extras").mkdir()
            bad = check_layers.violations(root)
            self.assertEqual(len(bad), 2, bad)
            self.assertTrue(any("solver/io/a.cpp:2" in b and "a layer above" in b for b in bad), bad)
            self.assertTrue(any("extras" in b for b in bad), bad)
            run = subprocess.run([sys.executable, "-m", "tests.architecture.check_layers", str(root)], capture_output=True, text=True)
            self.assertEqual(run.returncode, 1)


if __name__ == "__main__":
    unittest.main()
