"""`make mutants`: every check of dem2d-validate proves it can fail (issue 31, item 5).

Each planted physics defect of validation/mutants/mutants.toml is applied to a copy of the source in a
persistent scratch folder (build-mutants/src; only files whose content changed are rewritten, so the
scratch build, build-mutants/build, recompiles only what a mutant touches, through ccache when installed:
restoring a file and rebuilding a mutant seen before are cache hits), dem2d-validate is rebuilt and
run, and the file is restored. A mutant is killed by every check that passes on the unchanged source and
does not pass with the defect (a case that stops with an error kills through its missing checks). Every
mutant must be killed, and every check that can fail must kill at least one mutant, or be labelled an
invariant in mutants.toml's [invariants] with the reason no defect of the solver can reach it.

    python3 -m validation.mutants.run_mutants [--scratch build-mutants] [--out reports/mutants] [--only ID ...] [--jobs 2]
Writes OUT/mutants.json, OUT/index.html and OUT/report.md. Exit 0 when every mutant is killed and every
check kills one or is labelled; 1 otherwise; 2 when a mutant does not apply (its text is not in the file
exactly once) or does not compile."""
import argparse
import html
import json
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent.parent
LIST = Path(__file__).resolve().parent / "mutants.toml"


def sync_copy(src_root, dest_root):
    """The tracked and untracked (not ignored) files of the working tree, rewritten only where they differ."""
    files = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=src_root, capture_output=True,
                           text=True, check=True).stdout.split("\n")
    skip = ("reports/", "runs/", "examples/", "python/", "workflow/", "docs/")
    for rel in files:
        if not rel or rel.startswith(skip):
            continue
        s, d = src_root / rel, dest_root / rel
        if not s.is_file():
            continue
        data = s.read_bytes()
        if d.is_file() and d.read_bytes() == data:
            continue
        d.parent.mkdir(parents=True, exist_ok=True)
        d.write_bytes(data)


def build(build_dir, jobs):
    p = subprocess.run(["nice", "cmake", "--build", str(build_dir), "--target", "dem2d-validate", "-j", str(jobs)], capture_output=True, text=True)
    return p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]


def validate(build_dir, out_dir, timeout):
    """{check id: verdict} of a full dem2d-validate run (a check missing from the results: its case stopped)."""
    if out_dir.exists():
        shutil.rmtree(out_dir)
    out_dir.mkdir(parents=True)
    t0 = time.time()
    try:
        subprocess.run(["nice", str(build_dir / "bin" / "dem2d-validate"), "--out", str(out_dir)], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, time.time() - t0
    path = out_dir / "results.json"
    if not path.exists():
        return {}, time.time() - t0
    return {c["id"]: c["verdict"] for c in json.loads(path.read_text())["checks"]}, time.time() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scratch", default="build-mutants")
    ap.add_argument("--out", default="reports/mutants")
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=900)
    a = ap.parse_args(argv)
    spec = tomllib.loads(LIST.read_text())
    mutants = [m for m in spec["mutant"] if not a.only or m["id"] in a.only]
    # defects in headers recompile every file that includes them: run them after those in one source file
    mutants.sort(key=lambda m: m["file"].endswith(".hpp"))
    invariants = spec.get("invariants", {})
    scratch = Path(a.scratch).resolve()
    src, bld = scratch / "src", scratch / "build"
    src.mkdir(parents=True, exist_ok=True)
    sync_copy(REPO, src)
    for m in mutants:  # every mutant must apply before any is run
        n = (src / m["file"]).read_text().count(m["find"])
        if n != 1:
            print(f"mutants: {m['id']}: its text occurs {n} times in {m['file']} (must be once): rewrite the mutant", file=sys.stderr)
            return 2
    # ccache (when installed) keeps every object it compiled: restoring a file after its mutant, and a mutant
    # built in an earlier run, cost a cache lookup instead of a compile
    launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=" + (shutil.which("ccache") or "")]
    subprocess.run(["cmake", "-S", str(src), "-B", str(bld), "-DCMAKE_BUILD_TYPE=Release", *launcher], check=True, stdout=subprocess.DEVNULL)
    ok, log = build(bld, a.jobs)
    if not ok:
        print("mutants: the unchanged copy does not build:\n" + log, file=sys.stderr)
        return 2
    baseline, secs = validate(bld, scratch / "validate_baseline", a.timeout)
    passing = {k for k, v in (baseline or {}).items() if v == "pass"}
    print(f"mutants: baseline dem2d-validate: {len(baseline or {})} checks, {len(passing)} pass ({secs:.0f} s)", flush=True)
    results = []
    for m in mutants:
        path = src / m["file"]
        original = path.read_text()
        path.write_text(original.replace(m["find"], m["replace"]))
        try:
            ok, log = build(bld, a.jobs)
            if not ok:
                print(f"mutants: {m['id']} does not compile:\n{log}", file=sys.stderr)
                return 2
            verdicts, secs = validate(bld, scratch / "validate_mutant", a.timeout)
        finally:
            path.write_text(original)
        if verdicts is None:
            killers, how = sorted(passing), "timeout"
        else:
            killers = sorted(k for k in passing if verdicts.get(k) != "pass")
            how = "checks"
        results.append({**m, "killed": bool(killers), "killed_by": killers, "how": how, "seconds": round(secs, 1)})
        print(f"mutant {m['id']:32s} {'KILLED' if killers else 'SURVIVED'} by {len(killers)} check(s) ({secs:.0f} s)"
              + (f": {', '.join(killers[:4])}{' ...' if len(killers) > 4 else ''}" if killers else ""), flush=True)
    ok, _ = build(bld, a.jobs)  # leave the scratch build unchanged
    kills = {k: [r["id"] for r in results if k in r["killed_by"]] for k in sorted(passing)}
    unkilled = [k for k, v in kills.items() if not v]
    labelled = {k: invariants[k] for k in unkilled if k in invariants}
    unlabelled = [k for k in unkilled if k not in invariants]
    cannot_fail = sorted(k for k, v in (baseline or {}).items() if v != "pass")
    report = {"mutants": results, "checks": {k: {"killed": v, "invariant": invariants.get(k)} for k, v in kills.items()},
              "checks_that_cannot_fail": cannot_fail, "survivors": [r["id"] for r in results if not r["killed"]],
              "unlabelled_unkilled_checks": unlabelled, "complete": not a.only}
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "mutants.json").write_text(json.dumps(report, indent=1) + "\n")
    write_html(out / "index.html", report, baseline or {})
    write_markdown(out / "report.md", report)
    print(f"mutants: {sum(r['killed'] for r in results)}/{len(results)} killed; of {len(passing)} passing checks {len(passing) - len(unkilled)} "
          f"kill a mutant, {len(labelled)} are labelled invariants, {len(unlabelled)} neither; {out}/index.html")
    for k in unlabelled:
        print(f"  kills no mutant and is not labelled: {k}")
    return 0 if not report["survivors"] and not unlabelled else 1


