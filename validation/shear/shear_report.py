#!/usr/bin/env python3
"""The interface shear test's checks and figures, added to a report's results.json.

    python3 -m validation.shear.shear_report --runs runs/quick --profile quick --report reports/latest \
        [--dem2d build/bin/dem2d]

    (from the repository root, with python/ on PYTHONPATH for the run-folder reader dem2d: the Makefile
    and CTest set it, docs/architecture.md "Outside the solver")

Reads the campaign's run folders (validation/shear/make_scenes.py wrote the scenes, the workflow ran
them), computes the checks of the shear-test issue and the paper comparisons, writes the figure data
under REPORT/shear/ and merges a section, its checks and figures into REPORT/results.json (which
reports/make_report.py then renders). Exit 0 when written and every check passed, 3 when written
with failed checks (they are in the report), 1 when the campaign's outputs are missing. Standard library only.
"""

import argparse
import csv
import json
import math
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from validation.shear import golden, make_scenes, paper_comparisons, report_checks
from validation.shear.report_checks import Checks
from validation.shear.shear_metrics import cross_section, load_runs, read_csv, read_meta, sample_geometry, shear_cases, stress_kPa, stress_ratio

REPO = Path(__file__).resolve().parents[2]
ISSUE = "issue 'interface shear test'"
SECTION = "shear"


# Checks of properties that hold by construction (a fixed boundary, a partition, glued discs, resume
# bit-identity): marked "invariant" in results.json, counted apart from the comparisons in the report.
INVARIANTS = {"top_fixed", "layers_partition", "glued_exact", "resume_bit_identical"}


# tau / sigma_n is left out (NaN) where the normal force is below this fraction of the run's peak normal force
RATIO_FLOOR = 0.05


def stresses(r, root):
    """The run's shear stress tau and normal stress sigma_n (kPa, over periodic width x thickness) and
    tau / sigma_n, per row and as the peak and steady values beside the forces of the tables."""
    width, thickness = cross_section(r, root)
    area = width * thickness
    shear, normal = r.shear_force(), r.floor_normal_force()
    ratio = stress_ratio(shear, normal, RATIO_FLOOR * max(normal))
    k = shear.index(max(shear))
    finite = [v for v in ratio if v == v]
    return {"width_m": width, "thickness_m": thickness, "tau_kPa": stress_kPa(shear, area), "ratio": ratio,
            "peak_tau_kPa": max(shear) / area * 1e-3, "steady_tau_kPa": r.steady_mean(shear) / area * 1e-3,
            "peak_sigma_kPa": max(normal) / area * 1e-3, "ratio_at_peak": shear[k] / normal[k] if normal[k] > 0 else math.nan,
            "peak_ratio": max(finite) if finite else math.nan, "steady_ratio": r.steady_mean(shear) / r.steady_mean(normal)}


