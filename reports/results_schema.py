"""Load and validate REPORT_DIR/results.json (written by the C++ validation runner).

The schema is docs/schemas/results.schema.json (summarised in make_report.py).  Validation collects every problem it
finds (not only the first) so one run of the assembler tells the runner's author
everything that is wrong; each message names the list, the index and the item's id.
"""

import json
from pathlib import Path

# The schema itself is docs/schemas/results.schema.json (JSON Schema, also checked with
# python3-jsonschema in tests/schemas); the key lists below are read from it, so there is one schema.
SCHEMA_PATH = Path(__file__).resolve().parent.parent / "docs" / "schemas" / "results.schema.json"
SCHEMA = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
_DEFS = SCHEMA["$defs"]


def _types(prop):
    """The JSON types a schema property allows ($ref and oneOf followed)."""
    if "$ref" in prop:
        return _types(_DEFS[prop["$ref"].rsplit("/", 1)[-1]])
    if "oneOf" in prop:
        return set().union(*(_types(p) for p in prop["oneOf"]))
    t = prop.get("type", [])
    return {t} if isinstance(t, str) else set(t)


# Keys every item must carry.  Values may still be null where the schema allows it
# (see NULLABLE); "notes" on checks and all of "provenance" are optional.
TOP_KEYS = SCHEMA["required"]
SOLVER_KEYS = SCHEMA["properties"]["solver"]["required"]
SECTION_KEYS = _DEFS["section"]["required"]
CHECK_KEYS = _DEFS["check"]["required"]
FIGURE_KEYS = _DEFS["figure"]["required"]

# Keys of a check that may be null (an "info" check has no reference or tolerance).
NULLABLE = {k for k, p in _DEFS["check"]["properties"].items() if "null" in _types(p)}
# Keys of a check that hold values (number, string or null) rather than plain text.
VALUE_KEYS = {k for k, p in _DEFS["check"]["properties"].items() if p == {"$ref": "#/$defs/value"}}


class ResultsError(Exception):
    """results.json is missing, unreadable or does not follow the schema."""


def load_results(path):
    """Read and validate results.json; return the parsed dict or raise ResultsError."""
    try:
        with open(path, encoding="utf-8") as f:
            results = json.load(f)
    except FileNotFoundError:
        raise ResultsError(f"{path}: file not found (has the validation runner been run?)")
    except (OSError, UnicodeDecodeError) as e:
        raise ResultsError(f"{path}: cannot read: {e}")
    except json.JSONDecodeError as e:
        raise ResultsError(f"{path}: not valid JSON: {e}")
    problems = validate(results)
    if problems:
        listing = "\n".join("  - " + p for p in problems)
        raise ResultsError(f"{path}: {len(problems)} problem(s) with the schema:\n{listing}")
    return results


def validate(results):
    """Return a list of human-readable problems (empty when results is well formed)."""
    if not isinstance(results, dict):
        return ["the top level must be a JSON object"]
    problems = [f'missing top-level key "{k}"' for k in TOP_KEYS if k not in results]
    problems += _check_solver(results.get("solver"))
    problems += _check_list(results, "sections", SECTION_KEYS)
    problems += _check_list(results, "checks", CHECK_KEYS)
    problems += _check_list(results, "figures", FIGURE_KEYS)
    problems += _check_provenance(results.get("provenance"))
    if isinstance(results.get("checks"), list):
        problems += _check_check_values(results["checks"])
    return problems


def item_label(list_name, index, item):
    """Name an item for error messages: checks[3] (id "analytic.x"), or by its title."""
    if isinstance(item, dict) and isinstance(item.get("id"), str):
        return f'{list_name}[{index}] (id "{item["id"]}")'
    if isinstance(item, dict) and isinstance(item.get("title"), str):
        return f'{list_name}[{index}] (no id; title "{item["title"]}")'
    return f"{list_name}[{index}] (no id)"


def _check_solver(solver):
    if solver is None:
        return []  # already reported as a missing top-level key
    if not isinstance(solver, dict):
        return ['"solver" must be an object']
    return [f'solver: missing key "{k}"' for k in SOLVER_KEYS if k not in solver]


def _check_list(results, list_name, required):
    """Every item of results[list_name] is an object with all required keys and a
    unique string id; text fields are strings."""
    items = results.get(list_name)
    if items is None:
        return []  # already reported as a missing top-level key
    if not isinstance(items, list):
        return [f'"{list_name}" must be a list']
    problems, seen = [], set()
    for i, item in enumerate(items):
        label = item_label(list_name, i, item)
        if not isinstance(item, dict):
            problems.append(f"{label}: must be an object")
            continue
        for key in required:
            if key not in item:
                problems.append(f'{label}: missing key "{key}"')
            elif key not in VALUE_KEYS and key not in ("pass", "tolerance"):
                problems += _check_text(label, key, item[key])
        item_id = item.get("id")
        if isinstance(item_id, str):
            if item_id in seen:
                problems.append(f'{label}: duplicate id "{item_id}"')
            seen.add(item_id)
    return problems


def _check_text(label, key, value):
    if value is None and key in NULLABLE:
        return []
    if not isinstance(value, str):
        return [f'{label}: "{key}" must be a string, got {json.dumps(value)}']
    if key == "id" and not value.strip():
        return [f'{label}: "id" is empty']
    return []


def _check_check_values(checks):
    """Types of the value fields of checks, and pass/verdict consistency."""
    problems = []
    for i, check in enumerate(checks):
        if not isinstance(check, dict):
            continue
        label = item_label("checks", i, check)
        for key in VALUE_KEYS & check.keys():
            if not is_value(check[key]):
                problems.append(f'{label}: "{key}" must be a number, a string or null')
        tol = check.get("tolerance")
        if not (is_value(tol) or (isinstance(tol, list) and all(map(is_number, tol)))):
            problems.append(f'{label}: "tolerance" must be a number, a list of numbers, '
                            'a string or null')
        passed, verdict = check.get("pass"), check.get("verdict")
        if "pass" in check and not isinstance(passed, bool):
            problems.append(f'{label}: "pass" must be true or false')
        elif (verdict == "pass" and passed is False) or (verdict == "fail" and passed is True):
            problems.append(f'{label}: "pass" is {json.dumps(passed)} '
                            f'but "verdict" is "{verdict}"')
    return problems


def _check_provenance(provenance):
    if provenance is None:
        return []
    if not isinstance(provenance, list):
        return ['"provenance" must be a list of objects']
    return [f"provenance[{i}]: must be an object"
            for i, row in enumerate(provenance) if not isinstance(row, dict)]


def is_number(value):
    """True for int/float (bool is not a number here)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def is_value(value):
    return value is None or isinstance(value, str) or is_number(value)
