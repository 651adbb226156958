"""The shear zone of a run, as a continuous thickness (paper section IV: ten layers of equal depth,
the mean displacement of each; a shear zone is where that displacement changes).

The layer velocity profile: each layer's mean horizontal displacement from the written state nearest
to half the run to its end (the steady part of the shear; layers_t<time>.csv, layers_final.csv),
divided by the floor's displacement over the same interval; the floor (y = 0, value 1) and the glued
top (the top of the last layer, value 0) close it. With du_k the change of that profile across the
interval k of height dy_k (floor to the first layer's middle, middle to middle, the last middle to
the top), the thickness is the participation width of the velocity gradient

    w = (sum_k |du_k|)^2 / sum_k (du_k^2 / dy_k)

which is the bed height H for a uniform shear across the bed and h for a band of height h that
carries all of it, and moves continuously in between (no half-layer steps). Reported as w / H.
"""

import math
import re

from validation.shear.shear_metrics import read_csv

_TIMED = re.compile(r"^layers_t([-+0-9.eE]+)\.csv$")


def layer_files(run):
    """{time_s: path} of a run's layer profiles (the final one at the run's end time)."""
    out = {}
    for p in run.folder.glob("layers_t*.csv"):
        m = _TIMED.match(p.name)
        if m:
            out[float(m.group(1))] = p
    final = run.folder / "layers_final.csv"
    if final.exists():
        out[float(run.summary.get("time_s", math.inf))] = final
    return dict(sorted(out.items()))


def velocity_profile(run):
    """(heights, normalised displacement increments) from the floor to the top, or None. A run read
    without its folder (only its final layer profile, run.layers) gives the profile from the start."""
    if getattr(run, "folder", None) is None:
        return _profile(run.layers, None, run.shear_displacement()[-1]) if run.layers else None
    files = layer_files(run)
    if len(files) < 1:
        return None
    times = list(files)
    end = times[-1]
    start = min(times[:-1], key=lambda t: abs(t - 0.5 * end)) if len(times) > 1 else None
    last = read_csv(files[end])
    first = read_csv(files[start]) if start is not None else [dict(r, mean_dx_m=0.0) for r in last]
    x, dx = run.column("time_s"), run.column("floor_dx_m")
    t0 = start if start is not None else 0.0
    floor = _at(x, dx, end) - _at(x, dx, t0)
    return _profile(last, first, floor) if len(first) == len(last) else None


def _profile(last, first, floor):
    if not floor > 0:
        return None
    first = first or [dict(r, mean_dx_m=0.0) for r in last]
    y = [0.0] + [0.5 * (r["y_low_m"] + r["y_high_m"]) for r in last] + [last[-1]["y_high_m"]]
    u = [1.0] + [(b["mean_dx_m"] - a["mean_dx_m"]) / floor for a, b in zip(first, last)] + [0.0]
    return y, u


def _at(xs, ys, x):
    best = min(range(len(xs)), key=lambda k: abs(xs[k] - x))
    return ys[best]


def participation_width(y, u):
    """w / H of a profile u(y) (see the module's docstring); None without a change."""
    du = [u[k] - u[k + 1] for k in range(len(u) - 1)]
    dy = [y[k + 1] - y[k] for k in range(len(y) - 1)]
    num = sum(abs(d) for d in du) ** 2
    den = sum(d * d / h for d, h in zip(du, dy) if h > 0)
    return num / den / y[-1] if den > 0 and y[-1] > 0 else None


def thickness(run):
    """The shear-zone thickness over the bed height (continuous), or None without layer profiles."""
    p = velocity_profile(run)
    return participation_width(*p) if p else None
