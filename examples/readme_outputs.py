#!/usr/bin/python3
"""The output each example's README shows is what its run prints: for every examples/NAME/, run
scene.toml with dem2d, read the run with NAME/look.py, and compare look.py's output with the README's
block that follows the marker line (check), or write it there (update).

    /usr/bin/python3 examples/readme_outputs.py --dem2d build/bin/dem2d check     # CTest golden.example_readmes
    /usr/bin/python3 examples/readme_outputs.py --dem2d build/bin/dem2d update    # after a change of the solver

A regression (label golden, run on the Release build like the other golden tests: a build that
rounds otherwise may give other numbers in these chaotic runs). Exit 0 when every README matches,
1 when one does not (the difference is printed), 2 when a README has no marker."""

import argparse
import difflib
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
MARKER = "<!-- look.py's output, made by the run above: examples/readme_outputs.py (CTest golden.example_readmes) -->"


def look_output(dem2d, example, tmp):
    out = Path(tmp) / example.name
    subprocess.run([dem2d, "run", str(example / "scene.toml"), "--out", str(out), "--quiet"], check=True)
    return subprocess.run([sys.executable, str(example / "look.py"), str(out)], check=True, capture_output=True, text=True).stdout


def block_span(lines, readme):
    """(first, end) line indices of the fenced block after the marker (its content lines)."""
    if MARKER not in lines:
        raise SystemExit(f"{readme}: no marker line '{MARKER}'")
    start = lines.index(MARKER) + 1
    if not lines[start].startswith("```"):
        raise SystemExit(f"{readme}:{start + 1}: the marker is not followed by a fenced block")
    end = next(k for k in range(start + 1, len(lines)) if lines[k].startswith("```"))
    return start + 1, end


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dem2d", required=True)
    ap.add_argument("action", choices=["check", "update"])
    a = ap.parse_args()
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for example in sorted(p.parent for p in HERE.glob("*/scene.toml")):
            readme = example / "README.md"
            lines = readme.read_text(encoding="utf-8").split("\n")
            first, end = block_span(lines, readme)
            made = look_output(a.dem2d, example, tmp).rstrip("\n").split("\n")
            if a.action == "update":
                readme.write_text("\n".join(lines[:first] + made + lines[end:]), encoding="utf-8")
                print(f"{readme.relative_to(HERE.parent)}: written")
            elif lines[first:end] != made:
                failed += 1
                print(f"{readme.relative_to(HERE.parent)}:{first + 1}: the README's output is not what the run prints:")
                print("\n".join(difflib.unified_diff(lines[first:end], made, "README", "look.py", lineterm="")))
            else:
                print(f"{readme.relative_to(HERE.parent)}: matches the run")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
