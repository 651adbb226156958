"""A run folder written by `dem2d run SCENE --out DIR` (docs/scene_reference.md, "Output files")."""

import json
import re
from pathlib import Path

from .table import Table

_TIMED = re.compile(r"^(?P<kind>[a-z]+)_t(?P<time>[-+0-9.eE]+)\.csv$")
_TIME_IN_COMMENT = re.compile(r"time_s\s*=\s*([-+0-9.eE]+)")


def _time_of(table):
    """The time of a <kind>_final.csv: its '# time_s = ...' line, or 'time_s = ...' in a comment."""
    if "time_s" in table.meta:
        return float(table.meta["time_s"])
    with open(table.path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = _TIME_IN_COMMENT.search(line)
            if m:
                return float(m.group(1))
    return float("inf")


def _timed_tables(folder, kind):
    """{time_s: Table} of <kind>_t<time>.csv, plus <kind>_final.csv at its own time (its '# time_s'
    line; a final table at the time of a timed one replaces it: they hold the same instant)."""
    found = {}
    for path in sorted(folder.glob(f"{kind}_t*.csv")):
        m = _TIMED.match(path.name)
        if m and m.group("kind") == kind:
            found[float(m.group("time"))] = path
    final = folder / f"{kind}_final.csv"
    if final.exists():
        table = Table(final)
        found[_time_of(table)] = table
    return {t: (v if isinstance(v, Table) else Table(v)) for t, v in sorted(found.items())}


class Run:
    """A run folder, read lazily (a file is read the first time it is asked for).

    timeseries      {column name: numpy array} of timeseries.csv
    summary         dict of summary.json
    states          {time_s: Table} of state_t*.csv and state_final.csv
    contacts        {time_s: Table} of contacts_t*.csv and contacts_final.csv ({} if none)
    layers          {time_s: Table} of layers_t*.csv and layers_final.csv ({} if none)
    breakage_events Table of breakage_events.csv (None if the run wrote none)
    final_state     Table of state_final.csv
    table(name)     Table of any CSV file of the folder by name (None if absent)
    files(pattern)  the paths of the folder matching a glob pattern (vtk/*.vtp, ...)
    """

    def __init__(self, folder):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise FileNotFoundError(f"{self.folder}: not a run folder (no such directory)")
        self.name = self.folder.name
        self._cache = {}

    def _once(self, key, make):
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    @property
    def timeseries_table(self):
        return self._once("timeseries", lambda: Table(self.folder / "timeseries.csv"))

    @property
    def timeseries(self):
        table = self.timeseries_table
        return {name: table[name] for name in table.columns}

    @property
    def summary(self):
        return self._once("summary", lambda: json.loads((self.folder / "summary.json").read_text()))

    @property
    def states(self):
        return self._once("states", lambda: _timed_tables(self.folder, "state"))

    @property
    def contacts(self):
        return self._once("contacts", lambda: _timed_tables(self.folder, "contacts"))

    @property
    def layers(self):
        return self._once("layers", lambda: _timed_tables(self.folder, "layers"))

    @property
    def final_state(self):
        return self._once("final_state", lambda: Table(self.folder / "state_final.csv"))

    @property
    def breakage_events(self):
        path = self.folder / "breakage_events.csv"
        return self._once("breakage_events", lambda: Table(path) if path.exists() else None)

    def table(self, name):
        """The Table of the CSV file `name` of the folder, or None when the run did not write it."""
        path = self.folder / name
        return self._once(("table", name), lambda: Table(path) if path.exists() else None)

    def files(self, pattern):
        return sorted(self.folder.glob(pattern))

    def __repr__(self):
        return f"Run({self.folder})"


def load_run(folder):
    """The run folder `folder` (see Run)."""
    return Run(folder)
