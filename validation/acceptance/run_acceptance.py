"""`make acceptance SOLVER=NAME`: the acceptance cases (validation/acceptance/cases/) run through a solver's
adapter, beside dem2d through its own, into reports/acceptance/NAME/ (results.json in the project's results
schema, docs/schemas/results.schema.json, and index.html through the shared templates, reports/acceptance_page.py): per check the closed form, the tolerance, dem2d's
value, the solver's value under the adapter's mapping and under each other mapping variant, and the verdicts;
the cases and checks the solver cannot run (verdict "not tested", reports/vocabulary.py) with their reasons; the mapping and every mismatch it could not remove.

    python3 -m validation.acceptance.run_acceptance --solver lammps [--dem2d build/bin/dem2d]
        [--out reports/acceptance/lammps] [--work build/acceptance] [--cases ID ...] [--variants NAME,...]
    python3 -m validation.acceptance.run_acceptance --solver dem2d --compare-validate build/bin/dem2d-validate
Exit 0 when every case ran (a failed check of another solver is a finding, not an error); 2 when the solver
is not installed. With --compare-validate (solver dem2d) exit 1 when a mirrored check's value differs from
dem2d-validate's (relative 1e-9)."""
import argparse
import datetime
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from reports import acceptance_page, results_schema
from validation.acceptance import harness, lammps_mapping, spec
from validation.acceptance.dem2d_adapter import Dem2dAdapter

SECTION = {"id": "acceptance", "title": "Acceptance of another solver: the analytic contact-law cases",
           "text": "Each case is a solver-neutral spec (validation/acceptance/cases/): the scene in dem2d's keys, the probes, the "
                   "measurement (shared by every solver, validation/acceptance/measures.py), the closed form and the tolerance with "
                   "their sources. An adapter translates each run into the solver's input or refuses it with its reason; dem2d runs "
                   "through the same interface. docs/acceptance.md describes the harness, docs/lammps_mapping.md the LAMMPS mapping."}


def adapter_for(name, variant, dem2d):
    if name == "dem2d":
        return Dem2dAdapter(dem2d)
    if name == "lammps":
        from validation.acceptance.lammps_adapter import LammpsAdapter
        return LammpsAdapter(lammps_mapping.VARIANTS[variant])
    raise SystemExit(f"acceptance: no adapter for solver '{name}' (known: dem2d, lammps)")


def run_all(adapter, cases, work):
    return {c.id: harness.run_case(c, adapter, Path(work) / adapter.name / getattr(getattr(adapter, "variant", None), "name", "")) for c in cases}


def check_rows(cases, primary, dem2d_res, variants):
    """results.json checks: the primary solver's result of every check, with dem2d's and the variants' beside it."""
    rows = []
    for c in cases:
        pr = primary[c.id]
        by_id = lambda res: {r["spec"]["id"]: r for r in res[c.id].checks} if c.id in res else {}
        d = by_id(dem2d_res) if dem2d_res else {}
        vs = {name: by_id(res) for name, res in variants.items()}
        if pr.refused:
            rows.append(_row(c, {"id": "case", "title": c.title, "mode": "info", "unit": "-"}, {"verdict": "not tested", "reason": pr.refused},
                             pr, None, {}))
            continue
        for r in pr.checks:
            k = r["spec"]
            rows.append(_row(c, k, r, pr, d.get(k["id"]), {n: v.get(k["id"]) for n, v in vs.items()}))
    return rows


def _num(x):
    return x if isinstance(x, (int, float)) and not isinstance(x, bool) and x == x and abs(x) != float("inf") else None


def _row(case, k, r, pr, d, variants):
    verdict = r.get("verdict", "not tested")
    row = {"id": f"acceptance.{case.id}.{k['id']}", "section": "acceptance", "case": f"acceptance.{case.id}", "kind": "closed form",
           "title": k.get("title", ""), "measured": _num(r.get("measured")), "reference": _num(r.get("reference")), "unit": k.get("unit", "-"),
           "tolerance": _num(r.get("tolerance")), "tolerance_mode": k.get("mode", "info"), "error": _num(r.get("error")),
           "pass": bool(r.get("pass", False)) if verdict != "info" else True, "verdict": verdict,
           "reference_source": k.get("reference_source", "-"), "tolerance_source": k.get("tolerance_source", "-"),
           "notes": r.get("reason") or k.get("notes", ""), "mirrors": f"{case.mirrors}.{k['id']}" if case.mirrors and not k.get("new") else "",
           "mismatches": pr.mismatches}
    if d is not None:
        row["dem2d_measured"], row["dem2d_verdict"] = _num(d.get("measured")), d.get("verdict")
    row["variants"] = {n: {"measured": _num(v.get("measured")) if v else None, "verdict": v.get("verdict") if v else "not tested",
                           "notes": (v or {}).get("reason", "")} for n, v in variants.items()}
    return row


def refused_cases(adapter):
    out = []
    for c in spec.not_expressible():
        reasons = [adapter.refuse_need(n) for n in c["needs"]]
        reasons = [r for r in reasons if r]
        out.append({"case": c["id"], "title": c["title"], "needs": c["needs"],
                    "reason": "; ".join(dict.fromkeys(reasons)) if reasons else "runs in dem2d-validate (the C++ case of this id)"})
    return out


