"""The interface shear test's figures and their data (shear_report.py adds them to a report): the
montages of the paper's Figures 5-8, breakage against work (Figures 4, 9, 10), the W0 sweep, the
breakage rate against angularity, pictures of the medium and of the force chains, the per-case tables.
Standard library only (gnuplot draws the figures: reports/figures/*.gp).
"""

import csv
import json
import math
import statistics
import subprocess
from pathlib import Path

from validation.claims import curves
from validation.shear import break_map, make_scenes, shear_micromechanics
from validation.shear.shear_metrics import RATIO_FLOOR, load_runs, read_csv, read_meta, shear_cases, stresses

REPO = Path(__file__).resolve().parents[2]
# line-width classes of the force-chain pictures: |F| / the figure's largest |F| up to each bound
FORCE_CLASSES = (0.1, 0.25, 0.5, 1.0)


def montage_data(runs, out):
    """Per (boundary condition, damage) montage data in the style of the paper's Figures 5-8."""
    figs = []
    for bc in ("cs", "cv"):
        for damage in ("nodamage", "damage"):
            folder = out / f"montage_{bc}_{damage}"
            folder.mkdir(parents=True, exist_ok=True)
            series, areas = [], set()
            for grain in make_scenes.TYPES:
                for state in ("loose", "dense"):
                    r = runs.get(f"{grain}_{state}_{bc}_{damage}")
                    if not r:
                        continue
                    third = r.dilation() if bc == "cs" else r.floor_normal_force()
                    st = stresses(r)
                    with open(folder / f"{grain}_{state}.csv", "w") as f:
                        f.write(f"# width_m = {st['width_m']!r}, thickness_m = {st['thickness_m']!r}\n")
                        f.write("# shear_displacement_m,shear_force_N,dilation_m_or_normal_force_N,shear_stress_kPa,stress_ratio_tau_sigma_n\n")
                        for x, s, t, tau, q in zip(r.shear_displacement(), r.shear_force(), third, st["tau_kPa"], st["ratio"]):
                            f.write(f"{x},{s},{t},{tau},{q}\n")
                    areas.add(st["width_m"] * st["thickness_m"])
                    with open(folder / f"{grain}_{state}_layers.csv", "w") as f:
                        f.write("# layer_mid_m,mean_dx_m,mean_rotation_rad\n")
                        for row in r.layers:
                            f.write(f"{0.5 * (row['y_low_m'] + row['y_high_m'])},{row['mean_dx_m']},{row['mean_rotation_rad']}\n")
                    series.append(f"{grain}_{state}")
            if series:
                (folder / "series.txt").write_text(" ".join(series) + "\n")
                (folder / "mode.txt").write_text(bc + "\n")
                if len(areas) != 1:
                    raise ValueError(f"montage {bc}_{damage}: the runs have different cross sections {sorted(areas)} m^2: no common stress axis")
                (folder / "kPa_per_N.txt").write_text(f"{1e-3 / areas.pop()!r}\n")  # the stress axis beside the force axis
                figs.append((bc, damage, folder))
    return figs


def write_breakage_curve(path, run, positive_work_only=False):
    """B against the sliding work per unit area of one run, for a figure (validation/claims/curves.py)."""
    with open(path, "w") as f:
        f.write("# sliding_work_per_area_J_m2,breakage_factor_paper_d50\n")
        for w, b in zip(*curves.curve(run)):
            if w > 0 or not positive_work_only:
                f.write(f"{w},{b}\n")


def breakage_data(runs, out):
    folder = out / "breakage_vs_work"
    folder.mkdir(parents=True, exist_ok=True)
    series = []
    for name, r in shear_cases(runs).items():
        if not r.factors["damage"]:
            continue
        write_breakage_curve(folder / f"{name}.csv", r)
        series.append(name)
    (folder / "series.txt").write_text(" ".join(series) + "\n")
    return folder


