// Analytic cases 6 and 7 of the solver-core issue.
//
// 6. Convergence: a disc pressed on a flat wall by a body force g stays in contact and oscillates
//    about the static overlap d_s = m g / kn: d(t) = d_s + A cos(omega t), omega^2 = kn / m (smooth,
//    linear). Central difference is second order: the error at a fixed time falls as dt^2.
//    With damping the exact solution is d_s + A e^{-zeta w t}(cos w_d t + zeta/sqrt(1-zeta^2) sin w_d t);
//    the dashpot acts on the rate over the step n-1 -> n (the half-step velocity), which makes the
//    damped scheme first order (recorded, with why, in the check's notes).
// 7. Stability limit: an isolated bonded pair is exactly one normal and one tangential oscillator,
//    so the derived step dt_crit = (2/omega)(sqrt(1+zeta^2) - zeta) (core/time_step.hpp) is sharp:
//    0.95 dt_crit must run 1e5 steps with bounded energy, 1.05 dt_crit must be caught as a blow-up.
#include <cmath>

#include "harness/validation_case.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

double overlap_error(double zeta, int steps_per_period) {
  Scene s = load_validation_scene("analytic/scenes/disc_onto_flat_wall.toml");
  const double g = 1e5;  // a strong body force, so the static overlap is well resolved in double precision
  s.settings.gy = -g;
  linear_law(s.settings.disc_law).zeta_n = linear_law(s.settings.disc_law).zeta_t = zeta;
  s.walls[0].law = s.settings.disc_law;
  const double r = s.discs[0].radius, m = s.density * M_PI * r * r * s.settings.thickness;
  const double omega = std::sqrt(linear_law(s.settings.disc_law).kn / m), ds = m * g / linear_law(s.settings.disc_law).kn, A = 0.5 * ds;
  s.discs[0].x = 0;
  s.discs[0].y = r - (ds + A);
  s.discs[0].vy = 0;
  const double period = 2 * M_PI / omega;
  set_time_step(s, period / steps_per_period);
  s.duration = 165.0 * period / 16.0;
  set_time_step(s, s.settings.dt);
  Simulation sim = build_simulation(s);
  sim.advance(s.steps);
  const double t = sim.time();
  const double wd = omega * std::sqrt(1 - zeta * zeta);
  const double exact = ds + A * std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  return std::fabs((r - sim.discs.y[0]) - exact) / A;
}

void convergence(CaseContext& c) {
  std::vector<std::vector<double>> rows;
  const int steps[] = {16, 32, 64, 128};
  double e_und[4], e_damp[4];
  for (int k = 0; k < 4; ++k) {
    e_und[k] = overlap_error(0.0, steps[k]);
    e_damp[k] = overlap_error(0.1, steps[k]);
    rows.push_back({1.0 / steps[k], e_und[k], e_damp[k]});
  }
  const double order = std::log2(e_und[2] / e_und[3]);
  c.absolute("order_undamped", "observed order of accuracy, undamped (dt = T/64 -> T/128)", order, 2.0, 0.2, "-",
             "central difference is second order for a smooth linear oscillator", "issue 'solver core' case 6: 2 +- 0.2");
  c.info("order_undamped_coarse", "observed order, undamped (dt = T/16 -> T/32)", std::log2(e_und[0] / e_und[1]), "-", "");
  c.info("order_damped", "observed order, damping ratio 0.1 (dt = T/64 -> T/128)", std::log2(e_damp[2] / e_damp[3]), "-",
         "the dashpot force at t_n uses the rate over the step n-1 -> n (centred at t_{n-1/2}, objective: "
         "contact/pair_kinematics.hpp), an O(dt) lag: first order expected, at any step (the 'reference' preset only "
         "shortens it). Order 2 would need the rate extrapolated to t_n (1.5 r_{n-1/2} - 0.5 r_{n-3/2}: one more stored "
         "rate per contact direction and a new stability bound); not done");
  c.write_csv("convergence.csv", "dt_over_period,error_undamped,error_damped_zeta_0.1", rows);
  c.figure("convergence", "Convergence of the central-difference scheme",
           "Error of the overlap of a disc oscillating on a wall (in permanent contact) after 10.3 periods, relative to the "
           "amplitude, against the step. Undamped: second order (slope 2). With a dashpot (zeta = 0.1): the half-step "
           "velocity makes it first order.",
           "reports/figures/convergence.gp");
}

