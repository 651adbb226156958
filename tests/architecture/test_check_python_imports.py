"""The Python import check itself: it passes on the tree, and names a sys.path edit, an import circle
and an upward import planted in a tree of its own."""
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from tests.architecture import check_python_imports

REPO = Path(__file__).resolve().parents[2]

# a sys.path edit; a circle a -> b -> c -> a (b's import inside a function and relative, c's a plain
# `import`); reports -> workflow (allowed) and workflow -> validation (upward); a docstring naming
# sys.path, which is no edit
PLANTED = {
    "validation/__init__.py": "", "validation/shear/__init__.py": "", "reports/__init__.py": "",
    "workflow/__init__.py": "", "tests/__init__.py": "",
    "tests/t.py": 'import sys\nsys.path.insert(0, "validation")\n',
    "validation/shear/a.py": '"""mentions sys.path.insert in a docstring only"""\nfrom validation.shear import b\n',
    "validation/shear/b.py": "def f():\n    from . import c\n",
    "validation/shear/c.py": "import validation.shear.a\nfrom reports import r\n",
    "validation/shear/d.py": "",
    "reports/r.py": "from workflow import w\n",
    "workflow/w.py": "import json\nimport validation.shear.d\n",
}


class TheTree(unittest.TestCase):
    def test_has_no_sys_path_edit_no_circle_and_no_upward_import(self):
        self.assertEqual(check_python_imports.violations(REPO), [])


class PlantedProblems(unittest.TestCase):
    def setUp(self):
        self.root = Path(tempfile.mkdtemp(prefix="dem2d_imports_"))
        self.addCleanup(shutil.rmtree, self.root)
        for path, text in PLANTED.items():
            (self.root / path).parent.mkdir(parents=True, exist_ok=True)
            (self.root / path).write_text(text)

    def test_each_is_named(self):
        self.assertEqual(check_python_imports.violations(self.root), [
            "tests/t.py:2: uses sys.path (run it as a module of the package tree)",
            "import circle: validation.shear.a, validation.shear.b, validation.shear.c",
            "workflow.w -> validation.shear.d: workflow/ imports from validation/, a layer above it"])

    def test_the_command_exits_1(self):
        run = subprocess.run([sys.executable, "-m", "tests.architecture.check_python_imports", str(self.root)],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)


if __name__ == "__main__":
    unittest.main()
