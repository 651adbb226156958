#!/usr/bin/env python3
"""Two checkpoints (run/checkpoint_file.hpp) of the same run by two builds are equal up to the
source-tree path each build records for the reference tables.

    python3 scripts/checkpoint_equal.py OLD NEW OLD_SOURCE_DIR/ NEW_SOURCE_DIR/

The old file's source path is replaced by the new one; then the files may differ only in the header's
payload length and CRC (bytes 8-19) and in the 8-byte length prefix of that path. Exit 0 if so, else 1.
Standard library only."""
import sys


def main():
    old, new, old_src, new_src = sys.argv[1:5]
    a = open(old, "rb").read().replace(old_src.encode(), new_src.encode())
    b = open(new, "rb").read()
    if len(a) != len(b):
        return 1
    prefixes = set()
    at = b.find(new_src.encode())
    while at >= 0:
        prefixes.update(range(at - 8, at))
        at = b.find(new_src.encode(), at + 1)
    rest = [i for i in range(len(b)) if a[i] != b[i] and not 8 <= i < 20 and i not in prefixes]
    return 1 if rest else 0


if __name__ == "__main__":
    sys.exit(main())