struct StabilityRun {
  bool blew_up = false;
  long steps = 0;
  double max_residual = 0, max_growth = 0;
};

StabilityRun bonded_pair(double fraction, double zeta) {
  Scene s = load_validation_scene("analytic/scenes/bonded_pair.toml");
  linear_law(s.settings.disc_law).zeta_n = linear_law(s.settings.disc_law).zeta_t = zeta;
  s.bond_law = linear_law(s.settings.disc_law);
  s.dt_fraction = fraction;
  s.duration = 1.0;  // capped by the step count below
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  StabilityRun r;
  for (long k = 0; k < 100000 && !sim.blow_up().detected; k += 1000) {
    sim.advance(1000);
    r.steps = sim.step_count();
    if (!sim.blow_up().detected) {
      sim.observe();
      r.max_residual = std::max(r.max_residual, std::fabs(sim.ledger.relative_residual()));
      r.max_growth = std::max(r.max_growth, sim.ledger.relative_growth());
    }
  }
  r.blew_up = sim.blow_up().detected;
  return r;
}

void stability_limit(CaseContext& c) {
  std::vector<std::vector<double>> rows;
  for (const double zeta : {0.0, 0.5}) {
    const StabilityRun below = bonded_pair(0.95, zeta), above = bonded_pair(1.05, zeta);
    char id[64];
    std::snprintf(id, sizeof id, "zeta_%.1f.stable_at_0.95", zeta);
    c.absolute(id, "blow-ups in 1e5 steps at 0.95 dt_crit", below.blew_up ? 1 : 0, 0, 0, "-",
               "central difference, one oscillator: stable iff omega dt < 2 (sqrt(1+zeta^2) - zeta) (Jury test)", "must be stable");
    std::snprintf(id, sizeof id, "zeta_%.1f.energy_at_0.95", zeta);
    if (zeta == 0)
      c.bound(id, "largest energy-audit residual over 1e5 steps at 0.95 dt_crit", below.max_residual, 1e-3, true, "-",
              "undamped: kinetic (leapfrog form) + elastic is invariant for a linear spring; the bond's geometric nonlinearity adds O(dt^2)",
              "1e-3: bounded, no drift");
    else
      c.bound(id, "largest (|kinetic| + elastic) / initial energy over 1e5 steps at 0.95 dt_crit", below.max_growth, 1.0 + 1e-9, true, "-",
              "damped: the mechanical energy can only decrease", "no growth beyond round-off");
    std::snprintf(id, sizeof id, "zeta_%.1f.blows_up_at_1.05", zeta);
    c.absolute(id, "blow-up detected at 1.05 dt_crit", above.blew_up ? 1 : 0, 1, 0, "-",
               "central difference, one oscillator: unstable for omega dt > 2 (sqrt(1+zeta^2) - zeta)", "must be caught (exit code 3 in dem2d run)");
    std::snprintf(id, sizeof id, "zeta_%.1f.steps_to_detect", zeta);
    c.info(id, "steps until the blow-up was caught at 1.05 dt_crit", static_cast<double>(above.steps), "steps", "");
    rows.push_back({zeta, 0.95, below.blew_up ? 1.0 : 0.0, 1.05, above.blew_up ? 1.0 : 0.0});
  }
  c.write_csv("stability.csv", "zeta,fraction_below,blew_up_below,fraction_above,blew_up_above", rows);
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.convergence", "analytic", "Order of accuracy of the integrator", convergence);
DEM2D_VALIDATION_CASE("analytic.stability_limit", "analytic", "Stability limit of the derived critical step", stability_limit);

}  // namespace dem2d::validation