def write_markdown(path, report):
    lines = ["# Mutants: planted physics defects and the checks that kill them", "",
             "| mutant | area | defect | killed by |", "|---|---|---|---|"]
    for r in report["mutants"]:
        lines.append(f"| `{r['id']}` | {r['area']} | {r['what']} | {len(r['killed_by'])}: {', '.join(r['killed_by'][:6])}{' ...' if len(r['killed_by']) > 6 else ''} |")
    lines += ["", "Checks that kill no mutant, labelled invariants:", ""]
    lines += [f"- `{k}`: {v['invariant']}" for k, v in report["checks"].items() if not v["killed"] and v["invariant"]]
    path.write_text("\n".join(lines) + "\n")


def write_html(path, report, baseline):
    e = html.escape
    out = ["<!doctype html><html><head><meta charset='utf-8'><title>dem2d mutants</title><style>body{font-family:DejaVu Sans,sans-serif;"
           "margin:1.5em}table{border-collapse:collapse;font-size:85%}td,th{border:1px solid #bbb;padding:2px 5px;vertical-align:top}"
           ".k{background:#dfd}.s{background:#fdd}</style></head><body><h1>Planted physics defects (make mutants)</h1>",
           "<p>Each defect of validation/mutants/mutants.toml is built into a copy of the source and dem2d-validate is run; a check "
           "kills it when it passes on the unchanged source and not with the defect.</p>",
           "<table><tr><th>mutant</th><th>area</th><th>defect</th><th>file</th><th>killed by</th></tr>"]
    for r in report["mutants"]:
        cls = "k" if r["killed"] else "s"
        out.append(f"<tr class='{cls}'><td><code>{e(r['id'])}</code></td><td>{e(r['area'])}</td><td>{e(r['what'])}</td><td><code>{e(r['file'])}</code></td>"
                   f"<td>{len(r['killed_by'])}: {e(', '.join(r['killed_by']))}</td></tr>")
    out.append("</table><h2>Every check that can fail, and the mutants it kills</h2><table><tr><th>check</th><th>mutants killed</th></tr>")
    for k, v in report["checks"].items():
        cell = e(", ".join(v["killed"])) if v["killed"] else (f"invariant: {e(v['invariant'])}" if v["invariant"] else "<b>NONE (not verified)</b>")
        out.append(f"<tr class='{'k' if v['killed'] or v['invariant'] else 's'}'><td><code>{e(k)}</code></td><td>{cell}</td></tr>")
    out.append("</table><h2>Checks that cannot fail</h2><p>" + e(", ".join(f"{k} ({baseline.get(k)})" for k in report["checks_that_cannot_fail"]))
               + "</p></body></html>")
    path.write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    sys.exit(main())