def w0_sweep(ck, runs_dir, out, report):
    """Item 2 of the validation issue: how breakage follows W0 (C5A dense, quick geometry)."""
    runs = {n: r for n, r in load_runs(runs_dir).items() if "_W0_" in n}
    if not runs:
        return
    folder = out / "w0_sweep"
    folder.mkdir(parents=True, exist_ok=True)
    for name, r in runs.items():
        write_breakage_curve(folder / f"{name}.csv", r, positive_work_only=True)  # a log axis
    (folder / "series.txt").write_text(" ".join(sorted(runs)) + "\n")
    for bc in ("cs", "cv"):
        finals = sorted((float(n.split("_W0_")[1]), r.column("breakage_factor_paper_d50")[-1]) for n, r in runs.items() if f"_{bc}_" in n)
        if len(finals) < 2:
            continue
        rise = max(b1 - b0 for (_, b0), (_, b1) in zip(finals, finals[1:]))
        ck.at_most(f"w0.{bc}", "breakage_follows_W0", f"C5A dense {bc.upper()}: largest rise of the final B from one W0 to the next larger",
                   rise, 0.0, "-", "Eq. 1: a disc breaks when W_i >= W0 V_i, so a larger W0 breaks fewer discs for the same sliding work",
                   "a larger W0 never gives more breakage (a granular run is chaotic, so this is a trend over a decade, not a law per run)",
                   notes="final B: " + ", ".join(f"W0 {w:.0e}: {b:.4f}" for w, b in finals))
    ck.figure("shear.w0", "w0_sweep", "W0 calibration: breakage factor vs sliding work for W0 = 1e6 .. 1e8 J/m^3",
              "C5A dense sample (quick geometry): constant stress (left) and constant volume (right), one colour per W0; top: B, bottom: "
              "B - 1 on a log axis. The work axis (log) starts at half the work of the first break of any run: below it every curve is flat "
              "on B = 1. The paper chose W0 = 1e7 J/m^3 by matching laboratory breakage (Zeghal, Hoteit), which is not in the text; this "
              "shows how the breakage rate follows W0.",
              "reports/figures/w0_sweep.gp", str(folder.relative_to(report)))


def medium_pictures(runs, out, grain="C5A", state="dense", bc="cs"):
    """Data for the pictures of the medium: x, y, r, colour (cluster: 1..6, free: 7), dx since the start."""
    after = {d: runs.get(f"{grain}_{state}_{bc}_{d}") for d in ("nodamage", "damage")}
    if not all(after.values()):
        return None
    folder = out / "medium"
    folder.mkdir(parents=True, exist_ok=True)
    prep = after["damage"].folder.parent / f"{grain}_{state}" / "state_final.csv"
    width = float(read_meta(prep)["periodic_width_m"])
    start = {int(d["id"]): d for d in read_csv(prep)}

    def write(name, discs):
        with open(folder / name, "w") as f:
            f.write("# x_m,y_m,radius_m,colour,dx_m\n")
            for d in discs:
                s0 = start[int(d["id"])]
                colour = 7 if d["cluster"] < 0 else int(d["cluster"]) % 6 + 1
                dx = d["x"] + d["x_image"] * width - s0["x"] - s0["x_image"] * width
                f.write(f"{d['x']},{d['y']},{d['radius']},{colour},{dx}\n")

    write("before.csv", start.values())
    for dmg, run in after.items():
        write(f"after_{dmg}.csv", read_csv(run.folder / "state_final.csv"))
    return folder


def force_chain_pictures(runs, out, grain="C5A", state="dense"):
    """Data for the force-chain pictures (the medium's grains, after the shear with damage at constant
    stress and at constant volume):
    per panel discs.csv (x, y, radius), and one line per contact, wall contact and bond from the final
    contacts file: from the centre of id_i to the centre of id_j (its periodic image nearest to id_i)
    or, for a wall contact, to the contact point; |F| = sqrt(fn^2 + ft^2) and its width class
    (FORCE_CLASSES of the largest |F| of both panels, in largest_force_N.txt)."""
    after = {bc: runs.get(f"{grain}_{state}_{bc}_damage") for bc in ("cs", "cv")}
    if not all(after.values()) or not all((r.folder / "contacts_final.csv").exists() for r in after.values()):
        return None
    folder = out / "force_chains"
    folder.mkdir(parents=True, exist_ok=True)
    lines = {}
    for dmg, run in after.items():
        discs = read_csv(run.folder / "state_final.csv")
        width = float(read_meta(run.folder / "state_final.csv")["periodic_width_m"])
        centre = {int(d["id"]): (d["x"], d["y"]) for d in discs}
        with open(folder / f"{dmg}_discs.csv", "w") as f:
            f.write("# x_m,y_m,radius_m\n")
            for d in discs:
                f.write(f"{d['x']},{d['y']},{d['radius']}\n")
        rows = []
        for c in read_csv(run.folder / "contacts_final.csv"):
            if c["kind"] not in ("contact", "bond", "wall"):
                continue
            x0, y0 = centre[int(c["id_i"])]
            x1, y1 = (c["x"], c["y"]) if c["kind"] == "wall" else centre[int(c["id_j"])]
            dx = x1 - x0 - width * round((x1 - x0) / width)  # the nearest periodic image
            rows.append((c["kind"], x0, y0, dx, y1 - y0, math.hypot(c["fn"], c["ft"] if c["ft"] != "" else 0.0)))
        lines[dmg] = rows
    largest = max((r[5] for rows in lines.values() for r in rows), default=0.0) or 1.0
    (folder / "largest_force_N.txt").write_text(f"{largest!r}\n")
    for dmg, rows in lines.items():
        for kind in ("contact", "bond", "wall"):
            with open(folder / f"{dmg}_{kind}s.csv", "w") as f:
                f.write("# x_m,y_m,dx_m,dy_m,force_N,width_class\n")
                for k, x0, y0, dx, dy, force in rows:
                    if k == kind:
                        cls = next(i + 1 for i, b in enumerate(FORCE_CLASSES) if force <= b * largest * (1 + 1e-12))
                        f.write(f"{x0},{y0},{dx},{dy},{force},{cls}\n")
    return folder


