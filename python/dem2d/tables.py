"""Reading dem2d's CSV files with the standard library: comment lines, '# key = value' metadata, cells.

Every CSV file dem2d writes (docs/scene_reference.md, "Output files") is: comment lines starting with
'#' (a '# key = value' line is metadata), then a header line of column names, then one line per row,
every line ended by '\\n'. `timeseries.csv` is streamed while the run goes on, so a run killed while
writing a row leaves a last line without its line end, possibly cut inside a number: such a row is
left out, with a warning (PartialRowWarning) naming the file and the line. Any other malformed row
is an error naming the file and the line.

read_rows() gives dicts of floats (a cell that is not a number, such as a contact's `kind`, stays a
string; an empty cell is ''), for the validation scripts that run without numpy; dem2d.Table gives
typed numpy columns.
"""

import csv
import re
import warnings
from collections import namedtuple

_META = re.compile(r"#\s*(.+?)\s*=\s*(.+)$")

# meta: {key: value} of the '# key = value' lines; columns: the header's names; rows: lists of cells
# (strings, stripped); lines: the file line (1-based) of each row, for messages.
Cells = namedtuple("Cells", "path meta columns rows lines")


class PartialRowWarning(UserWarning):
    """A CSV file ends in a row without its line end: the run stopped while writing it (it is left out)."""


def read_cells(path):
    """The Cells of a dem2d CSV file (see the module's docstring for the rules)."""
    with open(path, newline="") as f:
        text = f.read()
    meta, columns, rows, lines = {}, [], [], []
    physical = text.split("\n")
    complete = len(physical) - 1  # lines ended by '\n'; physical[-1] is '' or a cut last line
    for number, line in enumerate(physical, start=1):
        line = line.rstrip("\r")
        if number > complete:
            if line.strip() and columns:
                warnings.warn(f"{path}:{number}: the last row has no line end (the run was stopped while writing it): "
                              "left out", PartialRowWarning, stacklevel=3)
            break
        if line.startswith("#"):
            m = _META.match(line.strip())
            if m and not columns:
                meta[m.group(1)] = m.group(2)
            continue
        if not line.strip():
            continue
        cells = [c.strip() for c in next(csv.reader([line]))]
        if not columns:
            columns = cells
            continue
        if len(cells) != len(columns):
            raise ValueError(f"{path}:{number}: {len(cells)} cells, but the header has {len(columns)} columns")
        rows.append(cells)
        lines.append(number)
    return Cells(path, meta, columns, rows, lines)


def _value(text):
    try:
        return float(text)
    except ValueError:
        return text


def read_meta(path):
    """The '# key = value' lines at the head of a dem2d CSV, as strings."""
    meta = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = _META.match(line.strip())
            if m:
                meta[m.group(1)] = m.group(2)
    return meta


def read_rows(path):
    """Rows of a dem2d CSV (comment lines skipped) as dicts: column name -> float (or string)."""
    cells = read_cells(path)
    return [{name: _value(v) for name, v in zip(cells.columns, row)} for row in cells.rows]


def read_header(path):
    """The column names of a dem2d CSV, in file order."""
    with open(path) as f:
        for line in f:
            if not line.startswith("#") and line.strip():
                return [name.strip() for name in next(csv.reader([line]))]
    return []
