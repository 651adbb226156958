#!/usr/bin/env python3
"""campaign_summary.json -> campaign_summary.md: one table row per case.

  python3 -m workflow.summary_table SUMMARY.json OUT.md

  (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")
"""
import json
import os
import sys
from pathlib import Path


def status_text(c):
    if c["status"] == "failed" and (c.get("attempt") or 0) > 1:
        return "failed after retry"
    return c["status"]


def fmt_s(x):
    return "" if x is None else f"{x:.2f}"


def main(src, dst):
    s = json.loads(Path(src).read_text(encoding="utf-8"))
    lines = [f"# Campaign {s['campaign']}", "",
             f"{len(s['cases'])} cases: " + ", ".join(f"{n} {k}" for k, n in sorted(s["counts"].items())),
             f"(scenes {s['scenes']}, runs {s['runs']}, written {s['written']})", "",
             "| case | status | seed | wall s | CPU s | host | solver commit | solver sha256 | scene sha256 | note |",
             "|------|--------|------|-------:|------:|------|---------------|---------------|--------------|------|"]
    for c in s["cases"]:
        commit = c.get("solver_git_commit", "")[:10] + (" (dirty)" if c.get("solver_git_dirty") else "")
        seed = ", ".join(str(x) for x in c.get("seed", []))
        cells = [c["case"], status_text(c), seed, fmt_s(c.get("wall_s")), fmt_s(c.get("cpu_s")), c.get("host", ""),
                 commit, c.get("solver_sha256", "")[:12], c.get("scene_sha256", "")[:12],
                 c.get("reason", "").replace("|", "/")[:200]]
        lines.append("| " + " | ".join(cells) + " |")
    tmp = Path(dst).with_name(Path(dst).name + ".tmp")
    tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
    os.replace(tmp, dst)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
