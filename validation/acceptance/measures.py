"""The measurements of the acceptance cases, shared by every solver: each reads the traces
(validation/acceptance/trace.py) of a case's runs and the resolved runs' scenes, never a solver's internals.
A measurement named in a spec's `measure = {what = NAME, ...}` is the function NAME here, called with the
case context and the spec's other keys. Where a measurement restates a dem2d-validate one, it follows the C++
step for step (named beside it), so dem2d's values through the adapter equal dem2d-validate's."""
import math

from validation.acceptance import closed_forms as cf


class NotMeasurable(Exception):
    """The trace lacks what the measurement needs (e.g. the solver keeps no sliding work)."""


def _col(ctx, run, disc, field):
    values = ctx.trace(run).disc(disc)[field]
    if values and values[-1] is None:
        raise NotMeasurable(f"{ctx.trace(run).solver} gives no '{field}' for disc {disc}")
    return values


# ---- two-body impacts (validation/analytic/impact_measures.cpp, normal_impact.cpp collide()) ----------------

def _overlap_and_force(ctx, run):
    """Per probe step the overlap and the normal contact force (>= 0) of the run's contact: disc-disc (discs 0,
    1 head-on along x: force = fx of disc 1) or disc-wall (disc 0 on the floor y = 0: force = fy of disc 0)."""
    tr = ctx.trace(run)
    scene = ctx.scene(run)
    if len(scene["disc"]) == 1:
        r = scene["disc"][0]["radius_m"]
        y = tr.disc(0)["y"]
        fy = tr.disc(0)["fy"]
        overlap = [r - v for v in y]
        force = [f if f > 0 else 0.0 for f in fy]
    else:
        a, b = tr.disc(0), tr.disc(1)
        ra, rb = scene["disc"][0]["radius_m"], scene["disc"][1]["radius_m"]
        overlap = [ra + rb - math.hypot(xb - xa, yb - ya) for xa, ya, xb, yb in zip(a["x"], a["y"], b["x"], b["y"])]
        force = [f if f > 0 else 0.0 for f in b["fx"]]
    force = [f if d > 0 else 0.0 for f, d in zip(force, overlap)]
    return tr.disc(0)["t"], overlap, force


def impact(ctx, run):
    """The contact's start and end (linear interpolation of the overlap, then of the force, through zero),
    the peak overlap (parabola through the largest sample and its neighbours) and the separation speed read
    at the first probe step after the overlap has ended (record_impact in impact_measures.cpp; the speed is
    read once the discs no longer overlap, where a dashpot that pulled during separation has done so)."""
    key = ("impact", run)
    if key in ctx.cache:
        return ctx.cache[key]
    t, overlap, force = _overlap_and_force(ctx, run)
    rec = {"t_start": 0.0, "t_end": 0.0, "peak_overlap": 0.0, "peak_force": 0.0, "ended": False, "end_index": None}
    in_contact = False
    ds = []
    prev_t, prev_f = t[0], 0.0
    for k in range(1, len(t)):
        tk, d, f = t[k], overlap[k], force[k]
        if not in_contact and f > 0:
            in_contact = True
            d_prev = ds[-1] if ds else 0.0
            rec["t_start"] = prev_t + (tk - prev_t) * (0.0 - d_prev) / (d - d_prev)
            ds = []
        if in_contact:
            ds.append(d)
            rec["peak_force"] = max(rec["peak_force"], f)
            if f <= 0:
                rec["t_end"] = prev_t + (tk - prev_t) * prev_f / (prev_f - f)
                rec["ended"] = True
                rec["end_index"] = k
                break
        else:
            ds = [d]
        prev_t, prev_f = tk, f
    m = max(range(len(ds)), key=lambda j: (ds[j], -j)) if ds else 0
    if 0 < m < len(ds) - 1:
        a, b, c = ds[m - 1], ds[m], ds[m + 1]
        denom = a - 2 * b + c
        rec["peak_overlap"] = b - 0.125 * (a - c) * (a - c) / denom if denom != 0 else b
    elif ds:
        rec["peak_overlap"] = ds[m]
    if not rec["ended"]:
        raise NotMeasurable(f"run {run}: the contact did not end within the run")
    # the separation speed once the overlap has ended
    sep = next((k for k in range(rec["end_index"], len(t)) if overlap[k] <= 0), None)
    if sep is None:
        raise NotMeasurable(f"run {run}: the discs still overlap at the end of the run")
    tr, scene = ctx.trace(run), ctx.scene(run)
    if len(scene["disc"]) == 1:
        rec["v_in"] = -scene["disc"][0].get("vy_m_s", 0.0)
        rec["v_out"] = tr.disc(0)["vy"][sep]
    else:
        rec["v_in"] = scene["disc"][0].get("vx_m_s", 0.0) - scene["disc"][1].get("vx_m_s", 0.0)
        rec["v_out"] = tr.disc(1)["vx"][sep] - tr.disc(0)["vx"][sep]
    ctx.cache[key] = rec
    return rec


