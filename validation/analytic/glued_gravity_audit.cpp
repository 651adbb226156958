// The energy audit with glued discs under gravity (issue 20, item 8). Glued discs and walls have no
// weight (sim/wall_pass.cpp, remove_glued_gravity_power): the work booked for gravity is that on the
// free discs only. Reference: the audit's balance, kinetic + elastic + dissipated = initial + external.
#include <cmath>

#include "harness/validation_case.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

double largest_residual(const std::string& scene) {
  Scene s = load_validation_scene(scene);
  Simulation sim = build_simulation(s);
  double worst = 0;
  for (long k = 0; k < s.steps; k += 100) {
    sim.advance(100);
    sim.observe();
    worst = std::max(worst, std::fabs(sim.ledger.relative_residual()));
  }
  return sim.blow_up().detected ? INFINITY : worst;
}

void glued_gravity_audit(CaseContext& c) {
  c.bound("glued_lift.residual", "two discs glued to a floor lifting them at 5 cm/s under gravity: largest |energy residual| (relative)",
          largest_residual("analytic/scenes/glued_lift.toml"), 1e-9, true, "-",
          "closed system: the floor's work on its glued discs is their kinetic energy; no gravity work on glued discs",
          "issue 20: 1e-9 (before: 0.39, gravity booked on the glued discs)");
  c.bound("glued_platen.residual", "glued load platen at rest on a column of two discs under gravity: largest |energy residual| (relative)",
          largest_residual("analytic/scenes/glued_platen.toml"), 1e-9, true, "-",
          "at rest: nothing moves, nothing is booked; the platen and its glued disc carry no weight (the floor carries the load "
          "plus the free discs' weight)",
          "issue 20: 1e-9 (before: 4.1e-3, gravity booked on the glued disc)");
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.glued_gravity_audit", "analytic", "Energy audit with glued discs under gravity", glued_gravity_audit);

}  // namespace dem2d::validation
