"""The micromechanics of the shear runs (docs/micromechanics.md), for any shear campaign's runs:
the stress ratio q/p and the mechanical coordination inside and outside the shear zone against shear
displacement, the fabric's principal direction and anisotropy, and a continuous shear-zone thickness
from the coarse-grained velocity profile (dem2d cg). Standard library only.

    add_micromechanics(ck, runs, out, report, dem2d)   # figures and checks into a report (shear_report.py)
    velocity_profiles(run_folder, dem2d, work)         # [(time_s, [(y_m, u)])] of the written states
    shear_zone(profile, y_tips)                         # (centre_m, thickness_m)
    zone_series(run, zone)                              # per row: displacement, q/p and Z_m in and out

Shear zone: u(y) = V_x(y) / V_floor, the coarse-grained horizontal velocity (a Gaussian of the single
disc's diameter, averaged over the width) over the floor's velocity (the top is held in x). Its shear
rate gamma(y) = max(0, -du/dy) from the tooth tips to the top, taken as a distribution: the zone's
centre is gamma's mean height, its thickness T = sqrt(12) x gamma's standard deviation, which is
exactly the thickness of a band sheared uniformly (u falling linearly across it) and varies
continuously with the profile (no half-layer steps). Inside the zone: the layer bands (of the
layers files, the sample's height now in N equal slices) whose centre lies within centre +- T/2 of
the zone at the end of the run (its mean profile over the written states); outside: the others,
without the lowest band (among the teeth) and the highest (the glued discs). q/p inside is that of
the mean stress tensor of the inside bands; Z_m the mean of their mechanical coordinations.
"""

import math
import statistics
import subprocess
from pathlib import Path

from dem2d.tables import read_meta, read_rows

# the runs the figures show: the dense samples, both boundary conditions, with and without damage
FIGURES = [(bc, damage) for bc in ("cs", "cv") for damage in ("nodamage", "damage")]


def _factors(run):
    return run.factors or {}


def tooth_tips(run_folder):
    """The height of the floor's tooth tips (base_y + (P/2) tan(alpha)) from the run's scene.toml, or
    None (no sawtooth floor, or no scene.toml)."""
    import tomllib
    path = Path(run_folder) / "scene.toml"
    if not path.exists():
        return None
    scene = tomllib.loads(path.read_text())
    for w in scene.get("wall", []):
        if w.get("shape") == "sawtooth":
            return w["base_y_m"] + 0.5 * w["tooth_period_m"] * math.tan(math.radians(w["face_angle_deg"]))
    return None


def velocity_profiles(run_folder, dem2d, work):
    """The coarse-grained horizontal velocity profile of every written state: runs `dem2d cg` (one
    cell across the width, cells of a quarter of the kernel width, a Gaussian as wide as the median
    disc diameter) into `work`; returns [(time_s, [(y_m, V_x / V_floor)])], V_floor from the time
    series' last row (floor_dx_m / time_s)."""
    run_folder = Path(run_folder)
    final = read_rows(run_folder / "state_final.csv")
    diameter = 2 * statistics.median(d["radius"] for d in final)
    ys = [d["y"] for d in final]
    cells = max(8, int(round((max(ys) - min(ys) + 6 * diameter) / (0.25 * diameter))))
    cmd = [dem2d, "cg", str(run_folder), "--width", repr(diameter), "--cells", f"1,{cells}", "--out", str(work)]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    series = read_rows(run_folder / "timeseries.csv")
    v_floor = series[-1]["floor_dx_m"] / series[-1]["time_s"]
    out = []
    for path in sorted(Path(work).glob("cg_*.csv")):
        time = float(read_meta(run_folder / f"state_{path.stem[3:]}.csv")["time_s"])
        rows = [r for r in read_rows(path) if r["density_kg_m3"] > 0]
        out.append((time, [(r["y_m"], r["velocity_x_m_s"] / v_floor) for r in rows]))
    return sorted(out)