def impact_duration(ctx, run):
    r = impact(ctx, run)
    return r["t_end"] - r["t_start"]


def impact_peak_overlap(ctx, run):
    return impact(ctx, run)["peak_overlap"]


def impact_restitution(ctx, run):
    r = impact(ctx, run)
    return r["v_out"] / r["v_in"]


def restitution_error(ctx, run, zeta):
    e, ref = impact_restitution(ctx, run), cf.restitution_no_tension(ctx, zeta)
    return abs(e - ref) / ref


def restitution_order(ctx, coarse, fine, zeta):
    return math.log10(restitution_error(ctx, coarse, zeta) / restitution_error(ctx, fine, zeta))


# ---- values at the end of a run -------------------------------------------------------------------------------

def final(ctx, run, disc, field):
    return _col(ctx, run, disc, field)[-1]


def final_abs(ctx, run, disc, field):
    return abs(final(ctx, run, disc, field))


def final_rim_speed(ctx, run, disc):
    return final(ctx, run, disc, "omega") * ctx.scene(run)["disc"][disc]["radius_m"]


def final_total(ctx, run, total):
    totals = ctx.trace(run).totals
    if total not in totals:
        raise NotMeasurable(f"{ctx.trace(run).solver} books no '{total}'")
    return totals[total]


def final_total_sum(ctx, run, totals):
    return sum(final_total(ctx, run, t) for t in totals)


def final_wall_force(ctx, run, wall, component, sign=1.0):
    return sign * final_total(ctx, run, f"wall.{wall}.{component}_N")


def final_unwrapped_x(ctx, run, disc):
    W = ctx.scene(run)["domain"]["periodic_width_m"]
    return final(ctx, run, disc, "x") + final(ctx, run, disc, "x_image") * W


def separation_speed(ctx, run, a, b, closing_speed):
    return (final(ctx, run, b, "vx") - final(ctx, run, a, "vx")) / closing_speed


def peak_force(ctx, run, disc):
    tr = ctx.trace(run).disc(disc)
    return max(math.hypot(fx, fy) for fx, fy in zip(tr["fx"][1:], tr["fy"][1:]))


# ---- the incline (incline_and_drag.cpp incline()) ----------------------------------------------------------------

def _incline_rates(ctx, run, t1):
    """From the first step at t1 - dt/2 or later to the first at the duration - dt/2 or later; the downhill
    direction t = (-ny, nx) of the wall normal as the scene gives it."""
    tr, scene = ctx.trace(run).disc(0), ctx.scene(run)
    nx, ny = scene["wall"][0]["normal"]
    tx, ty = -ny, nx
    dt = ctx.trace(run).dt
    k1 = next(k for k, t in enumerate(tr["t"]) if t >= t1 - 0.5 * dt)
    k2 = next(k for k, t in enumerate(tr["t"]) if t >= scene["time"]["duration_s"] - 0.5 * dt)
    u = [vx * tx + vy * ty for vx, vy in zip(tr["vx"], tr["vy"])]
    span = tr["t"][k2] - tr["t"][k1]
    return (u[k2] - u[k1]) / span, (tr["omega"][k2] - tr["omega"][k1]) / span


def incline_acceleration(ctx, run, t1):
    return _incline_rates(ctx, run, t1)[0]


def incline_angular_acceleration(ctx, run, t1):
    return _incline_rates(ctx, run, t1)[1]


# ---- sliding work -------------------------------------------------------------------------------------------------

