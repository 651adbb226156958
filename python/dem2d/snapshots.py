"""The written states of a run and the files beside each (docs/scene_reference.md, "Output files").

A run writes a disc state as state_<suffix>.csv, with suffix `t<time>` for a requested state time
(the time as requested, %.6e), `final` at the end and `last_good` after a blow-up. Beside it, with the
same suffix: contacts_<suffix>.csv (unless [output] contacts = false), clusters_<suffix>.toml (with
clusters) and layers_<suffix>.csv (with [output] layers). A Snapshot is one suffix; its time is the
state file's '# time_s' line, the simulated time of the step it was written at.
"""

import tomllib

from .table import Table
from .tables import read_meta

# the rows of a contacts file that are contacts: a file written before the continuation's rows
# ("disc", "near") moved to a file of their own still holds them, and they are left out
CONTACT_KINDS = frozenset({"contact", "wall", "bond"})


class Snapshot:
    """One written state: `suffix`, `time_s`, `step`, and its files, each read the first time it is
    asked for: `state` (Table), `contacts` (Table of the contact, wall and bond rows, or None),
    `clusters` (the clusters file as a dict: "cluster" and "bond" lists, or None), `layers` (Table or None)."""

    def __init__(self, folder, suffix):
        self.folder = folder
        self.suffix = suffix
        self.state_path = folder / f"state_{suffix}.csv"
        meta = read_meta(self.state_path)
        if "time_s" not in meta:
            raise ValueError(f"{self.state_path}: no '# time_s = ...' line")
        self.time_s = float(meta["time_s"])
        self.step = int(meta["step"]) if "step" in meta else None
        self._cache = {}

    def _once(self, key, make):
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    def _beside(self, kind, extension):
        path = self.folder / f"{kind}_{self.suffix}.{extension}"
        return path if path.exists() else None

    @property
    def state(self):
        return self._once("state", lambda: Table(self.state_path))

    @property
    def contacts(self):
        path = self._beside("contacts", "csv")
        return self._once("contacts", lambda: Table(path, keep={"kind": CONTACT_KINDS}) if path else None)

    @property
    def clusters(self):
        path = self._beside("clusters", "toml")
        return self._once("clusters", lambda: tomllib.loads(path.read_text()) if path else None)

    @property
    def layers(self):
        path = self._beside("layers", "csv")
        return self._once("layers", lambda: Table(path) if path else None)

    def __repr__(self):
        return f"Snapshot({self.state_path.name}, t = {self.time_s:.9g} s)"


def find_snapshots(folder):
    """The Snapshots of a run folder, by time (a final state at the time of a timed one comes after it)."""
    found = []
    for path in folder.glob("state_*.csv"):
        suffix = path.stem[len("state_"):]
        if suffix in ("final", "last_good") or suffix.startswith("t"):
            found.append(Snapshot(folder, suffix))
    return sorted(found, key=lambda s: (s.time_s, s.suffix == "final"))


def nearest(snapshots, t, tolerance, what="state"):
    """The snapshot nearest to time t, within `tolerance` seconds; KeyError naming the times there are."""
    if not snapshots:
        raise KeyError(f"the run wrote no {what}")
    best = min(snapshots, key=lambda s: (abs(s.time_s - t), s.suffix == "final"))
    if abs(best.time_s - t) > tolerance:
        times = ", ".join(f"{s.time_s:.9g}" for s in snapshots)
        raise KeyError(f"no {what} within {tolerance:.3g} s of t = {t:.9g} s (written at {times} s)")
    return best
