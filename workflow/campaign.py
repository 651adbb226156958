"""The cases of a campaign and the dependencies between them, read from the scene files alone.

A campaign is a folder SCENES/<campaign>/ of scene files; each file's stem is a case, whose outputs go
to RUNS/<campaign>/<case>/. A scene that reads a file ([discs_file] path or clusters_path, relative
to the scene's folder) inside RUNS/<c>/<k>/ depends on case <k> of campaign <c>; any other file it
reads is an external input. Nothing else lists the cases or the dependencies.

Standard library only (Python 3.11: tomllib): the Snakefile, run_case.py and summarize.py share it.
"""
import hashlib
import os.path
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

# the keys of a scene that name files it reads (docs/scene_reference.md, [discs_file])
FILE_KEYS = (("discs_file", "path"), ("discs_file", "clusters_path"), ("discs_file", "contacts_path"))


@dataclass
class Case:
    campaign: str
    name: str
    scene: Path
    producers: list = field(default_factory=list)   # (campaign, case) of the cases it starts from
    external: list = field(default_factory=list)    # files it reads that no case produces
    reads: list = field(default_factory=list)       # every file it reads (absolute paths)
    seeds: list = field(default_factory=list)       # the [[sample]] seeds, in order
    parse_error: str = ""                           # TOML the workflow could not read (dem2d will say why)


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def scene_path(scenes, campaign, case):
    return Path(scenes) / campaign / f"{case}.toml"


def case_names(scenes, campaign):
    folder = Path(scenes) / campaign
    if not folder.is_dir():
        raise FileNotFoundError(f"campaign '{campaign}': no scene folder {folder}")
    names = sorted(p.stem for p in folder.glob("*.toml"))
    if not names:
        raise FileNotFoundError(f"campaign '{campaign}': no *.toml scene in {folder}")
    return names


def producer_of(path, runs):
    """(campaign, case) whose output folder holds path, or None for a file outside RUNS."""
    try:
        rel = Path(path).relative_to(runs)
    except ValueError:
        return None
    if len(rel.parts) < 3:
        raise ValueError(f"{path} is inside {runs} but not inside a case folder <campaign>/<case>/")
    return rel.parts[0], rel.parts[1]


def read_case(scenes, runs, campaign, name):
    scenes, runs = Path(scenes).resolve(), Path(runs).resolve()
    scene = scene_path(scenes, campaign, name)
    case = Case(campaign, name, scene)
    try:
        data = tomllib.loads(scene.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        # not ours to judge: the run fails with dem2d's own message and is reported as failed
        case.parse_error = str(e)
        return case
    for table, key in FILE_KEYS:
        value = data.get(table, {}).get(key) if isinstance(data.get(table), dict) else None
        if not isinstance(value, str):
            continue
        path = Path(value) if Path(value).is_absolute() else scene.parent / value
        # normpath, not resolve: a file that does not exist yet must still map to its producer
        path = Path(os.path.normpath(os.path.abspath(path)))
        case.reads.append(path)
        prod = producer_of(path, runs)
        if prod is None:
            case.external.append(path)
        else:
            if not scene_path(scenes, *prod).is_file():
                raise FileNotFoundError(f"{scene}: [{table}] {key} = '{value}' is an output of case {prod[0]}/{prod[1]}, "
                                        f"but there is no scene {scene_path(scenes, *prod)}")
            if prod not in case.producers:
                case.producers.append(prod)
    for sample in data.get("sample", []) if isinstance(data.get("sample"), list) else []:
        if isinstance(sample, dict):
            case.seeds.append(sample.get("seed", 1))   # 1 is dem2d's default seed
    return case

