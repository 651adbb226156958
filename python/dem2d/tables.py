"""Reading dem2d's CSV files: comment lines, '# key = value' metadata, typed columns.

Standard library only (the validation scripts run without numpy). A value that parses as a float is a
float; any other value (a contact's `kind`, say) stays a string, so files with new or textual columns
are read without change here.
"""

import csv
import re

_META = re.compile(r"#\s*(.+?)\s*=\s*(.+)$")


def _value(text):
    try:
        return float(text)
    except ValueError:
        return text.strip()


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
    with open(path) as f:
        reader = csv.DictReader(line for line in f if not line.startswith("#"))
        if reader.fieldnames:
            reader.fieldnames = [name.strip() for name in reader.fieldnames]
        return [{k: _value(v) for k, v in r.items()} for r in reader]


def read_header(path):
    """The column names of a dem2d CSV, in file order."""
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                return [name.strip() for name in next(csv.reader([line]))]
    return []
