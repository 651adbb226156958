"""The reproduction study's figures: the analogues of the paper's Figures 4, 5-8, 9 and 10 for one
configuration, each curve the seed mean with the band from the lowest to the highest seed (gnuplot
scripts in validation/study/figures/, rendered with the report preamble of reports/make_report.py).
Standard library + gnuplot."""

import statistics
from pathlib import Path

from reports import make_report  # gnuplot with the report preamble
from validation.claims import curves as pc  # B(W), interpolation and the matrix's names

HERE = Path(__file__).resolve().parent
FIGURES = HERE / "figures"
# how breakage_band.gp codes the curves (the captions say it)
BREAKAGE_CODING = ("One column per grain type; top: B, bottom: B - 1 on a log axis. Blue: constant stress, vermillion: constant "
                   "volume; solid: dense, dashed: loose; shaded: the lowest to the highest seed.")


def grid_band(curves, n=60):
    """mean, min, max over curves (x, y) on a common x grid up to the smallest final x."""
    hi = min(c[0][-1] for c in curves)
    lo = max(c[0][0] for c in curves)
    if not hi > lo:
        return []
    out = []
    for k in range(n + 1):
        x = lo + (hi - lo) * k / n
        ys = [pc.interp(cx, cy, x) for cx, cy in curves]
        out.append((x, statistics.fmean(ys), min(ys), max(ys)))
    return out


def write_band(path, rows, header):
    with open(path, "w") as f:
        f.write(f"# {header}\n")
        for r in rows:
            f.write(",".join(f"{v:.8g}" for v in r) + "\n")


def role_runs(groups, config, role):
    return [runs[role] for (c, _), runs in sorted(groups.items()) if c == config and role in runs]


def breakage_figure(groups, config, folder, roles):
    folder.mkdir(parents=True, exist_ok=True)
    series = []
    for role in roles:
        runs = role_runs(groups, config, role)
        rows = grid_band([pc.curve(r) for r in runs]) if runs else []
        if rows:
            write_band(folder / f"{role}.csv", rows, "sliding_work_per_area_J_m2,B_mean,B_min,B_max (over seeds)")
            series.append(role)
    (folder / "series.txt").write_text(" ".join(series) + "\n")
    return bool(series)


def montage_figure(groups, config, folder, bc, damage):
    folder.mkdir(parents=True, exist_ok=True)
    series = []
    for grain in pc.GRAINS:
        for state in pc.STATES:
            role = f"{grain}_{state}_{bc}_{damage}"
            runs = role_runs(groups, config, role)
            if not runs:
                continue
            x = lambda r: [v * 1e3 for v in r.shear_displacement()]  # noqa: E731
            third = (lambda r: [v * 1e3 for v in r.dilation()]) if bc == "cs" else (lambda r: r.floor_normal_force())  # noqa: E731
            write_band(folder / f"{role}_shear.csv", grid_band([(x(r), r.shear_force()) for r in runs]), "shear_mm,mean,min,max")
            write_band(folder / f"{role}_third.csv", grid_band([(x(r), third(r)) for r in runs]), "shear_mm,mean,min,max")
            layers = []
            for k in range(min(len(r.layers) for r in runs)):
                y = statistics.fmean(0.5 * (r.layers[k]["y_low_m"] + r.layers[k]["y_high_m"]) for r in runs) * 1e3
                dx = [r.layers[k]["mean_dx_m"] * 1e3 for r in runs]
                rot = [r.layers[k]["mean_rotation_rad"] for r in runs]
                layers.append((y, statistics.fmean(dx), min(dx), max(dx), statistics.fmean(rot), min(rot), max(rot)))
            write_band(folder / f"{role}_layers.csv", layers, "layer_mid_mm,dx_mean_mm,dx_min,dx_max,rot_mean_rad,rot_min,rot_max")
            series.append(role)
    (folder / "series.txt").write_text(" ".join(series) + "\n")
    (folder / "mode.txt").write_text(bc + "\n")
    return bool(series)


def render(figs, report):
    out = report / "figures"
    out.mkdir(exist_ok=True)
    done = []
    for fid, title, caption, script, data in figs:
        png = (out / f"{fid}.png").resolve()
        make_report.render_figure({"id": fid, "script": str(script), "data": str(data.relative_to(report))}, report.resolve(), png)
        done.append((fid, title, caption))
    return done


def paper_figures(groups, config, report):
    """Writes the band data under REPORT/data and renders the figures: [(id, title, caption)]."""
    data = report / "data"
    figs = []
    damage_roles = [f"{g}_{s}_{b}_damage" for g in pc.GRAINS for s in pc.STATES for b in pc.BCS]
    if breakage_figure(groups, config, data / "fig4", damage_roles):
        figs.append(("fig4", "Breakage factor vs sliding work per unit area (cf. Figure 4)",
                     "Every damage case of the configuration: B (paper D50) against the Eq. 2 sliding work per unit area. " + BREAKAGE_CODING,
                     FIGURES / "breakage_band.gp", data / "fig4"))
    for bc in pc.BCS:
        for damage in ("nodamage", "damage"):
            sub = data / f"montage_{bc}_{damage}"
            if montage_figure(groups, config, sub, bc, damage):
                n = {"cs": 5, "cv": 7}[bc] + (damage == "damage")
                figs.append((f"fig{n}", f"{'Constant stress' if bc == 'cs' else 'Constant volume'}, {'with' if damage == 'damage' else 'without'} damage (cf. Figure {n})",
                             "Shear force and " + ("dilation" if bc == "cs" else "normal force") + " vs shear displacement; mean displacement and rotation per layer at the end.",
                             FIGURES / "montage_band.gp", sub))
    if breakage_figure(groups, config, data / "fig9", [f"{g}_{s}_{b}_damage" for g in ("C3", "C4", "C5A") for s in pc.STATES for b in pc.BCS]):
        figs.append(("fig9", "Breakage by cluster type (cf. Figure 9)", "C3, C4 and C5A: the paper's claim is that the more angular C5A breaks more at equal work. " + BREAKAGE_CODING,
                     FIGURES / "breakage_band.gp", data / "fig9"))
    if breakage_figure(groups, config, data / "fig10", [f"{g}_dense_{b}_damage" for g in pc.GRAINS for b in pc.BCS]):
        figs.append(("fig10", "Dense media: breakage at a decreasing rate? (cf. Figure 10)", "Dense samples. " + BREAKAGE_CODING,
                     FIGURES / "breakage_band.gp", data / "fig10"))
    return render(figs, report)
