"""LAMMPS 29Sep2021 (Debian's `lmp`) through the acceptance interface. The mapping of the physics is
validation/acceptance/lammps_mapping.py (docs/lammps_mapping.md); this file maps a resolved scene onto a
LAMMPS input (generated per run, never written by hand) and reads its dumps back into a trace.

Scene elements and how they map (anything else is refused with the reason):
  discs           atoms of atom_style sphere in a 2D box (dimension 2, z periodic, enforce2d); periodic x
                  when the scene is periodic; velocities and spins from the scene
  flat walls      fix wall/gran granular (xplane / yplane); a single tilted wall is made horizontal by
                  turning the whole scene (positions, velocities, gravity) and the trace is turned back
  wall velocity   along the wall: the `shear` keyword; across it: refused (fix wall/gran moves only sinusoidally)
  glue, fixed wall    the glued discs are frozen atoms (not integrated; their own wall is left out)
  glue, load wall     a load wall that only touches its glued discs: the wall is left out, its discs carry
                      its load (fix addforce), move along it at its tangential speed (fix setforce on that
                      component) and do not turn (fix nve, not nve/sphere)
  gravity         fix gravity on the integrated discs
  probes          dump custom every probe interval: x, y, ix, v, omega, the contact force stored before
                  gravity and the load fixes (fix store/force) and the torque; theta integrated here from
                  omega and the torque as nve/sphere does, when the dump is every step
  sliding work    LAMMPS keeps none: reconstructed for contacts the scene shows to stay closed (a dragged
                  disc on a wall, a free disc between frozen discs) from LAMMPS's own force law:
                  xi = (|ft| - m_eff gamma_t |vt|) / kt, and at Coulomb's limit dW = |ft| (xi_prev + |vt| dt - xi)
Refused: bonds, clusters, damage, sawtooth walls, servo walls, load walls touching free discs."""
import math
from pathlib import Path

from validation.acceptance import lammps_mapping as lm
from validation.acceptance.adapter import Adapter, Refused, Translation
from validation.acceptance.lammps_runner import lammps_version, lmp_path, run_lammps
from validation.acceptance.scene_model import disc_mass, law_of
from validation.acceptance.trace import Trace

REFUSED_NEEDS = {
    "energy_ledger": "LAMMPS 29Sep2021's granular styles book no frictional or viscous dissipation (no energy ledger)",
    "bonds": "LAMMPS 29Sep2021 has no bond with normal and tangential springs at a shared contact point (bond_style harmonic "
             "is a central spring; the BPM bonds came in a later version)",
    "clusters": "LAMMPS 29Sep2021 has no breakable bonded clusters",
    "declustering": "LAMMPS 29Sep2021 has no declustering (Table 1 or rigid sub-assemblies)",
    "sliding_work_damage": "LAMMPS 29Sep2021 has no breakage criterion on the sliding work (Eq. 1)",
    "overstress_damage": "LAMMPS 29Sep2021 has no breakable bonded clusters (no overstress criterion)",
    "breakage_factor": "LAMMPS 29Sep2021 has no clusters, so no breakage factor",
    "glued_walls": "LAMMPS 29Sep2021 glues discs to a wall only in the two cases this adapter maps (frozen on a fixed wall, "
                   "dragged by a load wall); the case needs the general form",
    "load_walls": "LAMMPS 29Sep2021's fix wall/gran has no wall under a dead load (free along its normal)",
    "blow_up_detection": "LAMMPS reports lost atoms, not a blow-up with the step and the disc",
}


