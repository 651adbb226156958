// Momentum balance and objective dashpots (issue 20, items 1 and 2).
//
// analytic.momentum_balance: free systems of bonded and contacting discs conserve the scheme's linear
// and angular momentum, p = sum m v_{n-1/2}, L = sum m x_n x v_{n-1/2} + I omega_{n-1/2}
// (observe/momentum.hpp): central differences give L_{n+1} - L_n = dt sum (x_n x F_n + tau_n), zero
// when every pair's forces act through one shared contact point with arms a_i + a_j = d
// (contact/pair_kinematics.hpp). Dashpots are internal forces: damping changes nothing.
// Reference: exact conservation. Tolerance: 1e-12 relative to sum m|v| (p) and sum |m x x v| + |I omega|
// (L) over 1e5 steps, round-off (1e5 steps of ~1e-16 relative error each, accumulating at most
// linearly: 1e-11 worst case, ~3e-14 for a random walk).
//
// analytic.rigid_rotation_dashpots: a damped pair settled into rigid rotation (its transient decays
// as e^{-zeta omega t}: 2e4 steps at zeta = 0.5 leave e^-100) makes no dashpot force and books no
// dissipation over the next 1e5 steps, and the energy audit does not move.
#include <cmath>

#include "analytic/momentum_systems.hpp"
#include "harness/validation_case.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

struct Drift {
  double p = 0, L = 0;
  bool contacts_held = true;
};

Drift drift_over(Simulation& s, long steps, std::size_t contacts) {
  const Momentum m0 = leapfrog_momentum(s.discs, s.settings.periodic_width);
  Drift d;
  for (long k = 0; k < steps; k += 1000) {
    s.advance(1000);
    d.contacts_held = d.contacts_held && s.contact_count() == contacts;
  }
  const Momentum m1 = leapfrog_momentum(s.discs, s.settings.periodic_width);
  d.p = std::hypot(m1.px - m0.px, m1.py - m0.py) / m0.p_scale;
  d.L = std::fabs(m1.L - m0.L) / m0.L_scale;
  if (s.blow_up().detected) d.p = d.L = INFINITY;
  return d;
}

void record(CaseContext& c, const std::string& id, const std::string& what, const Drift& d) {
  const char* ref = "exact conservation: the pair forces are equal and opposite with zero net moment (shared contact point)";
  const char* tol = "round-off over 1e5 steps: 1e-12 (issue 20)";
  c.bound(id + ".linear_momentum", what + ": |p_end - p_0| / sum m|v| over 1e5 steps", d.p, 1e-12, true, "-", ref, tol);
  c.bound(id + ".angular_momentum", what + ": |L_end - L_0| / sum (|m x x v| + |I omega|) over 1e5 steps", d.L, 1e-12, true, "-", ref, tol);
}

void momentum_balance(CaseContext& c) {
  for (const double zeta : {0.0, 0.3}) {
    const std::string z = zeta == 0 ? "undamped" : "damped";
    {
      // stretched 1 %; discs spinning at half and twice the orbit rate (the bond's shear works)
      Simulation s = systems::spinning_dimer(0.01, zeta, 0.5, 2.0, 0.3, -0.2);
      record(c, "dimer." + z, "spinning bonded dimer, bond stretched 1 %, zeta " + std::to_string(zeta).substr(0, 3), drift_over(s, 100000, 0));
    }
    {
      Simulation s = systems::pressed_square(0.005, 0.3, zeta, 0.1, 3.0, 0.3, -0.2);
      const Drift d = drift_over(s, 100000, 2);
      record(c, "contacts." + z, "two sliding contacts held closed by a spinning pretensioned frame, zeta " + std::to_string(zeta).substr(0, 3), d);
      c.absolute("contacts." + z + ".held", "both contacts closed at every check (1 = yes)", d.contacts_held ? 1 : 0, 1, 0, "-",
                 "the frame's pretension exceeds the centrifugal load (fraction 0.3)", "the contact must last");
      c.info("contacts." + z + ".sliding_work", "sliding work of the two contacts over 1e5 steps", s.ledger.sliding_work, "J",
             "the discs spin at three times the frame's rate, mu = 0.1: the contacts slide");
    }
    {
      Scene sc = load_validation_scene("analytic/scenes/spinning_cluster.toml");
      linear_law(sc.settings.disc_law).zeta_n = linear_law(sc.settings.disc_law).zeta_t = zeta;
      sc.bond_law = linear_law(sc.settings.disc_law);
      derive_time_step(sc, 0);
      Simulation s = build_simulation(sc);
      record(c, "C5A." + z, "free C5A cluster spinning at 4e4 rad/s, zeta " + std::to_string(zeta).substr(0, 3), drift_over(s, 100000, 0));
    }
  }
}

void rigid_rotation_dashpots(CaseContext& c) {
  for (int which = 0; which < 2; ++which) {
    const std::string id = which == 0 ? "bonded_pair" : "contacting_pairs";
    Simulation s = which == 0 ? systems::spinning_dimer(0.01, 0.5, 1.0, 1.0, 0.0, 0.0)
                              : systems::pressed_square(0.005, 0.3, 0.5, 0.4, 1.0, 0.0, 0.0);
    s.advance(20000);
    s.observe();
    const double viscous0 = s.ledger.viscous, residual0 = s.ledger.residual(), energy = s.ledger.kinetic + s.ledger.elastic;
    s.advance(100000);
    s.observe();
    double usual = 0;
    const double rate = systems::largest_relative_rate(s, &usual);
    const std::string what = which == 0 ? "bonded pair (1 % stretch) in rigid rotation, zeta 0.5"
                                        : "frame with two contacting pairs in rigid rotation, zeta 0.5";
    c.bound(id + ".relative_rate", what + ": largest |closing rate| or |slip rate| over |d| Omega", rate, 1e-12, true, "-",
            "rigid-body motion: no relative motion, so no dashpot force (contact/pair_kinematics.hpp)", "round-off: 1e-12");
    c.info(id + ".usual_rate", what + ": the same with the usual -dv.n and radius-arm slip", usual, "-",
           "what the half-step velocity on the whole-step normal reads (first order in dt)");
    c.bound(id + ".dissipation", what + ": viscous dissipation booked over 1e5 steps / energy", (s.ledger.viscous - viscous0) / energy, 1e-12,
            true, "-", "no relative motion: no dissipation", "round-off: 1e-12");
    c.bound(id + ".audit", what + ": change of the energy-audit residual over 1e5 steps / energy",
            std::fabs(s.ledger.residual() - residual0) / energy, 1e-9, true, "-", "kinetic and elastic energy constant, nothing booked",
            "issue 20: 1e-9");
  }
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.momentum_balance", "analytic", "Linear and angular momentum of free bonded and contacting discs",
                      momentum_balance);
DEM2D_VALIDATION_CASE("analytic.rigid_rotation_dashpots", "analytic", "Rigid rotation makes no dashpot force",
                      rigid_rotation_dashpots);

}  // namespace dem2d::validation
