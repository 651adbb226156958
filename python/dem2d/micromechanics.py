"""The micromechanical measures of a run (docs/micromechanics.md), as arrays.

    from dem2d import load_run
    from dem2d.micromechanics import sample_stress, layer_series, layer_count
    run = load_run("out")
    s = sample_stress(run)              # {"xx", "xy", "yx", "yy", "kinetic_xx", ..., "p", "q", "q_over_p"}
    z = layer_series(run, "coordination")    # numpy array [row, layer] of timeseries.csv's layer<k>_coordination
    s9 = layer_stress(run)              # the same dict as sample_stress, each array [row, layer]
    f = cg_fields(run, "final")         # a Table of cg/cg_final.csv (dem2d cg RUN --width W --cells NX,NY)
    y, vx = cg_profile(f, "velocity_x_m_s")   # the field averaged over x, per row of cells

Compression positive; p = (xx + yy)/2, q = sqrt(((xx - yy)/2)^2 + ((xy + yx)/2)^2) (2D). The
columns themselves are in run.timeseries and run.layers; these functions only gather them.
"""

import re

import numpy as np

_LAYER = re.compile(r"^layer(?P<k>[0-9]+)_(?P<name>.+)$")


def layer_count(run):
    """How many layer bands timeseries.csv has per-layer columns for (0 without [output] layers)."""
    ks = [int(m.group("k")) for m in map(_LAYER.match, run.timeseries_table.columns) if m]
    return max(ks) + 1 if ks else 0


def layer_series(run, name):
    """timeseries.csv's layer<k>_<name> columns as one array [row, layer] (k = 0 the bottom band)."""
    n = layer_count(run)
    if n == 0:
        raise KeyError(f"{run.folder}: timeseries.csv has no per-layer columns (the scene has no [output] layers)")
    table = run.timeseries_table
    return np.column_stack([table[f"layer{k}_{name}"] for k in range(n)])


def invariants(xx, xy, yx, yy):
    """p, q and q/p (0 where p = 0) of 2D stress components (compression positive)."""
    xx, xy, yx, yy = (np.asarray(v, dtype=float) for v in (xx, xy, yx, yy))
    p = 0.5 * (xx + yy)
    q = np.sqrt((0.5 * (xx - yy)) ** 2 + (0.5 * (xy + yx)) ** 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(p != 0, q / np.where(p != 0, p, 1.0), 0.0)
    return p, q, ratio


def sample_stress(run):
    """The whole sample's Love-Weber stress of every row: the total components xx, xy, yx, yy, the
    kinetic part kinetic_xx, kinetic_xy, kinetic_yy, the contact part contact_xx ... (total - kinetic),
    and p, q, q_over_p, in Pa (q_over_p: -)."""
    ts = run.timeseries
    out = {c: ts[f"stress_{c}_Pa"] for c in ("xx", "xy", "yx", "yy")}
    out.update({f"kinetic_{c}": ts[f"stress_kinetic_{c}_Pa"] for c in ("xx", "xy", "yy")})
    out["kinetic_yx"] = out["kinetic_xy"]
    out.update({f"contact_{c}": out[c] - out[f"kinetic_{c}"] for c in ("xx", "xy", "yx", "yy")})
    out["p"], out["q"], out["q_over_p"] = invariants(out["xx"], out["xy"], out["yx"], out["yy"])
    return out


def layer_stress(run):
    """Per band, every row: xx, xy, yx, yy (total), p, q, q_over_p, each an array [row, layer]."""
    out = {c: layer_series(run, f"stress_{c}_Pa") for c in ("xx", "xy", "yx", "yy")}
    out["p"], out["q"], out["q_over_p"] = invariants(out["xx"], out["xy"], out["yx"], out["yy"])
    return out


def cg_fields(run, suffix="final", folder="cg"):
    """The Table of <run>/<folder>/cg_<suffix>.csv that `dem2d cg` wrote (None if absent)."""
    return run.table(f"{folder}/cg_{suffix}.csv")


def cg_profile(table, name, weight=None):
    """A coarse-grained field averaged over x, per row of cells: (y of the rows, values), numpy arrays.
    With weight (a column name, e.g. density_kg_m3) the average is weighted by it (0 where it is 0)."""
    y = np.asarray(table["y_m"])
    v = np.asarray(table[name])
    w = np.ones_like(v) if weight is None else np.asarray(table[weight])
    rows = np.unique(y)
    out = np.zeros(len(rows))
    for k, yk in enumerate(rows):
        sel = y == yk
        total = w[sel].sum()
        out[k] = (v[sel] * w[sel]).sum() / total if total > 0 else 0.0
    return rows, out
