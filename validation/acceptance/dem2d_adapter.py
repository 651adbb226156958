"""dem2d through the acceptance interface: the resolved scene written as a scene file with a [probes] table
(docs/scene_reference.md), `dem2d run`, and probes.csv and the last row of timeseries.csv read back. The
scene keys are dem2d's own, so nothing is mapped and nothing mismatches."""
import csv
import hashlib
import shutil
import subprocess
from pathlib import Path

from validation.acceptance.adapter import Adapter
from validation.acceptance.adapter import Translation
from validation.acceptance.scene_model import write_toml
from validation.acceptance.trace import Trace

REPO = Path(__file__).resolve().parent.parent.parent
PROBE_COLUMNS = {"step": "step", "t": "time_s", "x": "x_m", "y": "y_m", "x_image": "x_image", "theta": "theta_rad", "vx": "vx_m_s",
                 "vy": "vy_m_s", "omega": "omega_rad_s", "fx": "fx_N", "fy": "fy_N", "torque": "torque_N_m", "sliding_work": "sliding_work_J"}
TOTALS = ("sliding_work_J", "friction_dissipated_J", "viscous_dissipated_J", "disc_sliding_work_sum_J")


class Dem2dAdapter(Adapter):
    name = "dem2d"

    def __init__(self, dem2d="build/bin/dem2d"):
        self.dem2d = str(Path(dem2d).resolve())

    def version(self):
        git = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip() or "unknown"
        sha = hashlib.sha256(Path(self.dem2d).read_bytes()).hexdigest()[:12]
        return f"dem2d {git} (binary sha256 {sha})"

    def mapping(self):
        return ["the scene as dem2d reads it (no mapping), with [probes] discs = the case's probes and [output] contacts = false"]

    def translate(self, run):
        scene = dict(run.scene)
        scene["probes"] = {"discs": list(run.probes), "interval_steps": run.probe_interval}
        out = dict(scene.get("output", {}))
        out["contacts"] = False
        scene["output"] = out
        return Translation(run, {"scene.toml": write_toml(scene)})

    def execute(self, translation, folder):
        folder = Path(folder)
        if folder.exists():
            shutil.rmtree(folder)
        folder.mkdir(parents=True)
        for name, text in translation.files.items():
            (folder / name).write_text(text)
        p = subprocess.run([self.dem2d, "run", "scene.toml", "--out", "run"], cwd=folder, capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(f"dem2d run failed in {folder} (exit {p.returncode}): {p.stderr.strip()[-500:]}")
        run = translation.run
        trace = Trace("dem2d", run.dt, run.steps)
        with open(folder / "run" / "probes.csv") as f:
            for row in csv.DictReader(line for line in f if not line.startswith("#")):
                vals = {k: float(row[c]) for k, c in PROBE_COLUMNS.items()}
                trace.add_row(int(row["disc"]), vals)
        with open(folder / "run" / "timeseries.csv") as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        last = rows[-1]
        for name in TOTALS:
            if name in last:
                trace.totals[name] = float(last[name])
        for w in translation.run.scene.get("wall", []):
            for q in ("fx_N", "fy_N", "dx_m", "dy_m"):
                col = f"{w['name']}_{q}"
                if col in last:
                    trace.totals[f"wall.{w['name']}.{q}"] = float(last[col])
        return trace