def shear_zone(profile, y_tips):
    """(centre_m, thickness_m) of a velocity profile [(y, u)] above y_tips (module docstring)."""
    pts = [(y, u) for y, u in profile if y_tips is None or y >= y_tips]
    rates = []
    for (y0, u0), (y1, u1) in zip(pts, pts[1:]):
        rates.append((0.5 * (y0 + y1), max(0.0, -(u1 - u0) / (y1 - y0)), y1 - y0))
    total = sum(g * dy for _, g, dy in rates)
    if not total > 0:
        return float("nan"), float("nan")
    mean = sum(y * g * dy for y, g, dy in rates) / total
    var = sum((y - mean) ** 2 * g * dy for y, g, dy in rates) / total
    return mean, math.sqrt(12 * var)


def mean_profile(profiles):
    """The mean of profiles [(time, [(y, u)])] given on one grid (dem2d cg gives every state one grid)."""
    ys = [y for y, _ in profiles[0][1]]
    common = set(ys)
    for _, p in profiles[1:]:
        common &= {y for y, _ in p}
    return [(y, statistics.fmean(dict(p)[y] for _, p in profiles)) for y in ys if y in common]


def zone_bands(run, centre, thickness):
    """(inside, outside): the band indices in and out of the zone [centre - T/2, centre + T/2] at the
    end (the final layers file's band bounds), the lowest and highest band left out of `outside`."""
    rows = run.layers
    if not rows or "band_y_low_m" not in rows[0] or not math.isfinite(thickness):
        return [], []
    mids = [0.5 * (r["band_y_low_m"] + r["band_y_high_m"]) for r in rows]
    inside = [k for k, m in enumerate(mids) if abs(m - centre) <= 0.5 * thickness]
    if not inside:  # a zone thinner than a band: the band that holds its centre
        inside = [min(range(len(mids)), key=lambda k: abs(mids[k] - centre))]
    outside = [k for k in range(1, len(mids) - 1) if k not in inside]
    return inside, outside


def q_over_p(row, bands):
    """q/p of the mean of the bands' stress tensors in a time-series row (compression positive)."""
    if not bands:
        return float("nan")
    c = {a: statistics.fmean(row[f"layer{k}_stress_{a}_Pa"] for k in bands) for a in ("xx", "xy", "yx", "yy")}
    p = 0.5 * (c["xx"] + c["yy"])
    q = math.hypot(0.5 * (c["xx"] - c["yy"]), 0.5 * (c["xy"] + c["yx"]))
    return q / p if p > 0 else float("nan")


def zone_series(run, zone):
    """Per time-series row: shear displacement, q/p in and out, Z_m in and out, the whole sample's
    fabric direction and anisotropy and its q/p (zone = (inside bands, outside bands))."""
    inside, outside = zone
    out = []
    for row in run.series:
        zm = lambda bands: statistics.fmean(row[f"layer{k}_coordination_mechanical"] for k in bands) if bands else float("nan")  # noqa: E731
        out.append((row["floor_dx_m"], q_over_p(row, inside), q_over_p(row, outside), zm(inside), zm(outside), row["fabric_direction_deg"],
                    row["fabric_anisotropy"], row["stress_ratio_q_p"]))
    return out


def _fmt(v):
    return repr(v) if math.isfinite(v) else "NaN"


