"""The command line of a tree check (check_layers.py, check_python_imports.py): REPO, by default this
repository; prints each violation and a closing line; exit 1 when there is a violation, else 0."""
import sys
from pathlib import Path


def run(violations, name, clean, counted="problem(s)"):
    repo = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2]
    bad = violations(repo)
    for b in bad:
        print(b)
    print(f"{name}: {len(bad)} {counted}" if bad else f"{name}: {clean}")
    return 1 if bad else 0
