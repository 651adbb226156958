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
  c.info("glued_platen.residual", "glued load platen on a column of two discs under gravity: largest |energy residual| (relative)",
         largest_residual("analytic/scenes/glued_platen.toml"),
         "-", "NOT below 1e-9: about 1e-3 (zeta 0.3) to 2e-2 (zeta 0) of a 1e-10 J scale, also without gravity and without glue: "
              "an audit gap of load-controlled walls that this case does not yet close");
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.glued_gravity_audit", "analytic", "Energy audit with glued discs under gravity", glued_gravity_audit);

}  // namespace dem2d::validation