def momentum_balance_check(ck, name, run):
    """The whole sample's mean Love-Weber sigma_yy against the platen's mean normal stress over the
    steady part (shear displacement past a third): equal by the momentum balance (docs/micromechanics.md,
    section 1: the identity's residual averages out); tolerance 4 standard errors of the difference,
    from 10 block means."""
    import tomllib
    rows = [r for r in run.series if r["floor_dx_m"] >= run.series[-1]["floor_dx_m"] / 3]
    thickness = tomllib.loads((Path(run.folder) / "scene.toml").read_text())["material"]["thickness_m"]
    platen = [r["top_fy_N"] / (r["sample_width_m"] * thickness) for r in rows]
    sigma = [r["stress_yy_Pa"] for r in rows]
    diff = [s - p for s, p in zip(sigma, platen)]
    size = max(1, len(diff) // 10)
    blocks = [statistics.fmean(diff[k:k + size]) for k in range(0, size * 10, size) if diff[k:k + size]]
    se = statistics.stdev(blocks) / math.sqrt(len(blocks)) if len(blocks) > 1 else float("inf")
    mean_platen = statistics.fmean(platen)
    ck.relative(name, "momentum_balance", f"{name}: mean sigma_yy (Love-Weber) vs the platen's mean normal stress, steady shear",
                statistics.fmean(sigma), mean_platen, 4 * se / abs(mean_platen), "Pa",
                "momentum balance: the time average of the Love-Weber sigma_yy is the boundary's normal stress (docs/micromechanics.md)",
                "4 standard errors of the row-by-row difference, from 10 block means of the steady part")


def add_micromechanics(ck, runs, out, report, dem2d):
    """Figures (one per boundary condition and damage, the dense runs of every grain type) and checks
    (the momentum balance of sigma_yy per dense run) into the report; returns the figure folders."""
    folders = []
    for bc, damage in FIGURES:
        folder = out / f"micromechanics_{bc}_{damage}"
        series = []
        for name, run in sorted(runs.items()):
            f = _factors(run)
            if f.get("role") != "shear" or f.get("state") != "dense" or f.get("bc") != bc or f.get("damage") != (damage == "damage"):
                continue
            if f.get("variant") or not run.has("layer0_stress_xx_Pa"):
                continue
            folder.mkdir(parents=True, exist_ok=True)
            profiles = velocity_profiles(run.folder, dem2d, folder / f"{name}_cg")
            tips = tooth_tips(run.folder)
            centre, thickness = shear_zone(mean_profile(profiles), tips)
            zone = zone_bands(run, centre, thickness)
            grain = f.get("grain", name)
            with open(folder / f"{grain}.csv", "w") as fh:
                fh.write(f"# {name}: inside bands {zone[0]}, outside {zone[1]}; zone centre {centre!r} m, thickness {thickness!r} m\n")
                fh.write("# shear_displacement_m,qp_inside,qp_outside,zm_inside,zm_outside,fabric_direction_deg,fabric_anisotropy,qp_sample\n")
                for r in zone_series(run, zone):
                    fh.write(",".join(_fmt(v) for v in r) + "\n")
            with open(folder / f"{grain}_thickness.csv", "w") as fh:
                fh.write("# shear_displacement_m,thickness_m,centre_m (each written state's coarse-grained velocity profile)\n")
                for time, profile in profiles:
                    c, t = shear_zone(profile, tips)
                    x = min(run.series, key=lambda r: abs(r["time_s"] - time))["floor_dx_m"]
                    fh.write(f"{x!r},{_fmt(t)},{_fmt(c)}\n")
            ck.info(name, "shear_zone_thickness", f"{name}: shear-zone thickness from the mean coarse-grained velocity profile", thickness, "m",
                    "sqrt(12) x the standard deviation of the shear-rate profile above the tooth tips (validation/shear/shear_micromechanics.py)")
            momentum_balance_check(ck, name, run)
            series.append(grain)
        if series:
            (folder / "series.txt").write_text(" ".join(series) + "\n")
            what = "constant normal stress" if bc == "cs" else "constant volume"
            ck.figure(f"shear.micromechanics_{bc}_{damage}", "micromechanics",
                      f"Micromechanics of the dense samples, {what}, {'with' if damage == 'damage' else 'without'} damage",
                      "Against the shear displacement: the stress ratio q/p (2D, from the Love-Weber stress) and the mechanical coordination "
                      "Z_m (rattlers out) inside (solid) and outside (dashed) the shear zone; the principal direction of the contact-normal "
                      "fabric (degrees from the shear direction +x) and its anisotropy a; the shear-zone thickness from the coarse-grained "
                      "velocity profile of each written state (sqrt(12) x the standard deviation of the shear-rate profile: a uniformly "
                      "sheared band's thickness). Definitions: docs/micromechanics.md and validation/shear/shear_micromechanics.py.",
                      "reports/figures/shear_micromechanics.gp", str(folder.relative_to(report)))
            folders.append(folder)
    return folders
