"""The interface shear test's checks on a campaign's runs (shear_report.py adds them to a report):
the prepared samples (at rest, height, solid fraction), the shear runs (the platen's load, the fixed
top, the energy audit, the layers' partition), the glued discs, the velocity halving, the throughput.
Standard library only.
"""

import statistics
import tomllib
from pathlib import Path

from validation.shear import make_scenes
from validation.shear.shear_cases import PAPER
from validation.shear.shear_metrics import read_csv, read_meta, sample_geometry, shear_cases, stresses

ISSUE = "issue 'interface shear test'"
# Checks of properties that hold by construction (a fixed boundary, a partition, glued discs): marked
# "invariant" in results.json (holds | violated: Checks.invariant), counted apart from the comparisons in the report.
INVARIANTS = {"top_fixed", "layers_partition", "glued_exact"}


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
                ck.paper(c)  # the paper's height: reproduced or differs, not a defect of the code
                if not c["pass"]:  # 2D discs pack denser than docs/design.md section 5's estimate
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


def check_shear(ck, runs, profile):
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
        st = stresses(r)
        over = f"over {st['width_m'] * 1e3:g} mm x {st['thickness_m'] * 1e3:g} mm"
        ck.info(name, "peak_shear_force", f"{name}: peak shear force on the structure surface", r.peak_shear_force(), "N",
                f"tau = {st['peak_tau_kPa']:.4g} kPa {over}; tau/sigma_n = {st['ratio_at_peak']:.3g} at the peak (largest {st['peak_ratio']:.3g}); "
                f"steady: {r.steady_mean(r.shear_force()):.4g} N, {st['steady_tau_kPa']:.4g} kPa, tau/sigma_n = {st['steady_ratio']:.3g}")
        ck.info(name, "peak_normal_force", f"{name}: peak normal force on the structure surface", r.peak_normal_force(), "N",
                f"sigma_n = {st['peak_sigma_kPa']:.4g} kPa {over}")


def glued_discs_exact(ck, runs):
    """Glued discs: identified from the prepared state (touching the top), compared at the end. The
    prepared state is the run's own input, named in its folder's scene.toml ([discs_file] path)."""
    worst_name, moved, count = "", 0.0, 0
    for name, r in shear_cases(runs).items():
        prep = Path(tomllib.loads((r.folder / "scene.toml").read_text(encoding="utf-8"))["discs_file"]["path"])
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


def velocity_study(ck, runs):
    a, b = runs.get("C5A_dense_cs_nodamage"), runs.get("C5A_dense_cs_nodamage_halfspeed")
    if not (a and b):
        return
    ck.relative("shear.velocity", "peak_shear_half_velocity", "C5A dense CS: peak shear force at half the shear velocity",
                b.peak_shear_force(), a.peak_shear_force(), 0.05, "N",
                f"the same case at {make_scenes.COMMON['shear_velocity_m_s']} m/s", f"{ISSUE}: changes by less than 5 % when the velocity is halved",
                notes=f"peak tau {stresses(b)['peak_tau_kPa']:.4g} vs {stresses(a)['peak_tau_kPa']:.4g} kPa; "
                      f"steady shear force {a.steady_mean(a.shear_force()):.3g} N vs {b.steady_mean(b.shear_force()):.3g} N at half speed "
                      f"(tau/sigma_n {stresses(a)['steady_ratio']:.3g} vs {stresses(b)['steady_ratio']:.3g})")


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