def compare_with_validate(dem2d_res, cases, validate_bin):
    """Every mirrored check's dem2d value through the adapter against dem2d-validate's (the same case run by the
    C++ harness): [(check id, adapter value, validate value, relative difference)]."""
    wanted = sorted({c.mirrors for c in cases if c.mirrors})
    with tempfile.TemporaryDirectory() as tmp:
        args = [validate_bin, "--out", tmp] + sum((["--case", w] for w in wanted), [])
        subprocess.run(args, stdout=subprocess.DEVNULL, check=False)
        validate = {ch["id"]: ch for ch in json.loads((Path(tmp) / "results.json").read_text())["checks"]}
    out = []
    for c in cases:
        for r in dem2d_res[c.id].checks:
            k = r["spec"]
            if not c.mirrors or k.get("new"):
                continue
            vid = f"{c.mirrors}.{k['id']}"
            v = validate.get(vid)
            a = r.get("measured")
            b = v["measured"] if v else None
            if a is None or b is None:
                out.append((vid, a, b, float("inf")))
                continue
            diff = abs(a - b) / max(abs(a), abs(b)) if max(abs(a), abs(b)) > 0 else 0.0
            tol = k.get("tolerance")
            if k.get("mode") == "absolute" and isinstance(tol, float) and tol > 0 and abs(a - b) <= 1e-3 * tol:
                diff = 0.0  # both round-off, far below the check's absolute tolerance (e.g. a momentum change of 1e-17)
            out.append((vid, a, b, diff))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--solver", default="lammps")
    ap.add_argument("--dem2d", default="build/bin/dem2d")
    ap.add_argument("--out", default=None)
    ap.add_argument("--work", default="build/acceptance")
    ap.add_argument("--cases", nargs="*", default=None)
    ap.add_argument("--variants", default="no_tangential_dashpot,no_limit_damping,sphere_inertia")
    ap.add_argument("--compare-validate", default=None, help="(solver dem2d) dem2d-validate binary to compare the mirrored checks with")
    a = ap.parse_args(argv)
    out = Path(a.out or f"reports/acceptance/{a.solver}")
    cases = spec.load_cases(a.cases)
    dem2d = Dem2dAdapter(a.dem2d)
    if a.solver == "lammps":
        from validation.acceptance.lammps_runner import lmp_path
        if not lmp_path():
            print("acceptance: lmp is not installed (Debian package lammps: scripts/install_deps.sh)", file=sys.stderr)
            return 2
    dem2d_res = run_all(dem2d, cases, a.work)
    if a.solver == "dem2d":
        primary, adapter, variants = dem2d_res, dem2d, {}
    else:
        adapter = adapter_for(a.solver, "closest", a.dem2d)
        primary = run_all(adapter, cases, a.work)
        variants = {}
        for name in [v for v in a.variants.split(",") if v]:
            variants[name] = run_all(adapter_for(a.solver, name, a.dem2d), cases, a.work)
    rows = check_rows(cases, primary, dem2d_res, variants)
    solver = {"name": adapter.name, "version": adapter.version(), "git": dem2d.version(), "build": "Release", "mapping": adapter.mapping(),
              "variants": {n: lammps_mapping.VARIANTS[n].title for n in variants}}
    results = {"title": f"dem2d acceptance report: {adapter.name}", "generated_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
               "solver": solver, "profile": "acceptance", "sections": [SECTION], "checks": rows, "figures": [],
               "refused_cases": refused_cases(adapter),
               "provenance": [{"case": c.id, "spec": f"validation/acceptance/cases/{c.source}", "mirrors": c.mirrors or "-",
                               "mismatches": "; ".join(primary[c.id].mismatches) or "-"} for c in cases]}
    comparison = None
    if a.solver == "dem2d" and a.compare_validate:
        comparison = compare_with_validate(dem2d_res, cases, a.compare_validate)
        results["dem2d_validate_comparison"] = [{"check": i, "adapter": x, "dem2d_validate": y, "relative_difference": d if d != float("inf") else None}
                                                for i, x, y, d in comparison]
    problems = results_schema.validate(results)
    if problems:
        raise SystemExit("acceptance: results.json does not follow the schema: " + "; ".join(problems[:5]))
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    (out / "index.html").write_text(acceptance_page.html(results), encoding="utf-8")
    counts = {}
    for r in rows:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    print(f"acceptance {adapter.name}: " + ", ".join(f"{n} {v}" for v, n in sorted(counts.items())) + f"; {out}/index.html")
    for c in cases:
        vs = [r for r in rows if r["case"] == f"acceptance.{c.id}" and r["verdict"] in ("pass", "fail")]
        print(f"  {c.id:28s} {sum(r['verdict'] == 'pass' for r in vs)}/{len(vs)} pass"
              + "".join(f"; {n}: {sum(r['variants'][n]['verdict'] == 'pass' for r in vs)}" for n in variants))
    if comparison is not None:
        worst = max((d for *_, d in comparison), default=0.0)
        bad = [x for x in comparison if x[3] > 1e-9]
        print(f"dem2d through the adapter against dem2d-validate: {len(comparison)} mirrored checks, largest relative difference {worst:.3g}")
        for i, x, y, d in bad:
            print(f"  DIFFERS {i}: adapter {x!r}, dem2d-validate {y!r} (relative {d:.3g})")
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
