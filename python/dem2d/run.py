"""A run folder written by `dem2d run SCENE --out DIR` (docs/scene_reference.md, "Output files")."""

import json
import os
import tomllib
from pathlib import Path

from . import frames, snapshots
from .table import Table


def _pid_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class Run:
    """A run folder, read lazily (a file is read the first time it is asked for); docs/python.md.

    status          how the run ended: summary.json's status ("completed", "blow-up", "not at rest");
                    without summary.json run.json's ("stopped by signal N"), "running" while the
                    dem2d process that holds run.lock lives, "incomplete" when it does not (killed)
    complete        status == "completed"
    timeseries      {column name: numpy array} of timeseries.csv (a row cut short is left out, with a warning)
    summary         dict of summary.json (FileNotFoundError, saying the status, for a run that did not end)
    provenance      dict of run.json (the scene, its inputs' hashes, start time, PID, status), or None
    scene           dict of scene.toml (the scene as the run read it, with its [case] table), or None
    dt              the time step, s
    snapshots       [Snapshot] of every written state, by time (snapshots.py)
    state_at(t), contacts_at(t), clusters_at(t), layers_at(t), snapshot_at(t)
                    the state written nearest to time t (within `tolerance`, default one time step;
                    the final state included) and the files beside it
    states, contacts, clusters, layers   {time_s: Table (clusters: dict)} of every snapshot that has one
    final_state     Table of state_final.csv
    breakage_events Table of breakage_events.csv (None if the run wrote none)
    frames          [Frame] of the VTK frames, by step (frames.py; reading one needs python3-vtk9)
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

    def _json(self, name):
        path = self.folder / name
        return json.loads(path.read_text()) if path.exists() else None

    # how it ended, where it came from
    @property
    def status(self):
        summary = self._json("summary.json")
        if summary is not None:
            return summary["status"]
        manifest = self._json("run.json")
        if manifest is None:
            return "unknown"
        if manifest.get("status") != "running":
            return manifest.get("status", "unknown")
        lock = self.folder / "run.lock"
        pid = int(lock.read_text().split()[0]) if lock.exists() and lock.read_text().split() else 0
        return "running" if pid > 0 and _pid_alive(pid) else "incomplete"

    @property
    def complete(self):
        return self.status == "completed"

    @property
    def summary(self):
        def read():
            summary = self._json("summary.json")
            if summary is None:
                raise FileNotFoundError(f"{self.folder}/summary.json: none, the run did not end (status: {self.status}); "
                                        "its timeseries and the states written so far can be read")
            return summary
        return self._once("summary", read)

    @property
    def provenance(self):
        return self._once("provenance", lambda: self._json("run.json"))

    @property
    def scene(self):
        path = self.folder / "scene.toml"
        return self._once("scene", lambda: tomllib.loads(path.read_text()) if path.exists() else None)

    @property
    def dt(self):
        """The time step: summary.json's dt_s, else time / step of a written state or of the last time-series row."""
        def find():
            summary = self._json("summary.json")
            if summary is not None:
                return summary["dt_s"]
            for snap in reversed(self.snapshots):
                if snap.step:
                    return snap.time_s / snap.step
            steps, times = self.timeseries["step"], self.timeseries["time_s"]
            if len(steps) and steps[-1] > 0:
                return float(times[-1] / steps[-1])
            raise ValueError(f"{self.folder}: the time step is not known (no summary.json, no state, no time-series row after step 0)")
        return self._once("dt", find)

    # the time series
    @property
    def timeseries_table(self):
        return self._once("timeseries", lambda: Table(self.folder / "timeseries.csv"))

    @property
    def timeseries(self):
        return self.timeseries_table.arrays()

    # the written states and their companions
    @property
    def snapshots(self):
        return self._once("snapshots", lambda: snapshots.find_snapshots(self.folder))

    def snapshot_at(self, t, tolerance=None):
        return snapshots.nearest(self.snapshots, t, self.dt if tolerance is None else tolerance)

    def state_at(self, t, tolerance=None):
        return self.snapshot_at(t, tolerance).state

    def _beside_state(self, kind, t, tolerance):
        snap = self.snapshot_at(t, tolerance)
        value = getattr(snap, kind)
        if value is None:
            raise KeyError(f"{snap.state_path}: no {kind} file beside it")
        return value

    def contacts_at(self, t, tolerance=None):
        return self._beside_state("contacts", t, tolerance)

    def clusters_at(self, t, tolerance=None):
        return self._beside_state("clusters", t, tolerance)

    def layers_at(self, t, tolerance=None):
        return self._beside_state("layers", t, tolerance)

    def _by_time(self, kind):
        return {s.time_s: getattr(s, kind) for s in self.snapshots if getattr(s, kind) is not None}

    states = property(lambda self: self._by_time("state"))
    contacts = property(lambda self: self._by_time("contacts"))
    clusters = property(lambda self: self._by_time("clusters"))
    layers = property(lambda self: self._by_time("layers"))

    @property
    def final_state(self):
        return self._once("final_state", lambda: Table(self.folder / "state_final.csv"))

    @property
    def breakage_events(self):
        path = self.folder / "breakage_events.csv"
        return self._once("breakage_events", lambda: Table(path) if path.exists() else None)

    @property
    def frames(self):
        return self._once("frames", lambda: frames.find_frames(self.folder, lambda: self.dt))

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
