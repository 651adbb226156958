#include "observe/rest_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "boundaries/wall_motion_law.hpp"
#include "boundaries/servo.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

std::string RestMeasure::describe() const {
  char b[200];
  std::snprintf(b, sizeof b, "unbalanced force ratio %.3g, kinetic/elastic %.3g, servo force error %.3g", unbalanced_force_ratio,
                kinetic_energy_ratio, servo_force_error);
  return b;
}

RestMeasure measure_rest(const Simulation& sim) {
  RestMeasure m;
  const auto& d = sim.discs;
  // over the free discs: the unbalanced force, and the translational kinetic energy (a disc spinning
  // in place does not move the packing, and without friction -- the dense preparation -- its spin
  // can never decay)
  double unbalanced = 0, kinetic = 0;
  std::size_t free = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d.glued[i]) continue;
    unbalanced += std::hypot(sim.fx(i) + d.mass[i] * sim.settings.gx, sim.fy(i) + d.mass[i] * sim.settings.gy);
    kinetic += 0.5 * d.mass[i] * (sim.vx_now(i) * sim.vx_now(i) + sim.vy_now(i) * sim.vy_now(i));
    ++free;
  }
  const Simulation::ContactStats c = sim.contact_stats();
  const double mean_fn = c.count > 0 ? c.normal_force_sum / static_cast<double>(c.count) : 0.0;
  const double mean_unbalanced = free > 0 ? unbalanced / static_cast<double>(free) : 0.0;
  // no contact force at all: at rest only if nothing is unbalanced either
  m.unbalanced_force_ratio = mean_fn > 0 ? mean_unbalanced / mean_fn : (mean_unbalanced > 0 ? INFINITY : 0.0);
  m.kinetic_energy_ratio = sim.ledger.elastic > 0 ? kinetic / sim.ledger.elastic : (kinetic != 0 ? INFINITY : 0.0);
  for (const Wall& w : sim.walls) {
    if (!motion_law(w.motion).holds_target) continue;
    m.servo_force_error = std::max(m.servo_force_error, std::fabs(servo_force_error(w)) / std::hypot(w.load_fx, w.load_fy));
  }
  return m;
}

}  // namespace dem2d
