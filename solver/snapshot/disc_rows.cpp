#include "snapshot/disc_rows.hpp"

#include "sim/simulation.hpp"

namespace dem2d {

std::vector<DiscSpec> disc_rows(const Simulation& sim) {
  const Discs& d = sim.discs;
  const auto& index = sim.index_of_id();
  std::vector<DiscSpec> rows(d.size());
  for (std::size_t id = 0; id < d.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(index[id]);
    rows[id] = DiscSpec{d.x[i], d.y[i], d.theta[i], sim.vx_now(i), sim.vy_now(i), sim.omega_now(i), d.radius[i],
                        d.sliding_work[i], d.cluster[i], d.x_image[i]};
  }
  return rows;
}

}  // namespace dem2d
