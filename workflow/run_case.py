#!/usr/bin/env python3
"""Runs one case of a campaign and writes its provenance.json, the workflow's marker that the case
has an outcome.

  python3 -m workflow.run_case --root ROOT --scenes SCENES --runs RUNS --campaign C --case K --dem2d BIN
                               --attempt N --attempts M

  (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver"; the
  Snakefile runs it as `python3 workflow/run_case.py ...` with the root on PYTHONPATH, the same module)

- `dem2d run` is started in ROOT with the scene path relative to ROOT, so the outputs (which name the
  scene) do not depend on where the checkout is.
- A checkpoint.bin left by a killed run is resumed (`--resume`) only if run_key.json says it was
  written for the same scene, solver binary and input files (dem2d itself only checks the scene
  text); a folder of other inputs is emptied first. segments.jsonl keeps one line per dem2d start.
- Exit 0 when the case has an outcome to record: completed, blow-up (deterministic: not retried),
  failed on the last attempt, or not run because a case it starts from has no result. Exit 1 when
  this attempt failed and Snakemake will retry it (the checkpoint, if any, is kept for the retry).
"""
import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from workflow import campaign as cp

REPO = Path(__file__).resolve().parent.parent


def write_json_atomic(path, obj):
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(obj, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def read_json(path):
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def git(*args):
    try:
        return subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def solver_info(dem2d):
    # the binary's hash identifies what ran; the commit says where it came from (dirty: uncommitted
    # changes to the solver sources when the case ran)
    dirty = git("status", "--porcelain", "--untracked-files=no", "--", "solver", "CMakeLists.txt")
    return {"binary": str(dem2d), "binary_sha256": cp.sha256_file(dem2d),
            "git_commit": git("rev-parse", "HEAD") or "unknown", "git_dirty": bool(dirty)}


def rel(path, root):
    try:
        return str(Path(path).relative_to(root))
    except ValueError:
        return str(path)


def run_dem2d(cmd, cwd, log_path):
    """Runs dem2d with its stderr appended to log_path; returns (exit code, child CPU s, max RSS MB).
    SIGTERM/SIGINT to this wrapper are passed on, so dem2d can write its checkpoint before it stops."""
    with open(log_path, "a", encoding="utf-8") as log:
        log.write(f"# {time.strftime('%Y-%m-%dT%H:%M:%S%z')} {socket.gethostname()}: {' '.join(cmd)}\n")
        log.flush()
        child = subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=log)
        forward = lambda sig, _frame: child.send_signal(sig)  # noqa: E731
        old = {s: signal.signal(s, forward) for s in (signal.SIGTERM, signal.SIGINT)}
        try:
            while True:
                try:
                    _, status, usage = os.wait4(child.pid, 0)
                    break
                except InterruptedError:
                    continue
        finally:
            for s, h in old.items():
                signal.signal(s, h)
    code = os.waitstatus_to_exitcode(status)
    code = 128 - code if code < 0 else code   # killed by a signal: the shell's convention
    return code, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    for name in ("root", "scenes", "runs", "campaign", "case", "dem2d"):
        ap.add_argument("--" + name, required=True)
    ap.add_argument("--attempt", type=int, required=True)
    ap.add_argument("--attempts", type=int, required=True)
    a = ap.parse_args()
    root, runs = Path(a.root).resolve(), Path(a.runs).resolve()
    out = runs / a.campaign / a.case
    case = cp.read_case(a.scenes, runs, a.campaign, a.case)
    out.mkdir(parents=True, exist_ok=True)
    prov = {"campaign": a.campaign, "case": a.case, "scene": rel(case.scene, root),
            "scene_sha256": cp.sha256_file(case.scene), "seeds": case.seeds,
            "starts_from": [f"{c}/{k}" for c, k in case.producers],
            "host": socket.gethostname(), "slurm_job_id": os.environ.get("SLURM_JOB_ID", ""),
            "attempt": a.attempt, "attempts_allowed": a.attempts}

    # a case whose sample preparation has no result cannot run: record why, let the rest go on
    for c, k in case.producers:
        up = read_json(runs / c / k / "provenance.json") or {}
        if up.get("status") != "completed":
            prov.update(status="not run", reason=f"{c}/{k} has no result ({up.get('status', 'missing')})")
            shutil.rmtree(out)   # no stale outputs of an earlier run under a "not run"
            out.mkdir(parents=True)
            write_json_atomic(out / "provenance.json", prov)
            return 0

    prov["solver"] = solver_info(Path(a.dem2d))
    prov["inputs"] = [{"path": rel(p, root), "sha256": cp.sha256_file(p) if p.is_file() else "missing"} for p in case.reads]
    key = {"scene_sha256": prov["scene_sha256"], "solver_sha256": prov["solver"]["binary_sha256"],
           "inputs": prov["inputs"]}
    same_inputs = read_json(out / "run_key.json") == key
    resume = same_inputs and (out / "checkpoint.bin").is_file()
    if not same_inputs:
        shutil.rmtree(out)   # outputs of other inputs, or a checkpoint of them: start clean
        out.mkdir(parents=True)
        write_json_atomic(out / "run_key.json", key)

    cmd = [str(Path(a.dem2d).resolve()), "run", rel(case.scene, root), "--out", str(out), "--quiet"]
    # not resuming: replace the outputs of an earlier attempt of the same inputs (dem2d refuses a
    # folder holding another run's outputs unless told to)
    cmd.append("--resume" if resume else "--overwrite")
    t0 = time.time()
    code, cpu, rss = run_dem2d(cmd, root, out / "dem2d.log")
    segment = {"host": prov["host"], "slurm_job_id": prov["slurm_job_id"], "attempt": a.attempt, "resumed": resume,
               "exit_code": code, "cpu_s": round(cpu, 3), "wall_s": round(time.time() - t0, 3), "max_rss_mb": round(rss, 1)}
    with open(out / "segments.jsonl", "a", encoding="utf-8") as f:
        f.write(json.dumps(segment, sort_keys=True) + "\n")
    if code not in (0, 3) and a.attempt < a.attempts:
        print(f"run_case: {a.campaign}/{a.case}: dem2d exit code {code} on attempt {a.attempt}; "
              f"see {out / 'dem2d.log'}", file=sys.stderr)
        return 1

    segments = [json.loads(line) for line in (out / "segments.jsonl").read_text().splitlines() if line.strip()]
    summary = read_json(out / "summary.json") or {}
    prov.update(exit_code=code, segments=segments,
                cpu_s_all_segments=round(sum(s["cpu_s"] for s in segments), 3),
                max_rss_mb=max(s["max_rss_mb"] for s in segments))
    if code in (0, 3):
        # the solver's own times are for the last segment (a resumed run counts from its restart)
        prov.update(status="completed" if code == 0 else "blow-up", cpu_s=summary.get("cpu_s"), wall_s=summary.get("wall_s"))
        if code == 3:
            prov["reason"] = summary.get("blow_up_reason", "")
        # a finished run is never resumed: its checkpoint is dead weight
        (out / "checkpoint.bin").unlink(missing_ok=True)
    else:
        log_tail = (out / "dem2d.log").read_text(errors="replace").splitlines()[-3:]
        codes = ", ".join(str(s["exit_code"]) for s in segments[-a.attempt:])
        prov.update(status="failed", reason=f"attempt {a.attempt} of {a.attempts} failed (exit codes {codes}): " + " | ".join(log_tail))
    prov["finished"] = time.strftime("%Y-%m-%dT%H:%M:%S%z")
    write_json_atomic(out / "provenance.json", prov)
    return 0


if __name__ == "__main__":
    sys.exit(main())
