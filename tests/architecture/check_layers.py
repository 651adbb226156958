#!/usr/bin/env python3
"""The solver's folders include only downwards (docs/architecture.md, its `layers` block).

    python3 -m tests.architecture.check_layers [REPO]

Exit 0 when every `#include "<folder>/..."` of solver/**/*.{hpp,cpp} names its own folder or one
placed below it, and every folder of solver/ is placed; else 1, listing each offending include as
file:line. Standard library only."""
import re
import sys

from tests.architecture import check_command


def layers(doc):
    """Folder names of the doc's ```layers block, from the top down."""
    m = re.search(r"```layers\n(.*?)```", doc.read_text(encoding="utf-8"), re.S)
    if not m:
        raise SystemExit(f"{doc}: no ```layers block")
    return [line.split()[0] for line in m.group(1).splitlines() if line.strip()]


def violations(repo):
    order = layers(repo / "docs" / "architecture.md")
    rank = {name: len(order) - k for k, name in enumerate(order)}   # core = 1
    solver = repo / "solver"
    out = [f"solver/{d.name}/: a folder that docs/architecture.md does not place"
           for d in sorted(solver.iterdir()) if d.is_dir() and d.name not in rank]
    for f in sorted(solver.rglob("*.[ch]pp")):
        here = f.relative_to(solver).parts[0]
        for n, line in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
            m = re.match(r'\s*#\s*include\s+"([a-z_]+)/', line)
            if not m or m.group(1) == here or here not in rank:
                continue
            there = m.group(1)
            if there not in rank:
                out.append(f"{f.relative_to(repo)}:{n}: includes {there}/, which docs/architecture.md does not place")
            elif rank[there] > rank[here]:
                out.append(f"{f.relative_to(repo)}:{n}: {here}/ includes {there}/, a layer above it")
    return out


if __name__ == "__main__":
    sys.exit(check_command.run(violations, "check_layers", "every include runs down", "include(s) against docs/architecture.md"))
