#!/usr/bin/env python3
"""Does every column of an old CSV appear, with the same text in every row, in a new one?

    same_old_columns.py OLD_RUNS NEW_RUNS FILE...

For outputs that gained columns (a new measure) and must otherwise be unchanged: FILE paths are
relative to OLD_RUNS and NEW_RUNS (e.g. the scratch folders of scripts/compare_binaries.sh, whose
"differs:" lines name them). Comment lines ('#') must be identical except for lines the new file
adds; the rows must be as many; each old column's cells must be byte-identical in the new file.
Exit 0 when all FILEs pass, 1 otherwise (each failure printed). Standard library only.
"""

import csv
import sys
from pathlib import Path


def split(path):
    comments, rows = [], []
    for line in Path(path).read_text().splitlines():
        (comments if line.startswith("#") else rows).append(line)
    return comments, list(csv.reader(rows))


def check(old_path, new_path):
    c_old, old = split(old_path)
    c_new, new = split(new_path)
    missing = [c for c in c_old if c not in c_new]
    if missing:
        return f"comment line changed or gone: {missing[0]!r}"
    if len(old) != len(new):
        return f"{len(old) - 1} rows old, {len(new) - 1} new"
    header_old, header_new = old[0], new[0]
    for col in header_old:
        if col not in header_new:
            return f"column {col} gone"
    where = [header_new.index(c) for c in header_old]
    for k, (a, b) in enumerate(zip(old[1:], new[1:]), start=1):
        for col, x, j in zip(header_old, a, where):
            if b[j] != x:
                return f"row {k}, column {col}: {x} old, {b[j]} new"
    return None


def main(argv):
    if len(argv) < 4:
        print(__doc__)
        return 2
    old_root, new_root, files = Path(argv[1]), Path(argv[2]), argv[3:]
    bad = 0
    for f in files:
        why = check(old_root / f, new_root / f)
        if why:
            bad += 1
            print(f"{f}: {why}")
    print(f"same_old_columns: {len(files)} files, {bad} with a changed old column")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