def check_preparation(ck, runs, profile):
    p = make_scenes.PROFILES[profile]
    h_tooth = make_scenes.tooth_height(p)
    # the paper's 15 mm for 500 grains in 15 mm, scaled by grains / width at the same solid fraction
    target = 0.015 * (p["grains"] / 500) * (0.015 / p["width_m"])
    rows = []
    for grain in make_scenes.TYPES:
        phi = {}
        for state in ("loose", "dense"):
            name = f"{grain}_{state}"
            if name not in runs:
                continue
            r = runs[name]
            stop = r.summary.get("stop_at_rest", {})
            ck.at_most(name, "at_rest", f"{name}: unbalanced force ratio at the end of consolidation", stop.get("unbalanced_force_ratio", float("inf")),
                       stop.get("max_unbalanced_force_ratio", 1e-3), "-",
                       "at rest: [stop] criterion (solver/observe/rest_criterion.hpp), also kinetic/elastic <= 1e-5 and servo error <= 1 %",
                       f"{ISSUE} check 1: the sample is at rest (reached: {stop.get('reached')})",
                       notes=f"kinetic/elastic {stop.get('kinetic_energy_ratio', float('nan')):.2e}, servo force error {stop.get('servo_force_error', float('nan')):.2e}, "
                             f"after {r.summary['time_s']:.4g} s")
            height, phi[state] = sample_geometry(r.folder / "state_final.csv", p["width_m"], h_tooth)
            rows.append((grain, state, height, phi[state], r.summary["time_s"], r.summary["cpu_s"]))
            if state == "loose" and grain != "Single":  # the issue's check is on clusters; single discs: info
                c = ck.relative(name, "height", f"{name}: height of the consolidated sample", height, target, 0.15, "m",
                                f"paper section IV: about 15 mm after consolidation (500 grains in 15 mm; here scaled to {p['grains']} grains in {p['width_m'] * 1e3:g} mm)",
                                f"{ISSUE} check 1: within 15 %", notes=f"solid fraction {phi[state]:.3f}")
                if not c["pass"]:  # the paper's height, not a defect: 2D discs pack denser than docs/design.md section 5's estimate
                    c["verdict"] = "differs from the paper"
                    c["notes"] += ("; the 15 mm of the paper would need a solid fraction near 0.63, but clusters of discs in 2D "
                                   "consolidate to 0.70-0.76 here (docs/design.md section 5 item 2 estimated 0.63 for size scale 2)")
            elif state == "loose":
                ck.info(name, "height", f"{name}: height of the consolidated sample (single discs)", height, "m",
                        f"solid fraction {phi[state]:.3f}; the scaled paper height is {target * 1e3:.3g} mm (monodisperse discs pack denser)")
        if len(phi) == 2:
            ck.at_least(f"{grain}_dense", "denser", f"{grain}: solid fraction dense - loose", phi["dense"] - phi["loose"], 0.0, "-",
                        "paper section IV: friction 0 during a second consolidation gives the dense sample", f"{ISSUE} check 1: the dense sample is denser",
                        notes=f"loose {phi['loose']:.4f}, dense {phi['dense']:.4f}")
    return rows


def check_shear(ck, runs, profile, root):
    p = make_scenes.PROFILES[profile]
    target = make_scenes.platen_force(p)
    window = 0.1e-3
    worst = {"force": (0, ""), "residual": (0, ""), "top": (0, ""), "layers": (0, "")}
    for name, r in shear_cases(runs).items():
        if r.factors["bc"] == "cs":
            means = r.window_means(r.top_force(), window)
            dev = max(abs(m - target) / target for m in means)
            ck.at_most(name, "top_force", f"{name}: top force, largest deviation of its 0.1 mm means from {target:.4g} N", dev, 0.02, "-",
                       f"the prescribed load (33.3 N per 15 mm; dead load of the platen, docs/scene_reference.md)",
                       f"{ISSUE} check 2: within 2 % over the steady part (the last 2/3 of the shear)",
                       notes=f"mean {r.steady_mean(r.top_force()):.4g} N over {len(means)} windows")
        else:
            moved = max(abs(v) for v in r.dilation())
            ck.absolute(name, "top_fixed", f"{name}: largest displacement of the top boundary", moved, 0.0, 0.0, "m",
                        "constant volume: the top boundary is held fixed (paper section IV)", f"{ISSUE} check 3: exactly zero")
        res = r.max_abs_energy_residual()
        ck.at_most(name, "energy_audit", f"{name}: largest |energy audit residual| over the run", res, 1e-3, "-",
                   "kinetic + elastic + dissipated = initial + external work (sim/energy_ledger.hpp)", f"{ISSUE} check 4: below 1e-3 of the input")
        n_layer = sum(int(row["discs"]) for row in r.layers)
        ck.absolute(name, "layers_partition", f"{name}: discs in the 10 layers minus discs in the run", n_layer - r.summary["discs"], 0, 0, "discs",
                    "every disc in exactly one layer (observe/layer_profile.hpp)", f"{ISSUE} check 7: exact")
        st = stresses(r, root)
        over = f"over {st['width_m'] * 1e3:g} mm x {st['thickness_m'] * 1e3:g} mm"
        ck.info(name, "peak_shear_force", f"{name}: peak shear force on the structure surface", r.peak_shear_force(), "N",
                f"tau = {st['peak_tau_kPa']:.4g} kPa {over}; tau/sigma_n = {st['ratio_at_peak']:.3g} at the peak (largest {st['peak_ratio']:.3g}); "
                f"steady: {r.steady_mean(r.shear_force()):.4g} N, {st['steady_tau_kPa']:.4g} kPa, tau/sigma_n = {st['steady_ratio']:.3g}")
        ck.info(name, "peak_normal_force", f"{name}: peak normal force on the structure surface", r.peak_normal_force(), "N",
                f"sigma_n = {st['peak_sigma_kPa']:.4g} kPa {over}")


