"""Build a dem2d scene in Python, with the key names of the TOML file (docs/scene_reference.md).

    from dem2d.scene import Scene
    s = Scene(comment=["Two discs falling onto each other."])
    s.table("time", dt_fraction=0.1, duration_s=0.01)
    s.table("material", density_kg_m3=2650.0, thickness_m=1e-3, kn_N_m=1.2e6, kt_N_m=1.2e6,
            friction=0.4, damping_ratio=0.1)
    s.add("disc", x_m=0.0, y_m=0.0, radius_m=1e-4)          # one [[disc]] table each
    s.add("disc", x_m=0.0, y_m=2.5e-4, radius_m=1e-4, vy_m_s=-0.1)
    s.table("case", seed=3, grain="C3")                       # the case's factors ([case])
    s.write("two_discs.toml")
    s.check("build/bin/dem2d")        # runs `dem2d check`: {"discs": 2, "walls": 0, "dt_s": ..., ...}

`table(name, **keys)` makes or extends the table [name] (`before="time"` places a new one); `add(name, **keys)` appends one element of
the array of tables [[name]]; both return the Table, whose `note(text)` puts a comment line before
the keys that follow and whose items read and set like a dict. Values: float (written so that it
reads back to the same double), int, bool, str, lists of these, dicts (inline tables). The text is
deterministic: the same scene gives the same bytes. Standard library only.
"""

import json
import math
import re
import subprocess
from pathlib import Path

__all__ = ["Scene", "Table", "toml_value"]


def toml_value(v):
    """A Python value as TOML text."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"a scene holds finite numbers only, not {v!r}")
        return repr(v)  # the shortest text that reads back to the same double
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string (JSON's escapes are TOML's)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(e) for e in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {toml_value(e)}" for k, e in v.items()) + "}"
    raise TypeError(f"no TOML form for {type(v).__name__} {v!r}")


def _key(k):
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k)


class Table:
    """One [table] or one [[array]] element: keys in order, with comment lines between them."""

    def __init__(self, comment=None):
        self.comment = list(comment or [])   # lines above the header
        self._lines = []                     # ("key", name) or ("note", text)
        self._values = {}

    def set(self, **keys):
        for k, v in keys.items():
            if k not in self._values:
                self._lines.append(("key", k))
            self._values[k] = v
        return self

    def note(self, text):
        """A comment line before the keys set next."""
        self._lines.append(("note", text))
        return self

    def __getitem__(self, k):
        return self._values[k]

    def __setitem__(self, k, v):
        self.set(**{k: v})

    def __contains__(self, k):
        return k in self._values

    def get(self, k, default=None):
        return self._values.get(k, default)

    def keys(self):
        return [n for kind, n in self._lines if kind == "key"]

    def body(self):
        out = []
        for kind, n in self._lines:
            out.append(f"# {n}" if kind == "note" else f"{_key(n)} = {toml_value(self._values[n])}")
        return out


class Scene:
    """A scene: header comment lines, then tables and arrays of tables in the order first made."""

    def __init__(self, comment=()):
        self.comment = list(comment)
        self._order = []      # (name, Table) for [name], (name, [Table, ...]) for [[name]]

    def _find(self, name):
        for n, t in self._order:
            if n == name:
                return t
        return None

    def table(self, name, /, comment=None, before=None, **keys):
        """[name] (made, or extended); a new one goes before the table `before` when there is one."""
        t = self._find(name)
        if isinstance(t, list):
            raise ValueError(f"[[{name}]] is an array of tables here; use add()")
        if t is None:
            t = Table(comment)
            at = next((k for k, (n, _) in enumerate(self._order) if n == before), len(self._order))
            self._order.insert(at, (name, t))
        elif comment:
            t.comment += list(comment)
        return t.set(**keys)

    def add(self, name, /, comment=None, **keys):
        arr = self._find(name)
        if isinstance(arr, Table):
            raise ValueError(f"[{name}] is a table here; use table()")
        if arr is None:
            arr = []
            self._order.append((name, arr))
        t = Table(comment).set(**keys)
        arr.append(t)
        return t

    def __getitem__(self, name):
        t = self._find(name)
        if t is None:
            raise KeyError(name)
        return t

    def __contains__(self, name):
        return self._find(name) is not None

    def to_toml(self):
        lines = [f"# {c}" if c else "#" for c in self.comment]
        for name, t in self._order:
            for table in (t if isinstance(t, list) else [t]):
                lines.append("")
                lines += [f"# {c}" for c in table.comment]
                lines.append(f"[[{name}]]" if isinstance(t, list) else f"[{name}]")
                lines += table.body()
        return "\n".join(lines) + "\n"

    def write(self, path):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(self.to_toml(), encoding="utf-8")
        return Path(path)

    def check(self, dem2d, path=None):
        """Runs `dem2d check` on the scene (written to `path`, or beside nothing: a temporary file in
        the current folder, whose relative [discs_file] paths then resolve from there). Returns
        {"discs", "walls", "dt_s", "dt_crit_s", "steps"}; raises ValueError with dem2d's message."""
        import tempfile
        if path is None:
            with tempfile.NamedTemporaryFile("w", suffix=".toml", dir=".", delete=False) as f:
                f.write(self.to_toml())
                tmp = Path(f.name)
            try:
                return _check(dem2d, tmp)
            finally:
                tmp.unlink()
        return _check(dem2d, self.write(path))


def _check(dem2d, path):
    out = subprocess.run([str(dem2d), "check", str(path)], capture_output=True, text=True)
    m = re.search(r"ok: (\d+) discs, (\d+) walls, dt = (\S+) s = \S+ x dt_crit \((\S+) s\), (\d+) steps", out.stdout)
    if out.returncode != 0 or not m:
        raise ValueError((out.stderr or out.stdout).strip())
    return {"discs": int(m.group(1)), "walls": int(m.group(2)), "dt_s": float(m.group(3)),
            "dt_crit_s": float(m.group(4)), "steps": int(m.group(5))}
