"""One short run of reader_scene.toml shared by the tests of a process (DEM2D: the dem2d binary)."""

import os
import subprocess
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent

_FOLDER = None


def dem2d():
    binary = os.environ.get("DEM2D")
    if not binary:
        raise RuntimeError("set DEM2D to the dem2d binary (CTest does)")
    return binary


def run_folder():
    """The output folder of `dem2d run reader_scene.toml`, run once per process."""
    global _FOLDER
    if _FOLDER is None:
        out = Path(tempfile.mkdtemp(prefix="dem2d_reader_")) / "out"
        subprocess.run([dem2d(), "run", str(HERE / "reader_scene.toml"), "--out", str(out), "--quiet"], check=True)
        _FOLDER = out
    return _FOLDER