def glued_discs_exact(ck, runs):
    """Glued discs: identified from the prepared state (touching the top), compared at the end."""
    worst_name, moved, count = "", 0.0, 0
    for name, r in shear_cases(runs).items():
        prep = r.folder.parent / r.factors["preparation"] / "state_final.csv"
        meta = read_meta(prep)
        top, width = float(meta["wall top y_m"]), float(meta["periodic_width_m"])
        start = {int(d["id"]): d for d in read_csv(prep) if d["y"] + d["radius"] > top}
        final = {int(d["id"]): d for d in read_csv(r.folder / "state_final.csv")}
        for i, d in start.items():
            f = final[i]
            m = max(abs(f["theta"] - d["theta"]), abs(f["x"] + f["x_image"] * width - d["x"] - d["x_image"] * width))
            if m > moved:
                moved, worst_name = m, name
        count += len(start)
    ck.absolute("shear.glued", "glued_exact", "glued discs: largest change of rotation (rad) or horizontal position (m) over every shear run",
                moved, 0.0, 0.0, "rad or m", "paper section IV: glued discs have no rotation and no horizontal displacement",
                f"{ISSUE} check 5: exactly", notes=f"{count} glued discs in {len(shear_cases(runs))} runs" + (f"; worst {worst_name}" if worst_name else ""))


def resume_identity(ck, runs, runs_dir, dem2d, root):
    """Kills one short damage case with SIGTERM midway, resumes it, compares with the campaign's run."""
    name = next((n for n in ("C3_dense_cs_damage", "C3_loose_cs_damage") if n in runs), None)
    if not name or not dem2d:
        return
    # run as the workflow does (workflow/run_case.py): from the repository root with the scene path
    # relative to it, which the outputs' headers name
    scene = f"validation/shear/scenes/{Path(runs_dir).name}/{name}.toml"
    dem2d = str(Path(dem2d).resolve())
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / name
        proc = subprocess.Popen([dem2d, "run", scene, "--out", str(out), "--quiet"], stderr=subprocess.DEVNULL, cwd=root)
        deadline = time.time() + 120
        while not (out / "checkpoint.bin").exists() and proc.poll() is None and time.time() < deadline:
            time.sleep(0.05)
        proc.send_signal(signal.SIGTERM)
        first = proc.wait()
        second = subprocess.run([dem2d, "run", scene, "--out", str(out), "--resume", "--quiet"], stderr=subprocess.DEVNULL, cwd=root).returncode
        same = [(out / f).read_bytes() == (runs[name].folder / f).read_bytes() for f in ("state_final.csv", "timeseries.csv", "clusters_final.toml")]
    ck.absolute(name, "resume_bit_identical", f"{name}: files differing after SIGTERM + --resume vs the uninterrupted campaign run",
                same.count(False), 0, 0, "files", "an uninterrupted run of the same scene (state_final.csv, timeseries.csv, clusters_final.toml)",
                f"{ISSUE} check 6: bit-identical", notes=f"stop exit code {first} (143 = stopped by SIGTERM after a checkpoint), resume exit code {second}")


