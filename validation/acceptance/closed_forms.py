"""The references of the acceptance cases: closed forms of the linear spring-dashpot contact with a Coulomb
slider, evaluated from a run's scene (the spec's `reference = {closed_form = NAME, ...}` calls NAME here with
the case context and the spec's other keys). Each formula's derivation and source is in the case file's
comment and in the dem2d-validate case it restates (validation/analytic/*.cpp)."""
import math

from validation.acceptance.scene_model import disc_mass, inertia, law_of


def value(ctx, value):
    return value


def zero(ctx):
    return 0.0


def initial(ctx, run, disc, key):
    return ctx.scene(run)["disc"][disc].get(key, 0.0)


def _impact_omega0(ctx, run):
    """omega0 = sqrt(kn / m_eff): m for a disc on a wall, m/2 for two equal discs (normal_impact.cpp)."""
    s = ctx.scene(run)
    m = disc_mass(s, s["disc"][0]["radius_m"])
    return math.sqrt(law_of(s)["kn"] / (m if len(s["disc"]) == 1 else 0.5 * m))


def contact_duration(ctx, run):
    return math.pi / _impact_omega0(ctx, run)


def peak_overlap_undamped(ctx, run):
    s = ctx.scene(run)
    d = s["disc"]
    v_in = -d[0].get("vy_m_s", 0.0) if len(d) == 1 else d[0].get("vx_m_s", 0.0) - d[1].get("vx_m_s", 0.0)
    return v_in / _impact_omega0(ctx, run)


def restitution_no_tension(ctx, zeta):
    """e = exp(-zeta w0 t_F), w0 t_F = 2 arccos(zeta) / sqrt(1 - zeta^2): the contact ends when the force
    returns to zero (Schwager & Poschel 2007)."""
    if zeta == 0:
        return 1.0
    w0tf = 2.0 * math.acos(zeta) / math.sqrt(1.0 - zeta * zeta)
    return math.exp(-zeta * w0tf)


def _spin_impact(ctx, run):
    s = ctx.scene(run)
    d = s["disc"][0]
    return -d["vy_m_s"], law_of(s)["mu"], d["radius_m"], d["omega_rad_s"]


def gross_sliding_tangential_velocity(ctx, run, e):
    vn, mu, r, w0 = _spin_impact(ctx, run)
    return mu * (1 + e) * vn


def gross_sliding_rim_speed(ctx, run, e):
    vn, mu, r, w0 = _spin_impact(ctx, run)
    return w0 * r - 2 * mu * (1 + e) * vn


def normal_rebound(ctx, run, e):
    return e * _spin_impact(ctx, run)[0]


def _incline(ctx, run):
    s = ctx.scene(run)
    nx, ny = s["wall"][0]["normal"]
    th = math.atan2(-nx, ny)
    return th, law_of(s)["mu"], -s["domain"]["gravity_m_s2"][1], s["disc"][0]["radius_m"]


def incline_acceleration(ctx, run):
    """Rolling (tan theta < 3 mu): a = 2/3 g sin theta; sliding: a = g (sin theta - mu cos theta)."""
    th, mu, g, r = _incline(ctx, run)
    return (2.0 / 3.0) * g * math.sin(th) if math.tan(th) < 3 * mu else g * (math.sin(th) - mu * math.cos(th))


def incline_angular_acceleration(ctx, run):
    """Rolling: alpha = a / r; sliding: alpha = 2 mu g cos(theta) / r (I = m r^2 / 2)."""
    th, mu, g, r = _incline(ctx, run)
    return incline_acceleration(ctx, run) / r if math.tan(th) < 3 * mu else 2.0 * mu * g * math.cos(th) / r


def _drag(ctx, run):
    s = ctx.scene(run)
    floor, slider = s["wall"][0], s["wall"][1]
    law = law_of(s, floor)
    return -slider["load_N"][1], law["mu"], law["kt"], slider["velocity_m_s"][0]


def drag_onset_time(ctx, run):
    N, mu, kt, v = _drag(ctx, run)
    return mu * N / (kt * v)


def drag_sliding_work(ctx, run):
    """W = mu N s, s = (slider displacement) - mu N / kt (incline_and_drag.cpp)."""
    N, mu, kt, v = _drag(ctx, run)
    s = ctx.trace(run).totals["wall.slider.dx_m"] - mu * N / kt
    return mu * N * s


def drag_dissipation_tolerance(ctx, run):
    N, mu, kt, v = _drag(ctx, run)
    return 0.5 * mu * N * v * ctx.trace(run).dt


def wall_load(ctx, run, wall):
    w = next(x for x in ctx.scene(run)["wall"] if x["name"] == wall)
    return -w["load_N"][1]


def _spinning(ctx, run):
    """Disc B (1) between A (0) and C (2) on the y axis: centre distance d, lever arm a = d/2 (equal discs),
    fn = kn (2 r - d)."""
    s = ctx.scene(run)
    A, B = s["disc"][0], s["disc"][1]
    d = B["y_m"] - A["y_m"]
    law = law_of(s)
    fn = law["kn"] * (A["radius_m"] + B["radius_m"] - d)
    a = 0.5 * (d + B["radius_m"] - A["radius_m"])
    return law, fn, a, B["radius_m"]


def spinning_contact_work(ctx, run, contacts):
    """contacts x mu fn (a theta_B - mu fn / kt): theta_B from the trace (B's rotation since the start)."""
    law, fn, a, r = _spinning(ctx, run)
    theta = ctx.trace(run).disc(1)["theta"]
    slip = a * (theta[-1] - theta[0]) - law["mu"] * fn / law["kt"]
    return contacts * law["mu"] * fn * slip


def spinning_deceleration(ctx, run):
    law, fn, a, r = _spinning(ctx, run)
    return -2.0 * a * law["mu"] * fn / inertia(ctx.scene(run), r)


def free_flight_x(ctx, run, disc):
    """x0 + v t at the end of the run (periodic_seam.cpp (a))."""
    d = ctx.scene(run)["disc"][disc]
    return d["x_m"] + d.get("vx_m_s", 0.0) * ctx.trace(run).disc(disc)["t"][-1]


def _between_walls(ctx, run):
    s = ctx.scene(run)
    d, floor = s["disc"][0], s["wall"][0]
    delta = d["radius_m"] - (d["y_m"] - floor["point_m"][1])
    law = law_of(s, floor)
    return law, law["kn"] * delta, d["radius_m"] - 0.5 * delta, d["radius_m"]


def spinning_wall_work(ctx, run):
    """2 mu fn (a theta - mu fn / kt), a = r - delta/2 (disc_disc_sliding_work.cpp, disc_wall_sliding)."""
    law, fn, a, r = _between_walls(ctx, run)
    theta = ctx.trace(run).disc(0)["theta"]
    return 2 * law["mu"] * fn * (a * (theta[-1] - theta[0]) - law["mu"] * fn / law["kt"])


def spinning_wall_deceleration(ctx, run):
    law, fn, a, r = _between_walls(ctx, run)
    return -2.0 * a * law["mu"] * fn / inertia(ctx.scene(run), r)
