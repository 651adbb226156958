"""Load and validate a report's results.json against docs/schemas/results.schema.json (python3-jsonschema).

Every problem is collected, not only the first, so one run tells a writer everything that is wrong;
each message names the list, the index and the item's id, e.g.
    checks[3] (id "analytic.incline.speed"): missing key "verdict"
JSON Schema cannot say that ids are unique within their list: that one rule is added here.
"""

import json
from pathlib import Path

import jsonschema

SCHEMA_PATH = Path(__file__).resolve().parent.parent / "docs" / "schemas" / "results.schema.json"
SCHEMA = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
UNIQUE_IDS = ("sections", "checks", "figures")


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
    """Human-readable problems, in document order (empty when results is well formed)."""
    errors = sorted(VALIDATOR.iter_errors(results), key=lambda e: [str(p) for p in e.absolute_path])
    problems = list(dict.fromkeys(message(results, e) for e in _leaves(errors)))
    if isinstance(results, dict):
        problems += duplicate_ids(results)
    return problems


def _leaves(errors):
    """The errors that say what is wrong: an if/then or oneOf is replaced by the errors inside it."""
    for e in errors:
        if e.validator in ("oneOf", "anyOf") and e.context:
            yield e  # "not any of ...": the alternatives' own errors do not help more
        elif e.context:
            yield from _leaves(e.context)
        else:
            yield e


def item_label(list_name, index, item):
    """Name an item for error messages: checks[3] (id "analytic.x"), or by its title."""
    if isinstance(item, dict) and isinstance(item.get("id"), str):
        return f'{list_name}[{index}] (id "{item["id"]}")'
    if isinstance(item, dict) and isinstance(item.get("title"), str):
        return f'{list_name}[{index}] (no id; title "{item["title"]}")'
    return f"{list_name}[{index}] (no id)"


def where(results, path):
    """The place of an error: 'checks[3] (id "x")', 'solver.git', 'sections[0] (id "s").tables[1] (id "t")', 'the top level'."""
    pieces, node = [], results
    for key in path:
        child = node[key] if _has(node, key) else None
        if isinstance(key, int) and pieces:
            name = pieces.pop()
            pieces.append(("." if name.startswith(".") else "") + item_label(name.lstrip("."), key, child))
        else:
            pieces.append(("." if pieces else "") + str(key))
        node = child
    return "".join(pieces) or "the top level"


def _has(node, key):
    if isinstance(node, dict):
        return key in node
    return isinstance(node, list) and isinstance(key, int) and key < len(node)


def message(results, e):
    place = where(results, e.absolute_path)
    if e.validator == "required":
        key = e.message.split("'")[1]
        if key == "invariant":
            return f'{place}: the verdict "{e.instance.get("verdict")}" is an invariant\'s: it needs "invariant": true'
        return f'missing top-level key "{key}"' if place == "the top level" else f'{place}: missing key "{key}"'
    if e.validator == "const" and e.absolute_path and e.absolute_path[-1] in ("pass", "invariant"):
        check = _node(results, list(e.absolute_path)[:-1])
        return (f'{place}: "{e.absolute_path[-1]}" is {json.dumps(e.instance)} but "verdict" is '
                f'"{check.get("verdict")}" (reports/vocabulary.py)')
    if e.validator == "enum" and e.absolute_path and e.absolute_path[-1] == "verdict":
        return f'{place}: verdict {json.dumps(e.instance)} is not in the vocabulary ({", ".join(e.validator_value)})'
    if e.validator == "type":
        return f"{place}: must be {_types(e.validator_value)}, got {json.dumps(e.instance)}"
    return f"{place}: {e.message}"


def _node(results, path):
    for key in path:
        results = results[key]
    return results


def _types(types):
    types = [types] if isinstance(types, str) else types
    names = {"object": "an object", "array": "a list", "string": "a string", "number": "a number", "boolean": "true or false", "null": "null"}
    return " or ".join(names.get(t, t) for t in types)


def duplicate_ids(results):
    problems = []
    for list_name in UNIQUE_IDS:
        items = results.get(list_name)
        seen = set()
        for i, item in enumerate(items if isinstance(items, list) else []):
            item_id = item.get("id") if isinstance(item, dict) else None
            if isinstance(item_id, str):
                if item_id in seen:
                    problems.append(f'{item_label(list_name, i, item)}: duplicate id "{item_id}"')
                seen.add(item_id)
    return problems


def is_number(value):
    """True for int/float (bool is not a number here)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)