def velocity_study(ck, runs, root):
    a, b = runs.get("C5A_dense_cs_nodamage"), runs.get("C5A_dense_cs_nodamage_halfspeed")
    if not (a and b):
        return
    ck.relative("shear.velocity", "peak_shear_half_velocity", "C5A dense CS: peak shear force at half the shear velocity",
                b.peak_shear_force(), a.peak_shear_force(), 0.05, "N",
                f"the same case at {make_scenes.COMMON['shear_velocity_m_s']} m/s", f"{ISSUE}: changes by less than 5 % when the velocity is halved",
                notes=f"peak tau {stresses(b, root)['peak_tau_kPa']:.4g} vs {stresses(a, root)['peak_tau_kPa']:.4g} kPa; "
                      f"steady shear force {a.steady_mean(a.shear_force()):.3g} N vs {b.steady_mean(b.shear_force()):.3g} N at half speed "
                      f"(tau/sigma_n {stresses(a, root)['steady_ratio']:.3g} vs {stresses(b, root)['steady_ratio']:.3g})")


def montage_data(runs, out, root):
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
                    st = stresses(r, root)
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
    """B against the sliding work per unit area of one run, for a figure (paper_comparisons.curve)."""
    with open(path, "w") as f:
        f.write("# sliding_work_per_area_J_m2,breakage_factor_paper_d50\n")
        for w, b in zip(*paper_comparisons.curve(run)):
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
              "C5A dense sample (quick geometry), constant stress (thick) and constant volume (thin). The paper chose W0 = 1e7 J/m^3 "
              "by matching laboratory breakage (Zeghal, Hoteit), which is not in the text; this shows how the breakage rate follows W0.",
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


# line-width classes of the force-chain pictures: |F| / the figure's largest |F| up to each bound
FORCE_CLASSES = (0.1, 0.25, 0.5, 1.0)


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


def throughput(ck, runs):
    """Issue 'speed and accuracy' item 4: the solver's speed on the paper's own scene (CMIX, bonds, damage, shear)."""
    for name in ("CMIX_dense_cs_damage", "CMIX_dense_cv_damage"):
        r = runs.get(name)
        if not r:
            continue
        bonds = (r.folder / "clusters_final.toml").read_text().count("[[bond]]")
        contacts = statistics.fmean(r.column("contacts")) / r.summary["discs"]
        ck.info(name, "throughput", f"{name}: particle-steps per CPU second (the whole run, outputs included)",
                r.summary["particle_steps_per_s"], "1/s",
                f"{r.summary['discs']} discs, {r.summary['steps_done']} steps in {r.summary['cpu_s']:.1f} CPU s; "
                f"{bonds / r.summary['discs']:.2f} bonds (at the end) and {contacts:.2f} contacts (mean) per disc")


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


def write_case_table(runs, out, prep_rows, root):
    with open(out / "cases.csv", "w") as f:
        f.write("case,discs,peak_shear_N,peak_shear_kPa,ratio_at_peak_shear,peak_ratio,steady_shear_N,steady_shear_kPa,steady_ratio,"
                "peak_normal_N,peak_normal_kPa,final_dilation_m,final_B_paper_d50,sliding_work_per_area_J_m2,max_energy_residual,cpu_s,wall_s\n")
        for name, r in shear_cases(runs).items():
            b = r.column("breakage_factor_paper_d50")[-1] if r.has("breakage_factor_paper_d50") else 1.0
            st = stresses(r, root)
            f.write(f"{name},{r.summary['discs']},{r.peak_shear_force():.5g},{st['peak_tau_kPa']:.5g},{st['ratio_at_peak']:.4g},{st['peak_ratio']:.4g},"
                    f"{r.steady_mean(r.shear_force()):.5g},{st['steady_tau_kPa']:.5g},{st['steady_ratio']:.4g},"
                    f"{r.peak_normal_force():.5g},{st['peak_sigma_kPa']:.5g},"
                    f"{r.dilation()[-1]:.5g},{b:.5g},{r.column('sliding_work_per_area_J_m2')[-1]:.5g},{r.max_abs_energy_residual():.3g},"
                    f"{r.summary['cpu_s']:.3g},{r.summary['wall_s']:.3g}\n")
    with open(out / "samples.csv", "w") as f:
        f.write("grains,state,height_m,solid_fraction,time_to_rest_s,cpu_s\n")
        for row in prep_rows:
            f.write(",".join(f"{v:.5g}" if isinstance(v, float) else str(v) for v in row) + "\n")


