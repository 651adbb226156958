"""Runs the acceptance cases through one adapter: resolves each run (scene, time step, probes), translates
and executes it, and evaluates every check with the shared measurements and closed forms. A refusal (of a
case, a run or a check) is a result with its reason, never a pass."""
import math
from dataclasses import dataclass, field
from pathlib import Path

from validation.acceptance import closed_forms, measures, scene_generators
from validation.acceptance.adapter import Refused, ResolvedRun
from validation.acceptance.scene_model import apply_overrides, disc_mass, law_of, load_scene, resolve_time


def resolve_run(run):
    """The solver-neutral run: the scene file, its discs generator, its transform, the `set` overrides and the
    time-step rule applied, in that order; dt and the step count as dem2d derives them."""
    scene = load_scene(run["scene"])
    if "discs" in run:
        scene["disc"] = scene_generators.generate(run["discs"], scene)
    if "transform" in run:
        scene = scene_generators.transform(run["transform"], scene)
    scene = apply_overrides(scene, run.get("set"))
    rule = run.get("time_step")
    t = dict(scene["time"])
    if rule is None:
        dt, _ = resolve_time(scene)
    else:
        r = scene["disc"][0]["radius_m"]
        m = disc_mass(scene, r)
        kn = law_of(scene)["kn"]
        if "steps_per_contact" in rule:
            if rule.get("form") == "pi_sqrt_m_over_k":  # oblique_impact.cpp: pi sqrt(m / kn) / N
                dt = math.pi * math.sqrt(m / kn) / rule["steps_per_contact"]
            else:  # normal_impact.cpp collide(): (pi / omega0) / N, omega0 = sqrt(kn / m_eff)
                m_eff = m if len(scene["disc"]) == 1 else 0.5 * m
                dt = (math.pi / math.sqrt(kn / m_eff)) / rule["steps_per_contact"]
        else:  # convergence_and_stability.cpp overlap_error(): period / N, duration = a period / b
            period = 2 * math.pi / math.sqrt(kn / m)
            dt = period / rule["steps_per_period"]
            a, b = rule["duration_periods"]
            t["duration_s"] = a * period / b
    scene["time"] = {"dt_s": dt, "duration_s": t["duration_s"]}
    steps = max(1, math.ceil(t["duration_s"] / dt - 1e-9))
    probes = list(range(len(scene["disc"]))) if run.get("probes") == "all" else list(run.get("probes", []))
    interval = run.get("probe_interval", 1)
    if interval == "start_and_end":
        interval = steps
    return ResolvedRun(run["id"], scene, dt, steps, probes, int(interval), list(run.get("walls", [])))


@dataclass
class Context:
    """What a measurement or closed form reads: the resolved runs' scenes and their traces."""
    resolved: dict
    traces: dict
    cache: dict = field(default_factory=dict)

    def scene(self, run):
        return self.resolved[run].scene

    def trace(self, run):
        if run not in self.traces:
            raise measures.NotMeasurable(f"run {run} did not run")
        return self.traces[run]


def _call(module, spec, ctx, key):
    params = {k: v for k, v in spec.items() if k != key}
    return getattr(module, spec[key])(ctx, **params)


def evaluate(check, ctx):
    """(measured, reference, tolerance) of one check."""
    measured = _call(measures, check["measure"], ctx, "what")
    ref = check.get("reference")
    if ref is None:
        reference = None
    elif "measured" in ref:
        reference = _call(measures, ref["measured"], ctx, "what")
    else:
        reference = _call(closed_forms, ref, ctx, "closed_form")
    tol = check.get("tolerance")
    if isinstance(tol, dict):
        tol = _call(closed_forms, tol, ctx, "closed_form")
    return measured, reference, tol


def verdict(mode, measured, reference, tolerance):
    """(error, pass) as dem2d-validate computes them (validation/harness/validation_case.cpp)."""
    if mode == "info":
        return None, True
    if mode == "relative":
        err = abs(measured - reference) / abs(reference)
    elif mode == "absolute":
        err = abs(measured - reference)
    else:
        err = measured - reference
        ok = math.isfinite(measured) and (measured <= reference if mode == "at_most" else measured >= reference)
        return err, ok
    return err, math.isfinite(err) and err <= tolerance


@dataclass
class CaseResult:
    case: object
    checks: list            # dicts: id, measured, reference, tolerance, error, pass, verdict, reason
    refused: str = ""       # the whole case refused, with the reason
    mismatches: list = field(default_factory=list)


def run_case(case, adapter, work):
    """Every run of the case through the adapter, then every check."""
    for need in case.needs:
        reason = adapter.refuse_need(need)
        if reason:
            return CaseResult(case, [], refused=reason)
    resolved = {rid: resolve_run(r) for rid, r in case.runs.items()}
    traces, refusals, mismatches = {}, {}, []
    for rid, run in resolved.items():
        try:
            tr = adapter.translate(run)
        except Refused as e:
            refusals[rid] = str(e)
            continue
        for m in tr.mismatches:
            if m not in mismatches:
                mismatches.append(m)
        traces[rid] = adapter.execute(tr, Path(work) / case.id / rid)
    ctx = Context(resolved, traces)
    results = []
    for check in case.checks:
        res = {"spec": check, "measured": None, "reference": None, "tolerance": check.get("tolerance"), "error": None}
        reason = next((adapter.refuse_need(n) for n in check.get("needs", []) if adapter.refuse_need(n)), None)
        if not reason:
            runs = _runs_of(check)
            reason = next((f"run {r}: {refusals[r]}" for r in runs if r in refusals), None)
        if reason:
            res.update({"verdict": "not tested", "pass": False, "reason": reason})
            results.append(res)
            continue
        try:
            measured, reference, tol = evaluate(check, ctx)
        except measures.NotMeasurable as e:
            res.update({"verdict": "not tested", "pass": False, "reason": str(e)})
            results.append(res)
            continue
        err, ok = verdict(check["mode"], measured, reference, tol)
        res.update({"measured": measured, "reference": reference, "tolerance": tol, "error": err, "pass": ok,
                    "verdict": "info" if check["mode"] == "info" else ("pass" if ok else "fail"), "reason": ""})
        results.append(res)
    return CaseResult(case, results, mismatches=mismatches)


def _runs_of(check):
    out = []
    for part in (check.get("measure", {}), check.get("reference") or {}):
        for k in ("run", "coarse", "fine"):
            if k in part:
                out.append(part[k])
        if "measured" in part:
            out += _runs_of({"measure": part["measured"]})
    return out
