"""Running Debian's LAMMPS (`lmp`): where it is, its version, one run of an input script in a folder, and
the timing of its runs (the "Loop time" lines of its screen output)."""
import os
import re
import shutil
import subprocess
from pathlib import Path


class LammpsError(RuntimeError):
    pass


def lmp_path():
    """The lmp executable (env LMP, else on PATH), or None."""
    return os.environ.get("LMP") or shutil.which("lmp")


def lammps_version(lmp):
    """'LAMMPS 29 Sep 2021 - Update 2' from `lmp -h`."""
    out = subprocess.run([lmp, "-h"], capture_output=True, text=True, timeout=60).stdout
    m = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - ([^\n]+)", out)
    return "LAMMPS " + (m.group(1).strip() if m else "unknown version")


def run_lammps(lmp, folder, script, timeout=600):
    """Runs `script` (text) as folder/in.lammps with lmp in folder; returns the screen output. One
    process, one thread (OMP_NUM_THREADS=1), log in folder/log.lammps."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.lammps").write_text(script)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    p = subprocess.run([lmp, "-in", "in.lammps", "-log", "log.lammps", "-nocite"], cwd=folder, capture_output=True,
                       text=True, timeout=timeout, env=env, stdin=subprocess.DEVNULL)
    (folder / "screen.txt").write_text(p.stdout + p.stderr)
    if p.returncode != 0 or "ERROR" in p.stdout:
        err = [ln for ln in (p.stdout + p.stderr).splitlines() if "ERROR" in ln]
        raise LammpsError(f"lmp failed in {folder} (exit {p.returncode}): {err[0] if err else p.stdout[-400:]}")
    return p.stdout


LOOP = re.compile(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms\s+([0-9.]+)% CPU use")


def loop_times(screen):
    """Every run's (wall seconds, steps, atoms, CPU seconds = wall x the CPU use LAMMPS reports)."""
    return [(float(w), int(s), int(a), float(w) * float(c) / 100.0) for w, s, a, c in LOOP.findall(screen)]


def thermo_rows(screen):
    """The thermo output of every run: a list of {column: value} (the rows between a 'Step ...' header and
    its 'Loop time' line)."""
    rows, header = [], None
    for line in screen.splitlines():
        cells = line.split()
        if cells and cells[0] == "Step":
            header = cells
        elif line.startswith("Loop time"):
            header = None
        elif header and len(cells) == len(header):
            try:
                rows.append(dict(zip(header, (float(c) for c in cells))))
            except ValueError:
                pass
    return rows
