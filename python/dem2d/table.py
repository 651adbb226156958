"""A CSV file of a run as typed numpy columns: `table["x"]` is a float array, `table["id"]` an integer one.

How a column is typed (by its name and cells, so a file that gains columns needs no change here):
  - the identifiers and indices in INTEGER_COLUMNS: an int64 array, an empty cell as -1 (the files'
    own "none": a wall contact's id_j, a free disc's cluster);
  - the names in TEXT_COLUMNS, and any column with a cell that is not a number: an array of str;
  - every other column: a float64 array, an empty cell as NaN.
"""

from . import tables

INTEGER_COLUMNS = frozenset({"step", "id", "id_i", "id_j", "disc_id", "cluster", "layer", "feature", "slot", "x_image"})
TEXT_COLUMNS = frozenset({"kind", "wall", "criterion", "cluster_type"})
MISSING_INTEGER = -1


def _integers(values):
    out = []
    for v in values:
        if not v:
            out.append(MISSING_INTEGER)
            continue
        try:
            out.append(int(v))
        except ValueError:
            return None
    return out


def _floats(values):
    out = []
    for v in values:
        if not v:
            out.append(float("nan"))
            continue
        try:
            out.append(float(v))
        except ValueError:
            return None
    return out


def column_array(name, values):
    """The numpy array of a column `name` with the cells `values` (strings), typed as the module says."""
    import numpy  # only here: the standard-library readers (dem2d.tables) do not need it
    if name not in TEXT_COLUMNS:
        if name in INTEGER_COLUMNS:
            ints = _integers(values)
            if ints is not None:
                return numpy.array(ints, dtype=numpy.int64)
        floats = _floats(values)
        if floats is not None:
            return numpy.array(floats, dtype=float)
    return numpy.array(values, dtype=str)


class Table:
    """One dem2d CSV file: `columns` (names in file order), `meta` ('# key = value' lines, strings),
    `table[name]` (a numpy array, typed as the module says), `len(table)` (rows), `table.rows()` (list
    of dicts, the standard-library reader's), `table.select(mask)` (the rows where a boolean array or
    an index array says, as a Table), `table.arrays()` ({name: array}).

    Table(path, keep={"kind": {"contact", "wall"}}) reads only the rows whose cells are among those values.
    """

    def __init__(self, path, keep=None, _cells=None):
        cells = _cells or tables.read_cells(path)
        if keep:
            where = {cells.columns.index(k): allowed for k, allowed in keep.items() if k in cells.columns}
            chosen = [k for k, row in enumerate(cells.rows) if all(row[c] in allowed for c, allowed in where.items())]
            cells = cells._replace(rows=[cells.rows[k] for k in chosen], lines=[cells.lines[k] for k in chosen])
        self.path = path
        self.meta = cells.meta
        self.columns = cells.columns
        self._cells = cells
        self._arrays = {}

    def __len__(self):
        return len(self._cells.rows)

    def __contains__(self, name):
        return name in self.columns

    def __getitem__(self, name):
        if name not in self.columns:
            raise KeyError(f"{self.path}: no column '{name}' (columns: {', '.join(self.columns)})")
        if name not in self._arrays:
            k = self.columns.index(name)
            self._arrays[name] = column_array(name, [row[k] for row in self._cells.rows])
        return self._arrays[name]

    def arrays(self):
        return {name: self[name] for name in self.columns}

    def select(self, mask):
        """The rows where `mask` (a boolean array of len(self) rows, or row indices) says, as a Table."""
        import numpy
        index = numpy.arange(len(self))[numpy.asarray(mask)]
        cells = self._cells._replace(rows=[self._cells.rows[k] for k in index], lines=[self._cells.lines[k] for k in index])
        return Table(self.path, _cells=cells)

    def rows(self):
        return [{name: tables._value(v) for name, v in zip(self.columns, row)} for row in self._cells.rows]

    def __repr__(self):
        return f"Table({self.path}, {len(self)} rows, columns {self.columns})"
