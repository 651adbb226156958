"""The scene of an acceptance run, solver-neutral: dem2d's scene keys (docs/scene_reference.md) as a plain
dict, read from a scene file under validation/, changed by the case's `set` overrides, with the quantities
every adapter and closed form needs (disc masses, reduced masses, the critical step) derived here once.

Overrides are dotted paths: "material.damping_ratio", "disc.0.vy_m_s", "wall.0.normal", "domain.gravity_m_s2";
a key of the form "disc" replaces the whole list (a list of tables). The time step is resolved here
(`resolve_time`) to an explicit dt_s and a step count, so every solver steps the same dt."""
import copy
import math
import tomllib
from pathlib import Path

VALIDATION = Path(__file__).resolve().parent.parent  # validation/


def load_scene(relative_path):
    with open(VALIDATION / relative_path, "rb") as f:
        return tomllib.load(f)


def apply_overrides(scene, overrides):
    """A copy of scene with each dotted key set (lists are indexed by number)."""
    s = copy.deepcopy(scene)
    for dotted, value in (overrides or {}).items():
        parts = dotted.split(".")
        node = s
        for p in parts[:-1]:
            node = node[int(p)] if isinstance(node, list) else node.setdefault(p, {})
        last = parts[-1]
        if isinstance(node, list):
            node[int(last)] = value
        else:
            node[last] = value
    return s


def disc_mass(scene, radius):
    """m = rho pi r^2 t, in the order of operations dem2d uses (core/discs.cpp), so the double is the same."""
    mat = scene["material"]
    return mat["density_kg_m3"] * math.pi * radius * radius * mat["thickness_m"]


def inertia(scene, radius):
    return 0.5 * disc_mass(scene, radius) * radius * radius


def law_of(scene, wall=None):
    """The linear law {kn, kt, mu, zeta_n, zeta_t} of the discs' contacts, or of a wall (its keys default to
    the material's; tangential_damping_ratio to the wall's damping_ratio if given, docs/scene_reference.md)."""
    mat = scene["material"]
    base = {"kn": mat["kn_N_m"], "kt": mat["kt_N_m"], "mu": mat["friction"], "zeta_n": mat["damping_ratio"],
            "zeta_t": mat.get("tangential_damping_ratio", mat["damping_ratio"])}
    if wall is None:
        return base
    law = dict(base)
    law["kn"] = wall.get("kn_N_m", base["kn"])
    law["kt"] = wall.get("kt_N_m", base["kt"])
    law["mu"] = wall.get("friction", base["mu"])
    law["zeta_n"] = wall.get("damping_ratio", base["zeta_n"])
    law["zeta_t"] = wall.get("tangential_damping_ratio", wall["damping_ratio"] if "damping_ratio" in wall else base["zeta_t"])
    return law


def critical_step(scene):
    """dem2d's derived critical step (scene/scene_checks.cpp scene_critical_step, core/time_step.cpp), same
    operations: the lightest disc pair, and each wall with that disc (a load wall with its own mass)."""
    discs = scene.get("disc", [])
    rmin = min(d["radius_m"] for d in discs)
    m_min = disc_mass(scene, rmin)

    def crit(omega, zeta):
        return math.inf if omega <= 0 else (2.0 / omega) * (math.sqrt(1.0 + zeta * zeta) - zeta)

    def contact(law, inv_i, inv_j):
        inv = inv_i + inv_j
        wn, wt = math.sqrt(law["kn"] * inv), math.sqrt(3.0 * law["kt"] * inv)
        return min(crit(wn, law["zeta_n"]), crit(wt, math.sqrt(3.0) * law["zeta_t"]))

    dt = math.inf
    if len(discs) >= 2:
        dt = min(dt, contact(law_of(scene), 1 / m_min, 1 / m_min))
    if scene.get("bond"):
        dt = min(dt, contact(law_of(scene), 1 / m_min, 1 / m_min))
    for w in scene.get("wall", []):
        inv_w = 1.0 / w["mass_kg"] if w.get("motion") == "load" else 0.0
        dt = min(dt, contact(law_of(scene, w), 1 / m_min, inv_w))
    return dt


def resolve_time(scene):
    """(dt, steps) as dem2d derives them from [time] (scene/scene_checks.cpp derive_time_step)."""
    t = scene["time"]
    crit = critical_step(scene)
    if not math.isfinite(crit):
        crit = t["duration_s"]  # a single free disc: dem2d takes the duration
    dt = t["dt_fraction"] * crit if "dt_fraction" in t else t["dt_s"]
    steps = max(1, math.ceil(t["duration_s"] / dt - 1e-9))
    return dt, steps


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"cannot write {v!r} as TOML")


def write_toml(scene):
    """The scene as TOML text: plain tables, then arrays of tables; floats with repr (read back exactly)."""
    out = []
    for key, val in scene.items():
        if isinstance(val, dict):
            out.append(f"[{key}]")
            out += [f"{k} = {toml_value(v)}" for k, v in val.items()]
            out.append("")
    for key, val in scene.items():
        if isinstance(val, list) and val and all(isinstance(x, dict) for x in val):
            for item in val:
                out.append(f"[[{key}]]")
                out += [f"{k} = {toml_value(v)}" for k, v in item.items()]
                out.append("")
    return "\n".join(out)
