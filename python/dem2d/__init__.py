"""dem2d: read the run folders that `dem2d run SCENE --out DIR` writes (docs/python.md).

    pip install ./python                     # or put python/ on PYTHONPATH; docs/python.md, "Install"
    from dem2d import load_run
    run = load_run("out")
    run.status                               # "completed", "incomplete" (killed), "blow-up", ...
    run.timeseries["time_s"], run.timeseries["kinetic_J"]   # numpy arrays, one per column
    run.summary["steps_done"]                # summary.json as a dict
    state = run.state_at(8e-4)               # the state written nearest to t (the final one included)
    state["x"], state["id"], state.meta["time_s"]           # float and integer arrays, '# key = value' lines
    contacts = run.contacts_at(8e-4)         # contact, wall and bond rows beside that state
    walls = contacts.select(contacts["kind"] == "wall")
    run.clusters_at(8e-4), run.layers_at(8e-4), run.breakage_events, run.provenance, run.scene
    run.frames[-1].forces["ft"]              # VTK frames (python3-vtk9)

A Table (dem2d.table.Table) is one CSV file: `table.columns`, `table[name]` (a float array with NaN for
an empty cell; ids and indices an integer array; text a str array), `len(table)`, `table.select(mask)`,
`table.rows()`, `table.meta`. Any column is read, so files that gain columns need no change here.

numpy is needed only for the arrays; the standard-library functions `dem2d.tables.read_rows`,
`read_header` and `read_meta` read the same files without it.
"""

from .run import Run, load_run
from .table import Table
from .tables import PartialRowWarning, read_header, read_meta, read_rows

__version__ = "0.1"  # the dem2d version (CMakeLists.txt project VERSION; CTest python.venv_install compares them)

__all__ = ["PartialRowWarning", "Run", "Table", "load_run", "read_header", "read_meta", "read_rows", "__version__"]