def drag_work_before_onset(ctx, run, disc):
    """The largest sliding work of the dragged disc at the steps before t = mu N / (kt v) - dt
    (incline_and_drag.cpp drag_sliding_work())."""
    onset = cf.drag_onset_time(ctx, run)
    tr = ctx.trace(run)
    w = _col(ctx, run, disc, "sliding_work")
    return max([0.0] + [x for t, x in zip(tr.disc(disc)["t"], w) if t < onset - tr.dt])


def angular_acceleration(ctx, run, disc, from_step_divisor):
    """(omega_end - omega_1) / (t_end - t_1), step 1 = steps // divisor (disc_disc_sliding_work.cpp)."""
    tr = ctx.trace(run).disc(disc)
    k1 = tr["step"].index(float(ctx.trace(run).steps // from_step_divisor))
    return (tr["omega"][-1] - tr["omega"][k1]) / (tr["t"][-1] - tr["t"][k1])


# ---- convergence (convergence_and_stability.cpp overlap_error()) ------------------------------------------------------

def overlap_error(ctx, run, g, zeta):
    scene, tr = ctx.scene(run), ctx.trace(run).disc(0)
    r = scene["disc"][0]["radius_m"]
    m = cf.disc_mass(scene, r)
    kn = scene["material"]["kn_N_m"]
    omega, ds = math.sqrt(kn / m), m * g / kn
    A = 0.5 * ds
    t = tr["t"][-1]
    wd = omega * math.sqrt(1 - zeta * zeta)
    exact = ds + A * math.exp(-zeta * omega * t) * (math.cos(wd * t) + zeta / math.sqrt(1 - zeta * zeta) * math.sin(wd * t))
    return abs((r - tr["y"][-1]) - exact) / A


def convergence_order(ctx, coarse, fine, g, zeta):
    return math.log2(overlap_error(ctx, coarse, g, zeta) / overlap_error(ctx, fine, g, zeta))


# ---- momentum and shape of free systems ---------------------------------------------------------------------------

def _momenta(ctx, run, k):
    scene, tr = ctx.scene(run), ctx.trace(run)
    px = py = scale = 0.0
    for i, d in enumerate(scene["disc"]):
        m = cf.disc_mass(scene, d["radius_m"])
        vx, vy = tr.disc(i)["vx"][k], tr.disc(i)["vy"][k]
        px += m * vx
        py += m * vy
        scale += m * math.hypot(vx, vy)
    return px, py, scale


def momentum_change(ctx, run, component):
    """(p_end - p_0) / sum m |v|_0 along x or y (periodic_seam.cpp (c))."""
    px0, py0, s0 = _momenta(ctx, run, 0)
    px1, py1, _ = _momenta(ctx, run, -1)
    return (px1 - px0) / s0 if component == "x" else (py1 - py0) / s0


def momentum_change_norm(ctx, run):
    px0, py0, s0 = _momenta(ctx, run, 0)
    px1, py1, _ = _momenta(ctx, run, -1)
    return math.hypot(px1 - px0, py1 - py0) / s0


def kinetic_energy_lost(ctx, run):
    scene, tr = ctx.scene(run), ctx.trace(run)

    def ke(k):
        e = 0.0
        for i, d in enumerate(scene["disc"]):
            r = d["radius_m"]
            m = cf.disc_mass(scene, r)
            e += 0.5 * m * (tr.disc(i)["vx"][k] ** 2 + tr.disc(i)["vy"][k] ** 2) + 0.25 * m * r * r * tr.disc(i)["omega"][k] ** 2
        return e

    return (ke(0) - ke(-1)) / ke(0)


def largest_distance_change(ctx, run):
    """Largest |d_ij(t) - d_ij(0)| / d_ij(0) over every pair of probed discs and probe step."""
    tr = ctx.trace(run)
    ids = sorted(tr.discs)
    worst = 0.0
    for a in range(len(ids)):
        for b in range(a + 1, len(ids)):
            A, B = tr.disc(ids[a]), tr.disc(ids[b])
            d = [math.hypot(xb - xa, yb - ya) for xa, ya, xb, yb in zip(A["x"], A["y"], B["x"], B["y"])]
            worst = max(worst, max(abs(x - d[0]) / d[0] for x in d))
    return worst
