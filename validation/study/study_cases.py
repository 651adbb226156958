"""The cases of a study campaign and their factors (validation/study/make_study_scenes.py).

The campaign's scene folder lists its cases; a case's factors come from its run folder (the [case]
table of the scene.toml dem2d wrote there, validation/cases.py), or, for a case that has not run,
from its scene. The factors of a study case:

    kind = "shear"                        or "preparation"
    role = "C3_dense_cs_damage"           its role in its configurations' case matrix
    seed = 1001                           the sample seed
    size_scale, grains_per_15mm, load_N_per_m, preparation (and W0_J_m3, volume for a damage run)
    configurations = {base = {size_scale = 2.0, ..., varies = []}, ...}   every configuration the
                                          case serves, with its levels and the factors it varies

Standard library only.
"""

from pathlib import Path

from validation.cases import run_factors, scene_factors


def factors(scene, runs):
    """The factors of the case of `scene`: from its run folder when it ran, else from the scene."""
    return run_factors(Path(runs) / Path(scene).stem) or scene_factors(scene)


def load(scenes, runs, load_run):
    """(configurations, groups, missing): configurations {name: {factors..., varies: [...]}}; groups
    {(configuration, seed): {role: run}} of the shear runs that have outputs (load_run(folder) -> run
    or None); missing: the shear cases without outputs."""
    configurations, groups, missing = {}, {}, []
    for scene in sorted(Path(scenes).glob("*.toml")):
        f = factors(scene, runs)
        if not f:
            continue
        for name, levels in f["configurations"].items():
            configurations.setdefault(name, levels)
        if f["kind"] != "shear":
            continue
        run = load_run(Path(runs) / scene.stem)
        if run is None:
            missing.append(scene.stem)
            continue
        for name in f["configurations"]:
            groups.setdefault((name, f["seed"]), {})[f["role"]] = run
    return configurations, groups, missing


def incomplete(scenes, runs, missing):
    """The configurations with a shear case among `missing` (their seed ensembles are partial)."""
    out = set()
    for stem in missing:
        f = factors(Path(scenes) / f"{stem}.toml", runs)
        out.update(f["configurations"] if f else ())
    return out


def preparations(scenes, runs):
    """{configuration: [folder of each preparation with an output]} (the samples the configuration's
    shear runs start from, loose and dense; their final state gives the bed height)."""
    out = {}
    for scene in sorted(Path(scenes).glob("*.toml")):
        f = factors(scene, runs)
        if not f or f["kind"] != "preparation":
            continue
        folder = Path(runs) / scene.stem
        if not (folder / "state_final.csv").exists():
            continue
        for name in f["configurations"]:
            out.setdefault(name, []).append(folder)
    return out
