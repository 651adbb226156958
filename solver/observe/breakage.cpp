#include "observe/breakage.hpp"

#include "clusters/caliper.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

std::vector<clusters::Grain> current_grains(const Simulation& sim) {
  std::vector<clusters::Grain> g;
  const auto& index = sim.index_of_id();
  for (const ClusterState& c : sim.clusters.clusters) {
    if (!c.alive) continue;
    double m = 0;
    for (const std::int32_t id : c.members) m += sim.discs.mass[static_cast<std::size_t>(index[static_cast<std::size_t>(id)])];
    g.push_back({m, clusters::min_caliper_width(c.shape.centres, c.shape.radii.front())});
  }
  for (std::size_t i = 0; i < sim.discs.size(); ++i)
    if (sim.discs.cluster[i] < 0) g.push_back({sim.discs.mass[i], 2.0 * sim.discs.radius[i]});
  return g;
}

std::size_t free_disc_count(const Simulation& sim) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < sim.discs.size(); ++i) n += sim.discs.cluster[i] < 0;
  return n;
}

}  // namespace dem2d