class LammpsAdapter(Adapter):
    name = "lammps"

    def __init__(self, variant=lm.CLOSEST, lmp=None):
        self.variant = variant
        self.lmp = lmp or lmp_path()

    def version(self):
        return lammps_version(self.lmp)

    def mapping(self):
        v = self.variant
        return [f"variant '{v.name}': {v.title}",
                "mass: set density/disc rho t (pi r^2 rho t)" if v.disc_mass else "mass: set density rho (a sphere's, 4/3 pi r^3 rho)",
                "inertia: fix nve/sphere disc (m r^2 / 2)" if v.disc_inertia else "inertia: fix nve/sphere (0.4 m r^2, a sphere's)",
                "no tension: limit_damping on the pair style and the walls" if v.limit_damping else "no limit_damping: the dashpot pulls",
                "dashpots: gamma = 2 zeta sqrt(k / m_eff) per pair style (one m_eff)" +
                ("" if v.tangential_dashpot else "; tangential dashpot off (dampflag 0, x_gamma_t 0)"),
                "disc-disc: pair_style gran/hooke/history Kn Kt gamma_n gamma_t mu dampflag [limit_damping]",
                "walls: fix wall/gran granular hooke kn gamma_n tangential linear_history kt x_gamma_t mu damping mass_velocity [limit_damping]"]

    def refuse_need(self, need):
        if need == "sliding_work":
            return None  # reconstructed (see the module's comment), for the contacts it can trace
        return REFUSED_NEEDS.get(need)

    # ---- translation -----------------------------------------------------------------------------------------
    def translate(self, run):
        s = run.scene
        v = self.variant
        for key, need in (("bond", "bonds"), ("cluster", "clusters"), ("sample", "clusters"), ("damage", "sliding_work_damage")):
            if s.get(key):
                raise Refused(REFUSED_NEEDS[need])
        if s.get("material", {}).get("contact_law", "linear") != "linear":
            raise Refused("only the linear law maps onto gran/hooke/history")
        discs = s["disc"]
        walls = s.get("wall", [])
        mismatches = []
        # a single tilted wall: turn the scene so that it is the floor (normal +y)
        rot = 0.0
        if len(walls) == 1 and walls[0].get("shape", "flat") == "flat":
            nx, ny = walls[0]["normal"]
            if abs(nx) > 0 and abs(ny) > 0:
                rot = math.atan2(nx, ny)  # turning by +rot maps the normal onto +y
                mismatches.append(f"the tilted wall is made the floor by turning the scene by {math.degrees(rot):.6g} degrees "
                                  "(positions, velocities and gravity turned; round-off of the turn)")
        c, sn = math.cos(rot), math.sin(rot)
        turn = (lambda x, y: (c * x - sn * y, sn * x + c * y)) if rot else (lambda x, y: (x, y))
        rho, thick = s["material"]["density_kg_m3"], s["material"]["thickness_m"]
        law = law_of(s)
        radii = [d["radius_m"] for d in discs]
        masses = [disc_mass(s, r) for r in radii]
        # one gamma per pair style: dem2d's damping ratio at the pair of the two lightest discs
        m_pair = 0.5 * min(masses)
        if max(radii) != min(radii) and (law["zeta_n"] > 0 or law["zeta_t"] > 0):
            lo = math.sqrt(0.5 * min(masses) / (0.5 * max(masses)))
            mismatches.append(f"one gamma_n for all pairs (LAMMPS's dashpot is per unit effective mass): pairs of heavier discs get "
                              f"a damping ratio down to {lo:.3g} of the scene's")
        if not v.tangential_dashpot and law["zeta_t"] > 0:
            mismatches.append("the tangential dashpot is off (this variant)")
        if law["zeta_t"] > 0 and v.tangential_dashpot and law["mu"] > 0:
            mismatches.append("LAMMPS's Coulomb test caps spring + tangential dashpot, dem2d's the spring alone: a contact starts to "
                              "slide when kt xi + ct vt reaches mu fn, earlier by ct vt / kt of tangential displacement")
        mismatches.append("lever arm of the tangential force and of the slip: LAMMPS r, dem2d a = r - delta/2 (the middle of the overlap)")
        if law["zeta_n"] > 0 or law["zeta_t"] > 0:
            mismatches.append("the dashpots' rates: dem2d's closing rate is the chord form -dv.n + dt |dv|^2 / (2 d) and its slip rate "
                              "follows the turning of the line of centres (objective, contact/pair_kinematics.hpp); LAMMPS's are -dv.n "
                              "and dv.t at the half-step velocity (a relative difference of order dt |dv| / d)")
        if v.limit_damping is False:
            mismatches.append("no limit_damping: the normal dashpot pulls the discs together as they separate")
        if not v.disc_mass:
            mismatches.append("sphere masses 4/3 pi r^3 rho instead of pi r^2 rho t")
        if not v.disc_inertia:
            mismatches.append("sphere inertia 0.4 m r^2 instead of 0.5 m r^2")

        frozen, dragged = set(), {}
        wall_lines = []
        for wi, w in enumerate(walls):
            if w.get("shape", "flat") != "flat":
                raise Refused("sawtooth walls: LAMMPS 29Sep2021's fix wall/gran has flat walls only (a sawtooth would need a "
                              "wall/gran/region per tooth face)")
            motion = w.get("motion", "velocity")
            if motion == "servo":
                raise Refused("servo walls: fix wall/gran has no force-controlled wall")
            nx, ny = turn(*w["normal"])
            norm = math.hypot(nx, ny)
            nx, ny = nx / norm, ny / norm
            glued = _touching(s, w) if w.get("glue") == "touching" else []
            vel = w.get("velocity_m_s", [0.0, 0.0])
            vx, vy = turn(*vel)
            if motion == "load":
                others = [i for i in _touching(s, w, tol=0.5) if i not in glued]
                if not glued or others:
                    raise Refused(REFUSED_NEEDS["load_walls"])
                load = w["load_N"]
                fxl, fyl = turn(*load)
                for i in glued:
                    dragged[i] = {"vel": (vx, vy), "load": (fxl / len(glued), fyl / len(glued)), "normal": (nx, ny), "wall": w["name"]}
                mismatches.append(f"load wall '{w['name']}': left out; its glued discs carry its load and move along it at its speed; "
                                  f"its own mass ({w['mass_kg']} kg) is not carried")
                continue
            if glued:
                if vx != 0 or vy != 0:
                    raise Refused(REFUSED_NEEDS["glued_walls"])
                frozen.update(glued)
            px, py = turn(*w["point_m"])
            if abs(nx) < 1e-15 and abs(ny) < 1e-15:
                raise Refused("degenerate wall normal")
            if abs(abs(ny) - 1) < 1e-12:
                plane, coord, along = "yplane", py, "x"
                tangential = vx
                normal_speed = vy
            elif abs(abs(nx) - 1) < 1e-12:
                plane, coord, along = "xplane", px, "y"
                tangential = vy
                normal_speed = vx
            else:
                raise Refused("walls that are neither horizontal nor vertical (beyond one tilted wall): fix wall/gran planes are axis-aligned")
            if normal_speed != 0:
                raise Refused("a wall moving along its normal: fix wall/gran moves a wall only sinusoidally (wiggle)")
            lo, hi = (coord, None) if (ny > 0.5 or nx > 0.5) else (None, coord)
            wlaw = lm.LinearLaw(**law_of(s, w))
            m_wall = min(masses)
            if max(radii) != min(radii) and (wlaw.zeta_n > 0 or wlaw.zeta_t > 0):
                mismatches.append(f"wall '{w['name']}': one gamma for all discs, set for the lightest")
            wall_lines.append((f"wall{wi}", wlaw, m_wall, plane, lo, hi, (along, tangential) if tangential else None))

        for i, dr in dragged.items():  # the law of the contact a dragged disc slides on: the wall it touches
            under = [w for w in walls if w.get("motion") != "load" and i in _touching(s, w, tol=0.5)]
            dr["law"] = law_of(s, under[0]) if under else law
            dr["under"] = under[0]["name"] if len(under) == 1 else None
        n = len(discs)
        integrated = [i for i in range(n) if i not in frozen and i not in dragged]
        periodic = "domain" in s and "periodic_width_m" in s["domain"]
        W = s["domain"]["periodic_width_m"] if periodic else None
        pos = [turn(d["x_m"], d["y_m"]) for d in discs]
        vel = [turn(d.get("vx_m_s", 0.0), d.get("vy_m_s", 0.0)) for d in discs]
        pad = 4 * max(radii)
        xs, ys = [p[0] for p in pos], [p[1] for p in pos]
        for _, _, _, plane, lo, hi, _ in wall_lines:
            coord = lo if lo is not None else hi
            (xs if plane == "xplane" else ys).append(coord)
        xlo, xhi = (0.0, W) if periodic else (min(xs) - pad, max(xs) + pad)
        ylo, yhi = min(ys) - pad, max(ys) + pad
        data = ["dem2d acceptance run " + run.id, "", f"{n} atoms", "1 atom types", "",
                f"{lm.fmt(xlo)} {lm.fmt(xhi)} xlo xhi", f"{lm.fmt(ylo)} {lm.fmt(yhi)} ylo yhi", f"{lm.fmt(-pad)} {lm.fmt(pad)} zlo zhi",
                "", "Atoms # sphere", ""]
        for i, d in enumerate(discs):
            data.append(f"{i + 1} 1 {lm.fmt(2 * d['radius_m'])} {lm.fmt(rho)} {lm.fmt(pos[i][0])} {lm.fmt(pos[i][1])} 0")
        data += ["", "Velocities", ""]
        for i, d in enumerate(discs):
            vx, vy = vel[i]
            if i in dragged:
                vx, vy = dragged[i]["vel"]
            data.append(f"{i + 1} {lm.fmt(vx)} {lm.fmt(vy)} 0 0 0 {lm.fmt(0.0 if i in dragged or i in frozen else d.get('omega_rad_s', 0.0))}")
        ids = lambda group: " ".join(str(i + 1) for i in sorted(group))
        gx, gy = turn(*s.get("domain", {}).get("gravity_m_s2", [0.0, 0.0]))
        skin = 0.5 * min(radii)
        lines = ["# generated by validation/acceptance/lammps_adapter.py from the resolved scene of run " + run.id,
                 "units si", "dimension 2", "atom_style sphere", f"boundary {'p' if periodic else 'm'} m p", "comm_modify vel yes",
                 "atom_modify map array", "read_data run.data", *lm.mass_commands("all", rho, thick, v),
                 f"# dashpots set for pairs of reduced mass {m_pair:.6g} kg",
                 lm.pair_style(lm.LinearLaw(**law), m_pair, v), "pair_coeff * *",
                 f"neighbor {lm.fmt(skin)} bin", "neigh_modify delay 0 every 1 check yes", f"timestep {lm.fmt(run.dt)}"]
        lines.append(f"group moving id {ids(integrated)}" if integrated else "group moving empty")
        if frozen:
            lines.append(f"group frozen id {ids(frozen)}")
        if dragged:
            lines.append(f"group dragged id {ids(dragged)}")
        contact_group = "all" if not frozen else "notfrozen"
        if frozen:
            lines.append("group notfrozen subtract all frozen")
        if integrated:
            lines.append(lm.integrator_commands("moving", v)[0])
        lines.append("fix plane all enforce2d")
        for fid, wlaw, m_wall, plane, lo, hi, shear in wall_lines:
            lines.append(lm.wall_fix(fid, contact_group, wlaw, m_wall, v, plane, lo, hi, shear=shear))
        lines.append("fix contact all store/force")  # the contact forces, before gravity and the load fixes
        if (gx or gy) and integrated:
            g = math.hypot(gx, gy)
            lines.append(f"fix gravity moving gravity {lm.fmt(g)} vector {lm.fmt(gx / g)} {lm.fmt(gy / g)} 0")
        for i, dr in dragged.items():
            lines.append(f"group drag{i} id {i + 1}")
            lines.append(f"fix nvedrag{i} drag{i} nve")
            lines.append(f"fix load{i} drag{i} addforce {lm.fmt(dr['load'][0])} {lm.fmt(dr['load'][1])} 0")
            tx, ty = -dr["normal"][1], dr["normal"][0]
            keep = ("0.0 NULL NULL" if abs(tx) > abs(ty) else "NULL 0.0 NULL")
            lines.append(f"fix along{i} drag{i} setforce {keep}")
        probes = " ".join(str(i + 1) for i in run.probes)
        lines += [f"group probed id {probes}",
                  f"dump probes probed custom {run.probe_interval} probes.dump id x y ix vx vy omegaz f_contact[1] f_contact[2] tqz",
                  "dump_modify probes format float %.17g sort id",
                  "thermo 0", f"run {run.steps}"]
        extra = {"rot": rot, "frozen": sorted(frozen), "dragged": {i: d for i, d in dragged.items()}, "masses": masses, "m_pair": m_pair,
                 "law": law, "radii": radii}
        return Translation(run, {"in.lammps": "\n".join(lines) + "\n", "run.data": "\n".join(data) + "\n"}, mismatches, extra)

    # ---- execution -------------------------------------------------------------------------------------------
    def execute(self, translation, folder):
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "run.data").write_text(translation.files["run.data"])
        run_lammps(self.lmp, folder, translation.files["in.lammps"])
        run, x = translation.run, translation.extra
        rot = x["rot"]
        c, sn = math.cos(-rot), math.sin(-rot)
        back = (lambda a, b: (c * a - sn * b, sn * a + c * b)) if rot else (lambda a, b: (a, b))
        trace = Trace("lammps", run.dt, run.steps)
        W = run.scene.get("domain", {}).get("periodic_width_m")
        frames = _read_dump(folder / "probes.dump")
        theta = {i: run.scene["disc"][i].get("theta_rad", 0.0) for i in run.probes}
        inertia_factor = 0.5 if self.variant.disc_inertia else 0.4
        prev = {}
        for step, rows in frames:
            for r in rows:
                i = int(r["id"]) - 1
                px, py = back(r["x"], r["y"])  # x wrapped into [0, W) as dem2d's; ix counts the images
                vx, vy = back(r["vx"], r["vy"])
                fx, fy = back(r["f_contact[1]"], r["f_contact[2]"])
                m = x["masses"][i]
                if i in prev and run.probe_interval == 1:
                    om0, tq0 = prev[i]
                    theta[i] += (om0 + 0.5 * run.dt * tq0 / (inertia_factor * m * x["radii"][i] ** 2)) * run.dt
                prev[i] = (r["omegaz"], r["tqz"])
                trace.add_row(i, {"step": step, "t": step * run.dt, "x": px, "y": py, "x_image": r["ix"], "vx": vx, "vy": vy,
                                  "omega": r["omegaz"], "fx": fx, "fy": fy, "torque": r["tqz"],
                                  "theta": theta[i] if run.probe_interval == 1 else None, "sliding_work": None})
        _reconstruct_sliding_work(trace, run, x, self.variant)
        _wall_totals(trace, x, W)
        return trace