def write_case_table(runs, out, prep_rows):
    with open(out / "cases.csv", "w") as f:
        f.write("case,discs,peak_shear_N,peak_shear_kPa,ratio_at_peak_shear,peak_ratio,steady_shear_N,steady_shear_kPa,steady_ratio,"
                "peak_normal_N,peak_normal_kPa,final_dilation_m,final_B_paper_d50,sliding_work_per_area_J_m2,max_energy_residual,cpu_s,wall_s\n")
        for name, r in shear_cases(runs).items():
            b = r.column("breakage_factor_paper_d50")[-1] if r.has("breakage_factor_paper_d50") else 1.0
            st = stresses(r)
            f.write(f"{name},{r.summary['discs']},{r.peak_shear_force():.5g},{st['peak_tau_kPa']:.5g},{st['ratio_at_peak']:.4g},{st['peak_ratio']:.4g},"
                    f"{r.steady_mean(r.shear_force()):.5g},{st['steady_tau_kPa']:.5g},{st['steady_ratio']:.4g},"
                    f"{r.peak_normal_force():.5g},{st['peak_sigma_kPa']:.5g},"
                    f"{r.dilation()[-1]:.5g},{b:.5g},{r.column('sliding_work_per_area_J_m2')[-1]:.5g},{r.max_abs_energy_residual():.3g},"
                    f"{r.summary['cpu_s']:.3g},{r.summary['wall_s']:.3g}\n")
    with open(out / "samples.csv", "w") as f:
        f.write("grains,state,height_m,solid_fraction,time_to_rest_s,cpu_s\n")
        for row in prep_rows:
            f.write(",".join(f"{v:.5g}" if isinstance(v, float) else str(v) for v in row) + "\n")


def angularity_vs_breakage(ck, runs, out, report, dem2d):
    """Validation issue item 3: each type's breakage rate against its Lees angularity (ours and the paper's)."""
    if not dem2d:
        return
    types = json.loads(subprocess.run([dem2d, "clusters", "--json"], capture_output=True, text=True, check=True).stdout)["catalogue"]
    ours = {t["type"]: t["lees_angularity"] for t in types}
    with open(REPO / "reference_data" / "angularity_lees.csv") as f:
        paper = {r[0]: float(r[1]) for r in csv.reader(line for line in f if not line.startswith("#")) if r and r[0] in ours}
    rows = []
    for grain in ("C3", "C4", "C5A"):
        rates = []
        for name, r in shear_cases(runs).items():
            if r.factors["grain"] == grain and r.factors["damage"]:
                w, b = r.column("sliding_work_per_area_J_m2")[-1], r.column("breakage_factor_paper_d50")[-1]
                if w > 0:
                    rates.append((b - 1) / w)
        if rates:
            rate = statistics.fmean(rates)
            rows.append((grain, ours[grain], paper.get(grain, float("nan")), rate))
            ck.info(f"angularity.{grain}", "breakage_rate", f"{grain}: mean breakage rate (B - 1) / W over its damage runs (Lees angularity: ours {ours[grain]:.0f}, paper {paper.get(grain, float('nan')):.0f})",
                    rate, "m^2/J", f"{len(rates)} runs")
    if not rows:
        return
    folder = out / "angularity"
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "angularity_breakage.csv", "w") as f:
        f.write("# grain,angularity_ours,angularity_paper,breakage_rate_m2_J\n")
        for g, a, p, r in rows:
            f.write(f"{g},{a},{p},{r}\n")
    ck.figure("shear.angularity", "angularity_vs_breakage", "Breakage rate against Lees' angularity (cf. paper Figure 9)",
              "Mean breakage rate (B - 1) / W at the end of each damage run (W: sliding work per unit area) of C3, C4 and C5A, against "
              "our Lees angularity (rounded-outline convention) and the paper's 513, 532, 702. The paper's claim: the more angular C5A "
              "breaks more.", "reports/figures/angularity_vs_breakage.gp", str(folder.relative_to(report)))


