#include "sim/build_simulation.hpp"

namespace dem2d {

Simulation build_simulation(const Scene& s) {
  Simulation sim;
  sim.settings.dt = s.dt;
  sim.settings.periodic_width = s.periodic_width;
  sim.settings.gx = s.gx;
  sim.settings.gy = s.gy;
  sim.settings.disc_law = s.disc_law;
  sim.settings.skin = s.skin;
  sim.settings.sort_discs = s.sort_discs;
  sim.settings.max_overlap_fraction = s.max_overlap_fraction;
  sim.settings.max_energy_residual = s.max_energy_residual;
  sim.settings.energy_check_interval = static_cast<int>(s.energy_check_interval);
  for (const DiscSpec& d : s.discs) {
    const std::size_t i = sim.discs.add(d.x, d.y, d.radius, s.density, s.thickness);
    sim.discs.theta[i] = d.theta;
    sim.discs.vx[i] = d.vx;
    sim.discs.vy[i] = d.vy;
    sim.discs.omega[i] = d.omega;
    sim.discs.cluster[i] = d.cluster;
    sim.discs.sliding_work[i] = d.sliding_work;
    sim.discs.x_image[i] = d.x_image;
  }
  sim.walls = s.walls;
  sim.initialise();
  return sim;
}

}  // namespace dem2d
