// The stability map of the explicit scheme (issue 6, section 2): the measured boundary of stable
// steps in (dt / dt_crit, damping ratio zeta), for
//   (a) one contact: an isolated bonded pair (analytic/scenes/bonded_pair.toml), in two variants:
//       kt = kn / 10, where the normal mode limits the step, and kt = kn, where the tangential mode
//       (translation + rotation, omega_t^2 = 3 kt (1/m_i + 1/m_j), damped at sqrt(3) zeta) limits it;
//   (b) a dense packing of 36 bonded CMIX clusters (196 discs) confined between two walls in a
//       periodic strip (stability/scenes/cluster_packing.toml), compacted first.
// For each zeta the boundary is bisected on f = dt / dt_crit(zeta), dt_crit being the scene's derived
// step (scene_checks.cpp, core/time_step.hpp), with the growth test of growth_test.hpp.
//
// Theory (leapfrog_modes.hpp): a mode of frequency omega and damping ratio zeta is stable iff
// omega dt < 2 (sqrt(1 + zeta^2) - zeta). For the isolated pair this is exact, so its measured
// boundary is f = 1; the tolerance is what the test can resolve: the bisection bracket plus the
// finite-length detection (a mode just above the bound grows too slowly to pass the growth factor
// within the run; the step where it just does is computed from the same characteristic polynomial).
// A disc of the packing has several contacts, so the packing's boundary is below 1; it is measured
// and reported, and the documented step (dt_fraction 0.1-0.2, docs/scene_reference.md) must sit
// inside it with a margin of a factor 1.5 (see kPackingMargin).
#include <cmath>
#include <cstdio>
#include <random>

#include "harness/validation_case.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"
#include "stability/growth_test.hpp"
#include "stability/leapfrog_modes.hpp"