def register(ck, runs, out, report, prep_rows, w0_runs=None, dem2d=None):
    """Writes every figure's data under `out` and registers the figure with the checks `ck`."""
    write_case_table(runs, out, prep_rows)
    for bc, damage, folder in montage_data(runs, out):
        what = "constant normal stress" if bc == "cs" else "constant volume"
        ck.figure(f"shear.{bc}_{damage}", "montage", f"{what}, {'with' if damage == 'damage' else 'without'} damage (cf. paper Figure {({'cs': 5, 'cv': 7}[bc] + (damage == 'damage'))})",
                  "Shear force vs shear displacement (right axis: the shear stress tau = force / (periodic width x thickness), kPa), "
                  "the stress ratio tau/sigma_n (shear over normal force on the surface; left out where the normal force is below "
                  f"{RATIO_FLOOR:g} x the run's peak), {'dilation of the top' if bc == 'cs' else 'normal force on the surface (right axis: sigma_n, kPa)'} "
                  "vs shear displacement, and the mean horizontal displacement and mean rotation of the discs in each of 10 layers at the end. "
                  "Dashed: loose, solid: dense.",
                  "reports/figures/shear_montage.gp", str(folder.relative_to(report)))
    if w0_runs:
        w0_sweep(ck, w0_runs, out, report)
    angularity_vs_breakage(ck, runs, out, report, dem2d)
    folder = medium_pictures(runs, out)
    if folder:
        ck.figure("shear.medium", "medium", "The medium before and after the shear (cf. paper Figure 3): C5A dense, constant stress",
                  "Every disc as a circle. Top: the prepared dense sample coloured by cluster, and after the shear without damage. "
                  "Bottom: after the shear with damage (W0 = 1e7 J/m^3; free discs grey), and the same coloured by the horizontal "
                  "displacement since the start: the shear zone is where the colour changes.",
                  "reports/figures/shear_medium.gp", str(folder.relative_to(report)))
    folder = force_chain_pictures(runs, out)
    if folder:
        ck.figure("shear.force_chains", "force_chains", "Force chains after the shear: C5A dense with damage, constant stress and constant volume",
                  "The discs (grey) and a line per contact between the two disc centres (vermillion; a wall contact to its contact point), "
                  "per bond (blue), from the final contacts file (contacts_final.csv); the line width grows with |F| = sqrt(fn^2 + ft^2) "
                  f"in four classes (up to {', '.join(f'{b:g}' for b in FORCE_CLASSES)} x the largest |F| of both pictures). The chains carry the "
                  "platen's load and the shear from the glued top discs down to the sawtooth.",
                  "reports/figures/shear_force_chains.gp", str(folder.relative_to(report)))
    for bc, folder, counts in break_map.break_map_data(runs, out):
        what = "constant stress" if bc == "cs" else "constant volume"
        times = (folder / "state_times.txt").read_text().split()
        ck.figure(f"shear.break_map_{bc}", "break_map", f"Where and when discs broke: the dense samples with damage, {what}",
                  "One column per grain type. Top: the bed at the end (every disc grey) and each break (breakage_events.csv) at the position "
                  "of its disc when it broke, coloured by the shear displacement then; the position is interpolated in time between the disc "
                  f"states that bracket the break (the start, t = {', '.join(times) or '-'} s and the end: validation/shear/break_map.py). "
                  "Bottom: the height of each break against the shear displacement. The sawtooth is at y = 0. Breaks: "
                  + ", ".join(f"{g} {n}" for g, n in counts.items()) + ".",
                  "reports/figures/shear_break_map.gp", str(folder.relative_to(report)))
    if dem2d:  # q/p, coordination, fabric, shear-zone thickness (docs/micromechanics.md)
        shear_micromechanics.add_micromechanics(ck, runs, out, report, dem2d)
    folder = breakage_data(runs, out)
    ck.figure("shear.breakage", "breakage_vs_work", "Breakage factor vs sliding work per unit area (cf. paper Figure 4)",
              "The paper's breakage factor B = D50i / D50f (mass-weighted mean of minimum caliper widths) against the Eq. 2 sliding work "
              "per unit area, for every damage case (W0 = 1e7 J/m^3), one column per grain type; top: B, bottom: B - 1 on a log axis (a run "
              "that breaks a few discs, as under constant stress, lies flat on B = 1 above and shows below). Blue: constant stress, "
              "vermillion: constant volume; solid: dense, dashed: loose.",
              "reports/figures/breakage_vs_work.gp", str(folder.relative_to(report)))
