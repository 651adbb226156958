"""Where and when discs broke in the dense damage runs (constant stress and constant volume): the data of
the break maps (reports/figures/shear_break_map.gp), one figure per boundary condition, one column per
grain type.

Each row of a run's breakage_events.csv gives the disc, the step and the time of a break, not where the
disc was. Its position is interpolated linearly in time between the two disc states that bracket the
break: the run's start (its preparation's state_final.csv, time 0), its state_t<time>.csv files and
state_final.csv; x through the periodic images (x + x_image w), then wrapped into [0, w). The error is
at most the disc's travel between two states (the quick profile writes them at 1/3 and 2/3 of the run);
the state times are in the caption. The shear displacement at a break is the floor's floor_dx_m of
timeseries.csv, interpolated at the break's time. Standard library only.
"""

import bisect

from validation.shear import make_scenes
from validation.shear.shear_metrics import read_csv, read_meta


def _interp(xs, ys, x):
    k = bisect.bisect_left(xs, x)
    if k <= 0:
        return ys[0]
    if k >= len(xs):
        return ys[-1]
    f = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
    return ys[k - 1] + f * (ys[k] - ys[k - 1])


def states_in_time(run, preparation):
    """[(time s, {id: (x unwrapped, y)})]: the run's start (its preparation's final state) and its states, in time."""
    start = run.folder.parent / preparation / "state_final.csv"
    width = float(read_meta(start)["periodic_width_m"])
    out = []
    for path, t in [(start, 0.0)] + [(p, None) for p in sorted(run.folder.glob("state_*.csv"))]:
        t = float(read_meta(path)["time_s"]) if t is None else t
        out.append((t, {int(d["id"]): (d["x"] + d["x_image"] * width, d["y"]) for d in read_csv(path)}))
    return sorted(out, key=lambda s: s[0]), width


def break_positions(run, preparation):
    """[(x m in [0, w), y m, shear displacement m, time s)] of every break of the run, and the width w."""
    states, width = states_in_time(run, preparation)
    times = [t for t, _ in states]
    ts, dx = run.column("time_s"), run.shear_displacement()
    out = []
    events = run.folder / "breakage_events.csv"
    for e in read_csv(events) if events.exists() else []:
        t, disc = e["time_s"], int(e["disc_id"])
        k = min(max(bisect.bisect_left(times, t), 1), len(states) - 1)
        (t0, a), (t1, b) = states[k - 1], states[k]
        f = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
        x = a[disc][0] + f * (b[disc][0] - a[disc][0])
        y = a[disc][1] + f * (b[disc][1] - a[disc][1])
        out.append((x % width, y, _interp(ts, dx, t), t))
    return out, width


def break_map_data(runs, out):
    """Per boundary condition with damage runs: out/break_map_<bc>/ with, per grain type of the dense damage
    runs, <grain>_discs.csv (the final state: x, y, radius) and <grain>_breaks.csv (x, y, shear displacement,
    time of each break), series.txt (the grains), width_m.txt, shear_m.txt (the largest shear displacement)
    and state_times.txt. Returns [(bc, folder, {grain: breaks})]."""
    figs = []
    for bc in ("cs", "cv"):
        mine = [(g, runs[f"{g}_dense_{bc}_damage"]) for g in make_scenes.TYPES if f"{g}_dense_{bc}_damage" in runs]
        if not mine:
            continue
        folder = out / f"break_map_{bc}"
        folder.mkdir(parents=True, exist_ok=True)
        counts, shear, times = {}, 0.0, set()
        for grain, run in mine:
            breaks, width = break_positions(run, (run.factors or {}).get("preparation", f"{grain}_dense"))
            counts[grain] = len(breaks)
            shear = max(shear, max(run.shear_displacement()))
            times |= {round(float(read_meta(p)["time_s"]), 9) for p in run.folder.glob("state_t*.csv")}
            with open(folder / f"{grain}_discs.csv", "w") as f:
                f.write("# x_m,y_m,radius_m (state_final.csv)\n")
                for d in read_csv(run.folder / "state_final.csv"):
                    f.write(f"{d['x']},{d['y']},{d['radius']}\n")
            with open(folder / f"{grain}_breaks.csv", "w") as f:
                f.write("# x_m,y_m,shear_displacement_m,time_s (positions interpolated between states: validation/shear/break_map.py)\n")
                for row in breaks:
                    f.write(",".join(repr(v) for v in row) + "\n")
        (folder / "series.txt").write_text(" ".join(g for g, _ in mine) + "\n")
        (folder / "width_m.txt").write_text(f"{width!r}\n")
        (folder / "shear_m.txt").write_text(f"{shear!r}\n")
        (folder / "state_times.txt").write_text(" ".join(f"{t:g}" for t in sorted(times)) + "\n")
        figs.append((bc, folder, counts))
    return figs
