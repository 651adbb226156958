"""The acceptance cases as data (validation/acceptance/cases/*.toml; docs/acceptance.md, "Case specs"):
loading a case file and expanding its [matrix] into runs and checks.

A case file has [case] (id, title, mirrors = the dem2d-validate case whose checks it restates, needs = the
features beyond the linear contact law), an optional [matrix] (name = list of values), [[run]] tables (the
scene: file, `set` overrides, `discs` generator, `transform`; the time step rule; the probed discs) and
[[check]] tables (measure, reference, mode, tolerance, unit, the sources of reference and tolerance,
needs). Every string is formatted with the matrix values ("{zeta:.2f}"); a string that is exactly "{name}"
becomes the value itself; a table whose keys are the values of one matrix name picks the current one;
`only_if = "zeta > 0"` keeps a run or check for the matrix points where it holds; `once = true` keeps one
copy of a check across the matrix."""
import itertools
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

CASES = Path(__file__).resolve().parent / "cases"
PLACEHOLDER = re.compile(r"^\{(\w+)\}$")


@dataclass
class Case:
    id: str
    title: str
    mirrors: str = ""
    needs: list = field(default_factory=list)
    runs: dict = field(default_factory=dict)  # run id -> run table (expanded)
    checks: list = field(default_factory=list)
    source: str = ""


def _substitute(value, point, matrix):
    if isinstance(value, str):
        m = PLACEHOLDER.match(value)
        if m and m.group(1) in point:
            return point[m.group(1)]
        return value.format(**point) if "{" in value else value
    if isinstance(value, list):
        return [_substitute(v, point, matrix) for v in value]
    if isinstance(value, dict):
        for name, values in matrix.items():
            if value and set(value) == {str(v) for v in values}:
                return _substitute(value[str(point[name])], point, matrix)
        return {k: _substitute(v, point, matrix) for k, v in value.items()}
    return value


def _holds(condition, point):
    return not condition or bool(eval(condition, {"__builtins__": {}}, dict(point)))


def load_case(path):
    with open(path, "rb") as f:
        data = tomllib.load(f)
    head = data["case"]
    case = Case(head["id"], head["title"], head.get("mirrors", ""), list(head.get("needs", [])), source=str(Path(path).name))
    matrix = data.get("matrix", {})
    names = list(matrix)
    seen_once = set()
    for combo in itertools.product(*(matrix[n] for n in names)) if names else [()]:
        point = dict(zip(names, combo))
        for run in data.get("run", []):
            if not _holds(run.get("only_if"), point):
                continue
            r = _substitute(run, point, matrix)
            case.runs[r["id"]] = r
        for check in data.get("check", []):
            if not _holds(check.get("only_if"), point):
                continue
            if check.get("once"):
                if check["id"] in seen_once:
                    continue
                seen_once.add(check["id"])
            case.checks.append(_substitute(check, point, matrix))
    return case


def load_cases(selection=None):
    """Every runnable case (files with a [case] table), in file order; selection: ids or id prefixes."""
    out = []
    for path in sorted(CASES.glob("*.toml")):
        with open(path, "rb") as f:
            if not isinstance(tomllib.load(f).get("case"), dict):
                continue
        c = load_case(path)
        if not selection or any(c.id.startswith(s) for s in selection):
            out.append(c)
    return out


def not_expressible():
    """The dem2d-validate cases listed in cases/not_expressible.toml with the features they need."""
    with open(CASES / "not_expressible.toml", "rb") as f:
        return tomllib.load(f)["case"]
