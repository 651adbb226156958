#!/usr/bin/env python3
"""Cost of the optional parts of a scene (issue 6, section 3): CPU seconds per particle-step with each
part off and on, on one mid-size scene, from repeated `dem2d run`s (the solver's own cpu_s and
particle_steps_per_s in summary.json; the run's setup is outside that timer).

Base scene: 160 C4 clusters (640 discs of 0.15 mm) sampled in a 6 mm periodic strip, falling under
gravity onto a flat floor, damping 0.1, dt_fraction 0.2, 20000 steps. One part is changed at a time:
  clusters  off: 640 single discs of the same size (grains = "Single", size_scale 0.5): no bonds
            on:  the C4 clusters (bonds)                                    [damage off in both]
  damage    off: no [damage];  on: [damage] W0_J_m3 = 1e30 (evaluated every step, never breaks)
  walls     off: the floor only;  on: the floor and a fixed flat lid above the sample
  observers off: one time-series row per 1e6 steps;  on: a row every step
  vtk       off: vtk_interval_steps = 0;  on: a VTK snapshot every 100 steps
  audit     off: [output] energy_audit = false;  on: the default (dissipation booked per contact)
Each configuration runs REPEATS times, interleaved (off, on, off, on, ...) so that load changes on a
busy machine hit both alike. The table gives min, median and spread (max - min) of the cost in ns
per particle-step, and the on - off difference of the medians next to the larger spread: a difference
inside the spread is not measurable. Writes CSV, Markdown and JSON into OUT (default build/bench_parts).
The machine this runs on may be busy: the min is the least disturbed run; read the spread.

usage: python3 scripts/bench_parts.py [--dem2d build/bin/dem2d] [--out DIR] [--repeats 5] [--steps 20000]
"""
import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

BASE = """[scene]
name = "bench_parts"
[time]
dt_fraction = 0.2
duration_s = {duration}
[domain]
periodic_width_m = 6.0e-3
gravity_m_s2 = [0.0, -9.81]
[material]
density_kg_m3 = 2650.0
thickness_m = 1e-3
kn_N_m = 1.2e6
kt_N_m = 1.2e6
friction = 0.4
damping_ratio = 0.1
[[sample]]
grains = "{grains}"
count = {count}
region_m = [0.0, 0.0, 6.0e-3, 6.0e-3]
seed = 1
{scale}
[[wall]]
name = "floor"
point_m = [0.0, 0.0]
normal = [0.0, 1.0]
{lid}
{damage}
[output]
interval_steps = {interval}
vtk_interval_steps = {vtk}
energy_audit = {audit}
[checks]
energy_check_interval_steps = 1000
"""
LID = '[[wall]]\nname = "lid"\npoint_m = [0.0, 6.5e-3]\nnormal = [0.0, -1.0]\n'


def scene(steps, dt, clusters=True, damage=False, lid=False, every_step=False, vtk=False, audit=True):
    return BASE.format(duration=steps * dt, grains="C4" if clusters else "Single", count=160 if clusters else 640,
                       scale="" if clusters else "size_scale = 0.5", lid=LID if lid else "",
                       damage="[damage]\nW0_J_m3 = 1e30\n" if damage else "",
                       interval=1 if every_step else 1000000, vtk=100 if vtk else 0, audit="true" if audit else "false")


PARTS = {  # part -> (off configuration, on configuration)
    "clusters": (dict(clusters=False), dict(clusters=True)),
    "damage": (dict(), dict(damage=True)),
    "walls": (dict(), dict(lid=True)),
    "observers": (dict(), dict(every_step=True)),
    "vtk": (dict(), dict(vtk=True)),
    "audit": (dict(audit=False), dict()),
}


def run(dem2d, text, work):
    path = work / "scene.toml"
    path.write_text(text)
    out = work / "out"
    subprocess.run([dem2d, "run", str(path), "--out", str(out), "--overwrite", "--quiet"], check=True)
    s = json.loads((out / "summary.json").read_text())
    return 1e9 / s["particle_steps_per_s"], s["discs"], s["steps_done"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dem2d", default="build/bin/dem2d")
    ap.add_argument("--out", default="build/bench_parts")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--steps", type=int, default=20000)
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    # the step of the base scene, from `dem2d check`
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        (work / "probe.toml").write_text(scene(1, 1e-9))
        msg = subprocess.run([a.dem2d, "check", str(work / "probe.toml")], check=True, capture_output=True, text=True).stdout
        dt = float(msg.split("dt = ")[1].split(" s")[0])
        rows = []
        for part, (off, on) in PARTS.items():
            cost = {"off": [], "on": []}
            for _ in range(a.repeats):
                for state, cfg in (("off", off), ("on", on)):
                    ns, discs, steps = run(a.dem2d, scene(a.steps, dt, **cfg), work)
                    cost[state].append(ns)
            row = {"part": part, "discs": discs, "steps": steps, "repeats": a.repeats}
            for state in ("off", "on"):
                v = cost[state]
                row[f"{state}_min_ns"], row[f"{state}_median_ns"], row[f"{state}_spread_ns"] = min(v), statistics.median(v), max(v) - min(v)
            row["on_minus_off_ns"] = row["on_median_ns"] - row["off_median_ns"]
            row["noise_ns"] = max(row["off_spread_ns"], row["on_spread_ns"])
            row["measurable"] = abs(row["on_minus_off_ns"]) > row["noise_ns"]
            rows.append(row)
            print(f"{part:10s} off {row['off_median_ns']:8.1f} ns  on {row['on_median_ns']:8.1f} ns  "
                  f"diff {row['on_minus_off_ns']:+8.1f} ns  (spread {row['noise_ns']:.1f} ns)", flush=True)
    keys = list(rows[0].keys())
    (out / "bench_parts.csv").write_text(",".join(keys) + "\n" + "".join(",".join(str(r[k]) for k in keys) + "\n" for r in rows))
    (out / "bench_parts.json").write_text(json.dumps({"benchmark": "cost of optional parts", "unit": "ns per particle-step (CPU)",
                                                      "rows": rows}, indent=2))
    md = ["| part | off median (min) ns | on median (min) ns | on - off ns | spread ns | measurable |", "|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['part']} | {r['off_median_ns']:.1f} ({r['off_min_ns']:.1f}) | {r['on_median_ns']:.1f} ({r['on_min_ns']:.1f}) | "
                  f"{r['on_minus_off_ns']:+.1f} | {r['noise_ns']:.1f} | {'yes' if r['measurable'] else 'no'} |")
    (out / "bench_parts.md").write_text("\n".join(md) + "\n")
    print(f"written: {out}/bench_parts.csv, .md, .json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
