"""Metrics of one interface shear run (a run folder written by `dem2d run`), standard library only.

Sign conventions (docs/scene_reference.md, timeseries.csv): <wall>_fx_N, <wall>_fy_N are the force
of the discs on the wall (and its glued discs). The floor moves in +x, so the discs resist with a
force in -x: shear force = -floor_fx_N; they press it down: normal force on the floor = -floor_fy_N.
The top boundary's upward displacement top_dy_m is the dilation; the floor's floor_dx_m is the
shear displacement.
"""

import math
from pathlib import Path

import dem2d  # the run-folder reader, python/dem2d (python/ on the path: docs/architecture.md); standard library here
from dem2d.tables import read_meta  # noqa: F401  (re-exported: the disc-state '# key = value' lines)
from dem2d.tables import read_rows as read_csv  # re-exported: rows of a dem2d CSV as dicts
from validation.cases import run_factors  # a case's factors from its run folder's scene.toml


class Run:
    """One run folder: its summary, time series, final layer profile, scene name and its case's
    factors (the [case] table of the folder's scene.toml, validation/cases.py; None without one)."""

    def __init__(self, folder):
        run = dem2d.load_run(folder)
        self.folder = run.folder
        self.name = run.name
        self.summary = run.summary
        self.factors = run_factors(self.folder)
        self.series = run.timeseries_table.rows()
        layers = run.table("layers_final.csv")
        self.layers = layers.rows() if layers else []

    def column(self, key):
        return [r[key] for r in self.series]

    def has(self, key):
        return bool(self.series) and key in self.series[0]

    # shear-test observables
    def shear_displacement(self):
        return self.column("floor_dx_m")

    def shear_force(self):
        return [-v for v in self.column("floor_fx_N")]

    def floor_normal_force(self):
        return [-v for v in self.column("floor_fy_N")]

    def top_force(self):
        return self.column("top_fy_N")

    def dilation(self):
        return self.column("top_dy_m")

    def peak_shear_force(self):
        return max(self.shear_force())

    def peak_normal_force(self):
        return max(self.floor_normal_force())

    def steady_mean(self, values, start_fraction=1 / 3):
        """Mean over the rows whose shear displacement is past start_fraction of the final one."""
        x = self.shear_displacement()
        sel = [v for xi, v in zip(x, values) if xi >= start_fraction * x[-1]]
        return sum(sel) / len(sel)

    def window_means(self, values, window_m, start_fraction=1 / 3):
        """Means of `values` over consecutive windows of `window_m` of shear displacement."""
        x = self.shear_displacement()
        start = start_fraction * x[-1]
        means, current, edge = [], [], start + window_m
        for xi, v in zip(x, values):
            if xi < start:
                continue
            if xi > edge and current:
                means.append(sum(current) / len(current))
                current, edge = [], edge + window_m
            current.append(v)
        if current and (x[-1] - (edge - window_m)) >= 0.5 * window_m:
            means.append(sum(current) / len(current))
        return means

    def max_abs_energy_residual(self):
        return max(abs(v) for v in self.column("energy_residual_rel"))


def load_runs(runs_dir):
    """{folder name: Run} of the finished runs (summary.json and timeseries.csv) in a campaign's folder."""
    runs = {}
    for d in sorted(Path(runs_dir).iterdir()):
        if d.is_dir() and (d / "summary.json").exists() and (d / "timeseries.csv").exists():
            runs[d.name] = Run(d)
    return runs


def shear_cases(runs):
    """The shear runs of a shear campaign (factors role "shear"), not its preparations."""
    return {n: r for n, r in runs.items() if (r.factors or {}).get("role") == "shear"}


def sample_geometry(state_csv, width, tooth_height, thickness=1e-3):
    """Height and solid fraction of a prepared sample from its final state file.

    Height: the top boundary's y (its reference point) above the valley bottoms of the sawtooth
    (y = 0), the paper's domain height. Solid fraction: disc area over the area between the
    sawtooth and the top boundary (width x height minus the teeth, width x tooth_height / 2)."""
    meta = read_meta(state_csv)
    top = float(meta["wall top y_m"])
    area = sum(math.pi * r["radius"] ** 2 for r in read_csv(state_csv))
    return top, area / (width * top - 0.5 * width * tooth_height)


def cross_section(run):
    """(periodic width, thickness) in m of a shear run, from the scene as the run read it (its folder's
    scene.toml: [domain] periodic_width_m, [material] thickness_m). Stress = force / (width x thickness)."""
    import tomllib
    path = run.folder / "scene.toml"
    if not path.is_file():
        raise FileNotFoundError(f"{run.folder}: no scene.toml (a run of dem2d before run folders described themselves): no cross-section")
    scene = tomllib.loads(path.read_text(encoding="utf-8"))
    return float(scene["domain"]["periodic_width_m"]), float(scene["material"]["thickness_m"])


def stress_kPa(forces_N, area_m2):
    """Force per area in kPa (tau = shear force / (width x thickness), sigma_n likewise)."""
    return [f / area_m2 * 1e-3 for f in forces_N]


def stress_ratio(shear_N, normal_N, floor_N):
    """tau / sigma_n = shear force / normal force on the floor, NaN where the normal force is below
    floor_N (a sample that lost contact with the surface has no meaningful ratio)."""
    return [s / n if n >= floor_N and n > 0 else math.nan for s, n in zip(shear_N, normal_N)]


# tau / sigma_n is left out (NaN) where the normal force is below this fraction of the run's peak normal force
RATIO_FLOOR = 0.05


def stresses(r):
    """The run's shear stress tau and normal stress sigma_n (kPa, over periodic width x thickness) and
    tau / sigma_n, per row and as the peak and steady values beside the forces of the tables."""
    width, thickness = cross_section(r)
    area = width * thickness
    shear, normal = r.shear_force(), r.floor_normal_force()
    ratio = stress_ratio(shear, normal, RATIO_FLOOR * max(normal))
    k = shear.index(max(shear))
    finite = [v for v in ratio if v == v]
    return {"width_m": width, "thickness_m": thickness, "tau_kPa": stress_kPa(shear, area), "ratio": ratio,
            "peak_tau_kPa": max(shear) / area * 1e-3, "steady_tau_kPa": r.steady_mean(shear) / area * 1e-3,
            "peak_sigma_kPa": max(normal) / area * 1e-3, "ratio_at_peak": shear[k] / normal[k] if normal[k] > 0 else math.nan,
            "peak_ratio": max(finite) if finite else math.nan, "steady_ratio": r.steady_mean(shear) / r.steady_mean(normal)}