def _wall_totals(trace, x, W):
    """The walls' final forces and displacements where the trace shows them: a load wall moves with its dragged
    disc; the wall under a dragged disc (its only contact) feels the opposite of the disc's contact force."""
    for i, dr in x["dragged"].items():
        if i not in trace.discs:
            continue
        d = trace.disc(i)
        unwrap = lambda k: d["x"][k] + (d["x_image"][k] * W if W else 0.0)
        trace.totals[f"wall.{dr['wall']}.dx_m"] = unwrap(-1) - unwrap(0)
        trace.totals[f"wall.{dr['wall']}.dy_m"] = d["y"][-1] - d["y"][0]
        if dr.get("under"):
            trace.totals[f"wall.{dr['under']}.fx_N"] = -d["fx"][-1]
            trace.totals[f"wall.{dr['under']}.fy_N"] = -d["fy"][-1]


def _touching(scene, wall, tol=1e-6):
    """Indices of the discs whose gap to a flat wall is at most tol x radius (glue = "touching")."""
    nx, ny = wall["normal"]
    norm = math.hypot(nx, ny)
    px, py = wall["point_m"]
    out = []
    for i, d in enumerate(scene["disc"]):
        gap = ((d["x_m"] - px) * nx + (d["y_m"] - py) * ny) / norm - d["radius_m"]
        if gap <= tol * d["radius_m"]:
            out.append(i)
    return out


