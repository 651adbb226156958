"""A CSV file of a run as columns: `table["x"]` is a numpy array (strings stay a list)."""

from . import tables


class Table:
    """One dem2d CSV file: `columns` (names in file order), `meta` ('# key = value' lines),
    `table[name]` (numpy float array, or a list for a text column), `len(table)` (rows),
    `table.rows()` (list of dicts)."""

    def __init__(self, path):
        self.path = path
        self.meta = tables.read_meta(path)
        self.columns = tables.read_header(path)
        self._rows = tables.read_rows(path)
        self._arrays = {}

    def __len__(self):
        return len(self._rows)

    def __contains__(self, name):
        return name in self.columns

    def __getitem__(self, name):
        if name not in self.columns:
            raise KeyError(f"{self.path}: no column '{name}' (columns: {', '.join(self.columns)})")
        if name not in self._arrays:
            values = [r[name] for r in self._rows]
            if all(isinstance(v, float) for v in values):
                import numpy  # only here: the standard-library readers do not need it
                self._arrays[name] = numpy.array(values, dtype=float)
            else:
                self._arrays[name] = values
        return self._arrays[name]

    def rows(self):
        return self._rows

    def __repr__(self):
        return f"Table({self.path}, {len(self)} rows, columns {self.columns})"