def section_text(profile, runs):
    p = make_scenes.PROFILES[profile]
    c = make_scenes.COMMON
    lines = [
        f"The paper's interface shear test (section IV), profile '{profile}': {p['grains']} grains in a {p['width_m'] * 1e3:g} mm wide periodic domain, "
        f"{p['teeth']} sawtooth teeth at +-45 degrees, shear {p['shear_displacement_m'] * 1e3:g} mm at {c['shear_velocity_m_s']} m/s, "
        f"mu = 0.4, kn = kt = 1.2e6 N/m, damping ratio {c['damping_ratio']}, density {c['density_kg_m3']:g} kg/m^3, size scale {c['size_scale']:g}, "
        f"step {c['shear_dt_fraction']} x the critical step (sample preparation {c['dt_fraction']}). Scenes: validation/shear/scenes/{profile}/ (written by validation/shear/make_scenes.py); "
        f"runs: runs/{profile}/; per-case numbers: shear/cases.csv and shear/samples.csv beside this report.",
        "",
        "Preparation: random grains (seeded) consolidated by a servo-controlled top boundary until at rest (unbalanced force ratio <= 1e-3, "
        "kinetic/elastic <= 1e-5, servo force error <= 1 %) = loose; the loose sample again with friction 0 = dense. Shear: the discs touching "
        "the top are glued to it; constant stress = a dead load on a platen of the sample's mass, constant volume = the top held fixed. "
        "Shear force = -floor_fx_N, normal force = -floor_fy_N, dilation = top_dy_m; sliding work per area = the Eq. 2 sliding work "
        "(once per contact) over width x thickness. Shear stress tau and normal stress sigma_n = force / (periodic width x thickness) in kPa "
        "(the width from each run's state file, the thickness from its scene); tau/sigma_n = shear force / normal force on the floor "
        f"(left out where the normal force is below {RATIO_FLOOR:g} x the run's peak). The tables give both beside the forces.",
        "",
        "The paper's inconsistencies and what the scenes do:",
    ]
    for text in make_scenes.INCONSISTENCIES:
        lines += ["", "- " + text]
    return "\n".join(lines)


