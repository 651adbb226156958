"""dem2d: read the run folders that `dem2d run SCENE --out DIR` writes.

    import sys; sys.path.insert(0, "python")        # from the repository root
    from dem2d import load_run
    run = load_run("out")
    run.timeseries["time_s"], run.timeseries["kinetic_J"]   # numpy arrays, one per column
    run.summary["steps"]                                    # summary.json as a dict
    state = run.states[max(run.states)]                     # {time_s: Table}
    state["x"], state["radius"], state.meta["time_s"]
    run.contacts, run.layers                                # {time_s: Table}, {} when not written
    run.breakage_events                                     # Table, or None

A Table (dem2d.table.Table) is one CSV file: `table.columns`, `table[name]` (a numpy array; a text
column is a list), `len(table)`, `table.rows()` (list of dicts), `table.meta` (its '# key = value'
header lines). Any column is read, so files that gain columns need no change here.

numpy (Debian's python3-numpy, run under /usr/bin/python3) is needed only for the arrays; the
standard-library functions `dem2d.tables.read_rows`, `read_header` and `read_meta` read the same files
without it. The files and their columns: docs/scene_reference.md, "Output files"; more in
docs/python.md.
"""

from .run import Run, load_run
from .table import Table
from .tables import read_header, read_meta, read_rows

__all__ = ["Run", "Table", "load_run", "read_header", "read_meta", "read_rows"]
