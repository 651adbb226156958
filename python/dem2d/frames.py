"""A run's VTK frames (docs/scene_reference.md, "VTK output"): vtk/discs_<step>.vtp, vtk/forces_<step>.vtp,
vtk/walls_<step>.vtp per frame, listed with their times in run.pvd.

Listing the frames needs only the standard library (run.pvd, or for a run that did not finish the
file names and the time step); reading one needs VTK's Python bindings (Debian: python3-vtk9).
"""

import re
import xml.etree.ElementTree as ElementTree

PARTS = ("discs", "forces", "walls")
_NAME = re.compile(r"^(discs|forces|walls)_(\d{9})\.vtp$")


def _vtk():
    try:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError as e:
        raise ImportError("reading dem2d's VTK frames needs VTK's Python bindings (Debian: python3-vtk9; "
                          "in a venv made with --system-site-packages they are seen)") from e
    return vtkXMLPolyDataReader, vtk_to_numpy


class Frame:
    """One frame: `step`, `time_s`, `files` ({part: path}, parts discs, forces, walls);
    `discs`, `forces`, `walls`: {array name: numpy array} of that part (the discs' point data, the
    forces' and walls' cell data) plus "points" (n x 3); `polydata(part)`: VTK's vtkPolyData."""

    def __init__(self, step, time_s, files):
        self.step = step
        self.time_s = time_s
        self.files = files
        self._cache = {}

    def polydata(self, part):
        if part not in self.files:
            raise KeyError(f"frame at step {self.step}: no {part} file (parts: {', '.join(self.files)})")
        reader_type, _ = _vtk()
        reader = reader_type()
        reader.SetFileName(str(self.files[part]))
        reader.Update()
        if reader.GetErrorCode():
            raise OSError(f"{self.files[part]}: VTK cannot read it")
        return reader.GetOutput()

    def arrays(self, part):
        if part not in self._cache:
            _, to_numpy = _vtk()
            poly = self.polydata(part)
            data = poly.GetPointData() if part == "discs" else poly.GetCellData()
            out = {"points": to_numpy(poly.GetPoints().GetData()) if poly.GetNumberOfPoints() else None}
            for k in range(data.GetNumberOfArrays()):
                array = data.GetArray(k)
                out[array.GetName()] = to_numpy(array)
            self._cache[part] = out
        return self._cache[part]

    discs = property(lambda self: self.arrays("discs"))
    forces = property(lambda self: self.arrays("forces"))
    walls = property(lambda self: self.arrays("walls"))

    def __repr__(self):
        return f"Frame(step {self.step}, t = {self.time_s:.9g} s)"


def find_frames(folder, dt):
    """The Frames of a run folder by step: from run.pvd, or, when the run wrote none (it did not
    finish), from the names in vtk/ with time = step x dt (dt: a callable giving the time step)."""
    by_step = {}
    pvd = folder / "run.pvd"
    if pvd.exists():
        for entry in ElementTree.parse(pvd).getroot().iter("DataSet"):
            path = folder / entry.get("file")
            m = _NAME.match(path.name)
            if m:
                frame = by_step.setdefault(int(m.group(2)), Frame(int(m.group(2)), float(entry.get("timestep")), {}))
                frame.files[m.group(1)] = path
    else:
        for path in sorted((folder / "vtk").glob("*.vtp")):
            m = _NAME.match(path.name)
            if m:
                step = int(m.group(2))
                by_step.setdefault(step, Frame(step, step * dt(), {})).files[m.group(1)] = path
    return [by_step[s] for s in sorted(by_step)]