namespace dem2d::validation {

namespace {

const double kZetas[] = {0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0};
constexpr double kGrowth = 10;           // growth factor of the kinetic energy that counts as unstable
constexpr long kPairSteps = 20000;       // steps of one pair trial
constexpr int kPairIterations = 12;      // bisection on [0.9, 1.1]: bracket 0.2 / 2^12 = 4.9e-5
constexpr long kPackingSteps = 8000;     // steps of one packing trial (observed every 10)
constexpr int kPackingIterations = 8;    // bisection on [0.1, 1.0]: bracket 0.9 / 2^8 = 0.0035
constexpr double kRecommended = 0.2;     // upper end of the documented dt_fraction 0.1-0.2
// The documented fraction must leave a margin of a factor 1.5 below the packing's largest stable
// fraction found (the lower end of the bracket). Why 1.5: the bracket itself is 0.0035 (2 % of 0.2),
// and the limit is set by the discs with the most springs, the centre of a C7A (6 bonds) present in
// every CMIX sample, so other samples of the mix differ little; 50 % covers that with room to spare.
// It is not the worst case of any packing: a disc with c equal springs can have a frequency up to
// sqrt(c) times that of one spring (Gershgorin's bound on the stiffness matrix, omega_max^2 <= 2 c k / m
// against 2 k / m), and the damping of that mode up to sqrt(c) times larger, which at zeta = 1 and
// c = 6 would allow a limit as low as 0.18. The margin per zeta is recorded, so a reader sees it.
constexpr double kPackingMargin = 1.5;

void set_damping(Scene& s, double zeta) {
  linear_law(s.settings.disc_law).zeta_n = linear_law(s.settings.disc_law).zeta_t = zeta;
  s.bond_law.zeta_n = s.bond_law.zeta_t = zeta;
  for (Wall& w : s.walls) linear_law(w.law).zeta_n = linear_law(w.law).zeta_t = zeta;
}

// ---- (a) the bonded pair
struct PairVariant {
  const char* id;
  const char* title;
  double kt_over_kn;
};
const PairVariant kPairs[] = {{"pair_normal", "bonded pair, kt = kn/10 (normal mode limits)", 0.1},
                              {"pair_tangential", "bonded pair, kt = kn (tangential mode limits)", 1.0}};

// The pair with kt = kt_over_kn kn for bond and contact, started in the mode that limits its step and
// only that one, so the run is the linear oscillator of the theory: the normal variant with opposite
// velocities +-0.01 m/s along the bond; the tangential variant with opposite velocities +-0.02 m/s
// across it and equal spins that cancel the orbital angular momentum about the midpoint,
// 2 I omega = -sum m (r x v) (no rigid rotation, whose constant kinetic energy would bias the growth
// test; equal spins also leave out the counter-rotation, which no spring resists). With both modes
// excited at once, a normal mode just above its bound was seen to stop growing at an amplitude of
// about 2 % of the radius (nonlinear coupling through the bond's rotation), which the growth test
// then calls stable: that is not the linear stability the closed form describes.
Scene pair_scene(const PairVariant& v, double zeta) {
  Scene s = load_validation_scene("analytic/scenes/bonded_pair.toml");
  linear_law(s.settings.disc_law).kt = v.kt_over_kn * linear_law(s.settings.disc_law).kn;
  s.bond_law = linear_law(s.settings.disc_law);
  DiscSpec &a = s.discs[0], &b = s.discs[1];
  const bool normal = v.kt_over_kn < 1;
  a.vx = normal ? 0.01 : 0.0;
  a.vy = normal ? 0.0 : 0.02;
  b.vx = -a.vx;
  b.vy = -a.vy;
  const double cx = 0.5 * (a.x + b.x), cy = 0.5 * (a.y + b.y);
  const double orbital = (a.x - cx) * a.vy - (a.y - cy) * a.vx + (b.x - cx) * b.vy - (b.y - cy) * b.vx;  // per unit mass (equal discs)
  a.omega = b.omega = -orbital / (2 * 0.5 * a.radius * a.radius);
  set_damping(s, zeta);
  s.settings.energy_check_interval = 0;  // the growth test decides (growth_test.hpp)
  return s;
}

// The pair's two modes (time_step.hpp): normal omega_n^2 = kn (1/m_i + 1/m_j); tangential
// omega_t^2 = 3 kt (1/m_i + 1/m_j), whose dashpot (sized with the translational m_eff) damps it at sqrt(3) zeta.
std::vector<Mode> pair_modes(const Scene& s) {
  double inv_m = 0;
  for (const DiscSpec& d : s.discs) inv_m += 1.0 / (s.density * M_PI * d.radius * d.radius * s.settings.thickness);
  return {{std::sqrt(s.bond_law.kn * inv_m), s.bond_law.zeta_n}, {std::sqrt(3 * s.bond_law.kt * inv_m), std::sqrt(3.0) * s.bond_law.zeta_t}};
}

int g_solver_exceptions = 0;  // trials that ended with the neighbour-list exception (growth_test.hpp)
int g_trials = 0;

bool counted(const GrowthVerdict& g) {
  ++g_trials;
  g_solver_exceptions += g.solver_exception;
  return g.unstable;
}

bool pair_unstable(const PairVariant& v, double zeta, double dt) {
  Scene s = pair_scene(v, zeta);
  set_time_step(s, dt, true);
  Simulation sim = build_simulation(s);
  return counted(growth_test(sim, kPairSteps, 1, kGrowth));
}

// ---- (b) the packing
struct Packing {
  Scene scene;
  Simulation sim;
  double contacts_per_disc = 0, bonds_per_disc = 0;
};

// Compaction: the load-controlled lid (0.5 N) pushes the sample down and the packing settles with
// damping (zeta 0.5, dt_fraction 0.2) for kCompactionSteps steps.
constexpr long kCompactionSteps = 150000;
Packing prepare_packing() {
  Packing p;
  p.scene = load_validation_scene("stability/scenes/cluster_packing.toml");
  p.sim = build_simulation(p.scene);
  p.sim.advance(kCompactionSteps);
  if (p.sim.blow_up().detected) throw std::runtime_error("packing: blow-up while compacting: " + p.sim.blow_up().what);
  const double n = static_cast<double>(p.sim.discs.size());
  p.contacts_per_disc = 2.0 * static_cast<double>(p.sim.contact_count()) / n;
  p.bonds_per_disc = 2.0 * static_cast<double>(p.sim.bonds.size()) / n;
  return p;
}

bool packing_unstable(const Packing& p, double zeta, double fraction) {
  Scene s = p.scene;
  set_damping(s, zeta);
  Simulation sim = p.sim;  // the compacted state, bonds and contact histories included
  sim.settings.dt = fraction * scene_critical_step(s);
  sim.settings.disc_law = s.settings.disc_law;
  sim.settings.energy_check_interval = 0;
  sim.bonds.zeta_n = sim.bonds.zeta_t = zeta;
  for (Wall& w : sim.walls) linear_law(w.law).zeta_n = linear_law(w.law).zeta_t = zeta;
  // A perturbation of every degree of freedom (1 mm/s, seeded): the unstable mode must be excited.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (std::size_t i = 0; i < sim.discs.size(); ++i) {
    sim.discs.vx[i] += u(rng);
    sim.discs.vy[i] += u(rng);
    sim.discs.omega[i] += u(rng) / sim.discs.radius[i];
  }
  sim.initialise();  // F_0 of the perturbed state; bonds and disc-disc histories are kept
  return counted(growth_test(sim, kPackingSteps, 10, kGrowth));
}

void stability_map(CaseContext& c) {
  char id[96], title[200];
  std::vector<std::vector<double>> rows;
  const Packing packing = prepare_packing();
  c.info("packing.contacts_per_disc", "packing: disc-disc and disc-wall contacts per disc (2 x contacts / discs)",
         packing.contacts_per_disc, "-", "after compaction, bonds not counted");
  c.info("packing.bonds_per_disc", "packing: bonds per disc (2 x bonds / discs)", packing.bonds_per_disc, "-", "");
  c.info("packing.lid_speed", "packing: lid speed after compaction", std::fabs(packing.sim.walls[1].vy), "m/s", "settled when small");
  c.info("packing.discs_kinetic_energy", "packing: kinetic energy of the discs after compaction",
         half_step_kinetic_energy(packing.sim), "J", "the trials add a perturbation of 1 mm/s per degree of freedom");
  double packing_min = INFINITY;
  for (const double zeta : kZetas) {
    std::vector<double> row = {zeta};
    for (const PairVariant& v : kPairs) {
      const Scene s0 = pair_scene(v, zeta);
      const std::vector<Mode> modes = pair_modes(s0);
      const double dt_theory = critical_step_of_modes(modes);
      Scene s_check = s0;
      derive_time_step(s_check, 0);
      std::snprintf(id, sizeof id, "%s.zeta_%.1f.step_rule", v.id, zeta);
      std::snprintf(title, sizeof title, "%s, zeta %.1f: the solver's dt_crit against the closed form", v.title, zeta);
      c.relative(id, title, s_check.dt_crit, dt_theory, 1e-12, "s",
                 "min over the two modes of (2/omega)(sqrt(1+zeta^2) - zeta) (stability/leapfrog_modes.hpp)",
                 "round-off: the same formula evaluated twice");
      const Bracket b = bisect_boundary([&](double f) { return pair_unstable(v, zeta, f * dt_theory); }, 0.9, 1.1, kPairIterations);
      // Detectable: the growing mode's K must grow by kGrowth from the third to the last quarter
      // (growth_test.hpp): rho^(N/2) = kGrowth.
      const double f_detect = detectable_step(modes, kGrowth, 0.5 * kPairSteps) / dt_theory;
      const double measured = 0.5 * (b.lo + b.hi);
      std::snprintf(id, sizeof id, "%s.zeta_%.1f.boundary", v.id, zeta);
      std::snprintf(title, sizeof title, "%s, zeta %.1f: measured stability boundary dt/dt_crit", v.title, zeta);
      Check& k = c.absolute(id, title, b.bracket_ok ? measured : NAN, 1.0, (f_detect - 1.0) + 0.5 * (b.hi - b.lo), "-",
                            "exact for one oscillator: Jury test on z^2 + (W^2 + 2 zeta W - 2) z + (1 - 2 zeta W), W = omega dt",
                            "half the bisection bracket + the finite-length detection margin (f where rho^(N/2) = 10, N = 2e4 steps)");
      std::snprintf(title, sizeof title, "bracket [%.6f, %.6f], detection limit %.6f%s", b.lo, b.hi, f_detect,
                    b.bracket_ok ? "" : "; 0.9 was not stable or 1.1 not unstable");
      k.notes = title;
      // in units of the undamped critical step of the same pair: the closed form, the bracket
      const double scale = dt_theory / critical_step_of_modes(pair_modes(pair_scene(v, 0.0)));
      row.insert(row.end(), {scale, b.lo * scale, b.hi * scale});
    }
    Scene ps = packing.scene;
    set_damping(ps, zeta);
    Scene ps0 = packing.scene;
    set_damping(ps0, 0.0);
    const double scale = scene_critical_step(ps) / scene_critical_step(ps0);
    const Bracket b = bisect_boundary([&](double f) { return packing_unstable(packing, zeta, f); }, 0.1, 1.0, kPackingIterations);
    std::snprintf(id, sizeof id, "packing.zeta_%.1f.boundary", zeta);
    std::snprintf(title, sizeof title, "packing, zeta %.1f: measured stability boundary dt/dt_crit (midpoint of the bracket)", zeta);
    c.info(id, title, b.bracket_ok ? 0.5 * (b.lo + b.hi) : NAN, "-",
           b.bracket_ok ? "bracket width 0.0035; below 1 because a disc has several contacts and bonds"
                        : "0.1 was not stable or 1.0 not unstable");
    std::snprintf(id, sizeof id, "packing.zeta_%.1f.margin", zeta);
    std::snprintf(title, sizeof title, "packing, zeta %.1f: largest stable fraction found / the documented 0.2", zeta);
    c.bound(id, title, b.bracket_ok ? b.lo / kRecommended : NAN, kPackingMargin, false, "-",
            "docs/scene_reference.md Time step: dt_fraction 0.1-0.2 is usual",
            "factor 1.5: bracket (2 %) and sample-to-sample variation, with room (kPackingMargin in stability_map.cpp)");
    if (b.bracket_ok) packing_min = std::min(packing_min, b.lo);
    row.insert(row.end(), {scale, b.lo * scale, b.hi * scale, 0.1 * scale, kRecommended * scale});
    rows.push_back(row);
  }
  c.info("trials", "growth-test runs of the map", g_trials, "runs", "");
  c.info("trials_ended_by_solver_exception", "unstable runs that ended with the neighbour-list logic_error instead of a blow-up flag",
         g_solver_exceptions, "runs", "a solver defect: the rebuild after a violent step throws before the blow-up is flagged (growth_test.hpp)");
  c.info("packing.min_stable_fraction", "packing: smallest, over zeta, of the largest stable dt/dt_crit found", packing_min, "-",
         "the documented fraction 0.2 must stay below this / 1.5");
  c.write_csv("stability_map.csv",
              "zeta,pair_normal_theory,pair_normal_lo,pair_normal_hi,pair_tangential_theory,pair_tangential_lo,pair_tangential_hi,"
              "packing_step_rule,packing_lo,packing_hi,documented_0.1,documented_0.2",
              rows);
  c.figure("map", "Stability map: measured boundary against the closed form",
           "Largest stable step dt, in units of the undamped critical step of the same scene, against the damping ratio. "
           "Lines: the closed-form bound 2(sqrt(1+zeta^2) - zeta)/2 of a normal mode and of the tangential mode (damped at sqrt(3) zeta). "
           "Bars: the bisection bracket of the measured boundary for an isolated bonded pair (normal- and tangential-limited) and "
           "for a dense packing of 36 bonded CMIX clusters. Grey band: the documented dt_fraction 0.1-0.2 times the solver's dt_crit.",
           "reports/figures/stability_map.gp");
}

}  // namespace

DEM2D_VALIDATION_CASE("stability.map", "stability", "Stability map of the explicit scheme", stability_map);

}  // namespace dem2d::validation
