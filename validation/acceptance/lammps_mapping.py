"""How dem2d's physics is written for LAMMPS 29Sep2021 (Debian's `lmp`, GRANULAR package): the one place
the acceptance adapter (validation/acceptance/lammps_adapter.py) and `make bench-lammps`
(validation/acceptance/bench_lammps.py) take the mapping from. docs/lammps_mapping.md explains each line
and the traps it avoids; a Variant switches one choice off to show what it changes.

dem2d's linear law (solver/contact/linear_spring_law.hpp), per contact of reduced mass m_eff:
    fn = max(0, kn delta + cn delta_dot),  cn = 2 zeta_n sqrt(kn m_eff)
    ft = -kt xi - ct vt (sticking),        ct = 2 zeta_t sqrt(kt m_eff),  Coulomb |ft| <= mu fn on the spring
LAMMPS gran/hooke/history (and wall/gran granular hooke ... damping mass_velocity) writes the dashpots per
unit effective mass, F = -m_eff gamma v, one gamma per pair style:
    gamma = c / m_eff = 2 zeta sqrt(k / m_eff)
so a damping ratio holds exactly only for the m_eff the gamma was computed for (one disc size)."""
import math
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class LinearLaw:
    kn: float        # N/m
    kt: float        # N/m
    mu: float        # -
    zeta_n: float    # -
    zeta_t: float    # -


@dataclass(frozen=True)
class Variant:
    """One way of writing the mapping. `closest` is the adapter's; the others each undo one choice."""
    name: str
    title: str
    disc_mass: bool = True           # set density/disc rho*t (else set density rho: a sphere's mass)
    disc_inertia: bool = True        # fix nve/sphere disc: I = m r^2 / 2 (else 0.4 m r^2, a sphere's)
    limit_damping: bool = True       # no tension: the normal dashpot never pulls
    tangential_dashpot: bool = True  # dampflag 1 / x_gamma_t (else no tangential dashpot)


CLOSEST = Variant("closest", "the closest mapping: disc mass and inertia, limit_damping, dashpots as dem2d's damping ratios")
VARIANTS = {
    "closest": CLOSEST,
    "no_tangential_dashpot": replace(CLOSEST, name="no_tangential_dashpot", tangential_dashpot=False,
                                     title="the tangential dashpot off (LAMMPS's Coulomb test then sees the spring alone, as dem2d's does)"),
    "no_limit_damping": replace(CLOSEST, name="no_limit_damping", limit_damping=False,
                                title="without limit_damping: the normal dashpot pulls the discs together as they separate"),
    "sphere_inertia": replace(CLOSEST, name="sphere_inertia", disc_inertia=False,
                              title="plain fix nve/sphere: a sphere's inertia 0.4 m r^2"),
}


def gamma(zeta, k, m_eff):
    """LAMMPS's dashpot per unit effective mass (1/s) for dem2d's damping ratio zeta on a spring k."""
    return 2.0 * zeta * math.sqrt(k / m_eff)


def fmt(x):
    """A number as LAMMPS reads it back to the same double."""
    return repr(float(x))


def mass_commands(group, rho_kg_m3, thickness_m, variant):
    """Disc mass pi r^2 rho t: `set density/disc` takes a mass per area (rho t). `set density` (and
    read_data's density column) make a sphere's mass 4/3 pi r^3 rho."""
    if variant.disc_mass:
        return [f"set group {group} density/disc {fmt(rho_kg_m3 * thickness_m)}"]
    return [f"set group {group} density {fmt(rho_kg_m3)}"]


def integrator_commands(group, variant):
    """Velocity Verlet with the discs' inertia (fix nve/sphere disc: I = m r^2 / 2) in the plane."""
    nve = f"fix nve {group} nve/sphere" + (" disc" if variant.disc_inertia else "")
    return [nve, f"fix plane {group} enforce2d"]


def pair_style(law, m_eff, variant):
    """The disc-disc law: gran/hooke/history Kn Kt gamma_n gamma_t xmu dampflag [limit_damping].
    gamma_n, gamma_t hold dem2d's damping ratios for pairs of reduced mass m_eff."""
    gn = gamma(law.zeta_n, law.kn, m_eff)
    gt = gamma(law.zeta_t, law.kt, m_eff) if variant.tangential_dashpot else 0.0
    dampflag = 1 if variant.tangential_dashpot and gt > 0 else 0
    line = f"pair_style gran/hooke/history {fmt(law.kn)} {fmt(law.kt)} {fmt(gn)} {fmt(gt)} {fmt(law.mu)} {dampflag}"
    return line + (" limit_damping" if variant.limit_damping else "")


def wall_fix(fix_id, group, law, m_disc, variant, plane, lo, hi, shear=None):
    """A flat wall: fix wall/gran with the `granular` model, the only wall style that takes
    limit_damping (wall/gran hooke/history refuses it). Normal hooke kn gamma_n (damping mass_velocity:
    the dashpot is gamma_n m_eff, m_eff = the disc's mass), tangential linear_history kt x_gamma_t mu
    (x_gamma_t = gamma_t / gamma_n). plane: xplane | yplane; lo, hi: a coordinate or None;
    shear = (axis, speed) moves the wall along itself."""
    gn = gamma(law.zeta_n, law.kn, m_disc)
    gt = gamma(law.zeta_t, law.kt, m_disc) if variant.tangential_dashpot else 0.0
    if gn > 0:
        x_gt = gt / gn
    elif gt > 0:
        raise ValueError("a wall with a tangential dashpot and no normal dashpot: wall/gran granular cannot express it")
    else:
        x_gt = 0.0
    bound = lambda v: "NULL" if v is None else fmt(v)
    line = (f"fix {fix_id} {group} wall/gran granular hooke {fmt(law.kn)} {fmt(gn)} tangential linear_history "
            f"{fmt(law.kt)} {fmt(x_gt)} {fmt(law.mu)} damping mass_velocity"
            + (" limit_damping" if variant.limit_damping else "") + f" {plane} {bound(lo)} {bound(hi)}")
    if shear:
        line += f" shear {shear[0]} {fmt(shear[1])}"
    return line
