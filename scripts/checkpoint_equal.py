#!/usr/bin/env python3
"""Two checkpoints (run/checkpoint_file.hpp) of the same run by two builds are equal up to the
source-tree path each build records for the reference tables.

    python3 scripts/checkpoint_equal.py OLD NEW OLD_SOURCE_DIR/ NEW_SOURCE_DIR/ [--series-may-differ]

The old file's source path is replaced by the new one; then the files may differ only in the header's
payload length and CRC (bytes 8-19) and in the 8-byte length prefix of that path. With
--series-may-differ also in the run progress's byte count and CRC-32 of timeseries.csv (a build
that adds time-series columns: the simulation's state must still be the same). Exit 0 if so, else 1.
Standard library only."""
import struct
import sys


def series_fields(b):
    """Offsets of the progress's series_bytes (u64) and series_crc (u32): after the 20-byte header,
    the input list (u64 count; per input a u64-prefixed path, u64 bytes, u32 CRC) and the step (i64)."""
    at = 20
    (count,) = struct.unpack_from("<Q", b, at)
    at += 8
    for _ in range(count):
        (n,) = struct.unpack_from("<Q", b, at)
        at += 8 + n + 8 + 4
    at += 8
    return set(range(at, at + 12))


def main():
    old, new, old_src, new_src = sys.argv[1:5]
    series = "--series-may-differ" in sys.argv[5:]
    a = open(old, "rb").read().replace(old_src.encode(), new_src.encode())
    b = open(new, "rb").read()
    if len(a) != len(b):
        return 1
    prefixes = set()
    at = b.find(new_src.encode())
    while at >= 0:
        prefixes.update(range(at - 8, at))
        at = b.find(new_src.encode(), at + 1)
    if series:
        prefixes.update(series_fields(b))
    rest = [i for i in range(len(b)) if a[i] != b[i] and not 8 <= i < 20 and i not in prefixes]
    return 1 if rest else 0


if __name__ == "__main__":
    sys.exit(main())
