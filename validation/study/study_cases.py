"""The cases of a study campaign and their factors, read from the scenes' `# study.` comment lines
(validation/study/make_study_scenes.py writes them):

    # study.kind = "shear"                    or "preparation"
    # study.role = "C3_dense_cs_damage"       the role of the run in its configuration's case matrix
    # study.seed = 1001                       the sample seed
    # study.configuration.<name> = {size_scale = 2.0, ..., varies = ["W0_J_m3"]}   one line per
                                              configuration the scene belongs to: its factor levels
                                              and the factors it varies from the base

Standard library only (Python 3.11: tomllib).
"""

import tomllib
from pathlib import Path

PREFIX = "# study."


def parse_meta(text):
    lines = [line[len(PREFIX):] for line in text.splitlines() if line.startswith(PREFIX)]
    return tomllib.loads("\n".join(lines))


def read_meta(scene):
    return parse_meta(Path(scene).read_text(encoding="utf-8"))


def load(scenes, runs, load_run):
    """(configurations, groups): configurations {name: {factors..., varies: [...]}}; groups
    {(configuration, seed): {role: run}} of the shear runs that have outputs (load_run(folder) -> run
    or None), and missing: the shear cases without outputs."""
    configurations, groups, missing = {}, {}, []
    for scene in sorted(Path(scenes).glob("*.toml")):
        meta = read_meta(scene)
        if not meta:
            continue
        for name, levels in meta["configuration"].items():
            configurations.setdefault(name, levels)
        if meta["kind"] != "shear":
            continue
        run = load_run(Path(runs) / scene.stem)
        if run is None:
            missing.append(scene.stem)
            continue
        for name in meta["configuration"]:
            groups.setdefault((name, meta["seed"]), {})[meta["role"]] = run
    return configurations, groups, missing


def preparations(scenes, runs):
    """{configuration: [folder of each preparation with an output]} (the samples the configuration's
    shear runs start from, loose and dense; their final state gives the bed height)."""
    out = {}
    for scene in sorted(Path(scenes).glob("*.toml")):
        meta = read_meta(scene)
        if not meta or meta["kind"] != "preparation":
            continue
        folder = Path(runs) / scene.stem
        if not (folder / "state_final.csv").exists():
            continue
        for name in meta["configuration"]:
            out.setdefault(name, []).append(folder)
    return out