def _read_dump(path):
    frames, lines, k = [], Path(path).read_text().splitlines(), 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            cols = lines[k + 8].split()[2:]
            rows = [dict(zip(cols, (float(v) for v in lines[k + 9 + j].split()))) for j in range(n)]
            frames.append((step, rows))
            k += 9 + n
        else:
            k += 1
    return frames


def _reconstruct_sliding_work(trace, run, x, variant):
    """Eq. 2 applied to LAMMPS's contacts that stay closed and whose force the trace shows: a dragged disc on a
    wall (its stored contact force), and the contacts of a free disc with frozen discs (each frozen disc's stored
    contact force is that of its one contact). dW = |ft| (xi_prev + |vt| dt - xi) at Coulomb's limit, xi = (|ft| - m_eff
    gamma_t |vt|) / kt from LAMMPS's law (the spring and dashpot it caps together)."""
    if run.probe_interval != 1:
        return
    law = x["law"]
    kt, mu = law["kt"], law["mu"]
    dt = run.dt
    masses, radii = x["masses"], x["radii"]
    contacts = []  # (discs receiving the work, ft, fn, slip rate |vt| per step, m_eff, LAMMPS's gamma_t)
    for i, dr in x["dragged"].items():
        if i not in trace.discs:
            continue
        d = trace.disc(i)
        nx, ny = dr["normal"]
        tx, ty = -ny, nx
        ft = [abs(fx * tx + fy * ty) for fx, fy in zip(d["fx"], d["fy"])]
        fn = [abs(fx * nx + fy * ny) for fx, fy in zip(d["fx"], d["fy"])]
        vt = [abs(dr["vel"][0] * tx + dr["vel"][1] * ty)] * len(ft)
        g_t = lm.gamma(dr["law"]["zeta_t"], dr["law"]["kt"], masses[i]) if variant.tangential_dashpot else 0.0
        contacts.append(([i], ft, fn, vt, masses[i], g_t))
    frozen = x["frozen"]
    for f in frozen:
        if f not in trace.discs:
            continue
        partners = [j for j in trace.discs if j not in frozen and _overlap(run.scene, f, j) > 0]
        if len(partners) != 1:
            continue
        j = partners[0]
        df, dj = trace.disc(f), trace.disc(j)
        a, b = run.scene["disc"][f], run.scene["disc"][j]
        dist = math.hypot(b["x_m"] - a["x_m"], b["y_m"] - a["y_m"])
        nx, ny = (b["x_m"] - a["x_m"]) / dist, (b["y_m"] - a["y_m"]) / dist
        ft = [abs(-fx * ny + fy * nx) for fx, fy in zip(df["fx"], df["fy"])]
        fn = [abs(fx * nx + fy * ny) for fx, fy in zip(df["fx"], df["fy"])]
        I = (0.5 if variant.disc_inertia else 0.4) * masses[j] * radii[j] ** 2
        # the spin LAMMPS's force at step n used: the half step before it
        vt = [abs(radii[j] * dj["omega"][0])] + [abs(radii[j] * (dj["omega"][k - 1] + 0.5 * dt * dj["torque"][k - 1] / I))
                                                 for k in range(1, len(ft))]
        m_eff = masses[f] * masses[j] / (masses[f] + masses[j])
        g_t = lm.gamma(law["zeta_t"], kt, x["m_pair"]) if variant.tangential_dashpot else 0.0
        contacts.append(([f, j], ft, fn, vt, m_eff, g_t))
    work, total = {}, 0.0
    for receivers, ft, fn, vt, m_eff, gamma_t in contacts:
        series, w, xi_prev = [], 0.0, 0.0
        for k in range(len(ft)):
            xi = (ft[k] - m_eff * gamma_t * vt[k]) / kt
            if k > 0 and fn[k] > 0 and ft[k] >= (1 - 1e-9) * mu * fn[k]:
                w += ft[k] * max(0.0, xi_prev + vt[k] * dt - xi)
            series.append(w)
            xi_prev = xi
        total += w
        for r in receivers:
            work[r] = [a + b for a, b in zip(work[r], series)] if r in work else series
    for i, series in work.items():
        trace.discs[i]["sliding_work"] = series
    if contacts:
        trace.totals["sliding_work_J"] = total


def _overlap(scene, i, j):
    a, b = scene["disc"][i], scene["disc"][j]
    return a["radius_m"] + b["radius_m"] - math.hypot(b["x_m"] - a["x_m"], b["y_m"] - a["y_m"])