PAPER_TEXT = (
    "Every quantitative claim of the paper (reference_data/paper_claims.csv: the sentence, the metric, the band and why the band "
    "is that wide) measured on this campaign's runs (validation/shear/paper_comparisons.py defines each metric), with the number of "
    "runs behind it. Inside the band: 'reproduced'; outside: 'differs', a finding about the model and its choices (size scale, damping, "
    "velocity, sample size), not a defect of the code; 'not tested' when the runs cannot test the claim (a damage claim whose damage "
    "runs broke nothing or equal their no-damage twins, a missing case). The CV/CS ratios are also given per initial state. "
    "The paper's figures are not in the text we have, so no curve is compared point by point. "
    "The breakage-vs-work figure of the shear-test section is the analogue of the paper's Figures 4, 9 and 10.")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--profile", required=True, choices=sorted(make_scenes.PROFILES))
    ap.add_argument("--report", required=True)
    ap.add_argument("--dem2d", default=str(REPO / "build" / "bin" / "dem2d"))
    ap.add_argument("--w0-runs", help="the w0-sweep campaign's runs folder (optional)")
    ap.add_argument("--root", default=str(REPO), help="the folder the campaign ran in (its scenes' paths are relative to it)")
    args = ap.parse_args()
    runs = load_runs(args.runs)
    if not shear_cases(runs):
        print(f"shear_report: no shear runs in {args.runs}", file=sys.stderr)
        return 1
    report = Path(args.report)
    out = report / "shear"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    ck = Checks(SECTION, "shear test")
    prep_rows = check_preparation(ck, runs, args.profile)
    check_shear(ck, runs, args.profile, args.root)
    glued_discs_exact(ck, runs)
    resume_identity(ck, runs, args.runs, args.dem2d if os.path.exists(args.dem2d) else None, args.root)
    velocity_study(ck, runs, args.root)
    throughput(ck, runs)
    write_case_table(runs, out, prep_rows, args.root)
    for bc, damage, folder in montage_data(runs, out, args.root):
        what = "constant normal stress" if bc == "cs" else "constant volume"
        ck.figure(f"shear.{bc}_{damage}", "montage", f"{what}, {'with' if damage == 'damage' else 'without'} damage (cf. paper Figure {({'cs': 5, 'cv': 7}[bc] + (damage == 'damage'))})",
                  "Shear force vs shear displacement (right axis: the shear stress tau = force / (periodic width x thickness), kPa), "
                  "the stress ratio tau/sigma_n (shear over normal force on the surface; left out where the normal force is below "
                  f"{RATIO_FLOOR:g} x the run's peak), {'dilation of the top' if bc == 'cs' else 'normal force on the surface (right axis: sigma_n, kPa)'} "
                  "vs shear displacement, and the mean horizontal displacement and mean rotation of the discs in each of 10 layers at the end. "
                  "Dashed: loose, solid: dense.",
                  "reports/figures/shear_montage.gp", str(folder.relative_to(report)))
    if args.w0_runs:
        w0_sweep(ck, args.w0_runs, out, report)
    angularity_vs_breakage(ck, runs, out, report, args.dem2d if os.path.exists(args.dem2d) else None)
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
    folder = breakage_data(runs, out)
    ck.figure("shear.breakage", "breakage_vs_work", "Breakage factor vs sliding work per unit area (cf. paper Figure 4)",
              "The paper's breakage factor B = D50i / D50f (mass-weighted mean of minimum caliper widths) against the Eq. 2 sliding work "
              "per unit area, for every damage case (W0 = 1e7 J/m^3). Dashed: loose, solid: dense; thick: constant stress, thin: constant volume.",
              "reports/figures/breakage_vs_work.gp", str(folder.relative_to(report)))
    paper = Checks("paper", "paper comparison")
    paper_comparisons.compare(paper, runs)
    regression = Checks("regression", "golden regression")
    golden.compare(regression, shear_cases(runs), args.profile)
    results_path = report / "results.json"
    if not results_path.exists():  # a report of this campaign alone (make paper-report)
        report_checks.new_results(results_path, f"dem2d shear campaign report: {args.profile}", args.profile)
    for c in ck.checks:  # properties that hold by construction: counted apart from the comparisons
        if c["id"].rsplit(".", 1)[-1] in INVARIANTS:
            c["invariant"] = True
    failed = ck.merge_into(results_path, "Interface shear test (paper section IV)", section_text(args.profile, runs))
    failed += paper.merge_into(results_path, "The paper's claims", PAPER_TEXT)
    failed += regression.merge_into(results_path, "Golden regression of the shear campaign", golden.__doc__.split("Standard library")[0].strip())
    print(f"shear_report: {len(ck.checks)} checks, {len(failed)} failed" + (": " + ", ".join(failed) if failed else ""))
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
