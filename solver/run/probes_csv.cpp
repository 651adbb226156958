#include "run/probes_csv.hpp"

#include <cstdio>

namespace dem2d {

std::string probes_header() {
  return "# dem2d probes: every [probes] disc every interval_steps steps; velocities at whole steps, forces F_n without gravity\n"
         "step,time_s,disc,x_m,y_m,x_image,theta_rad,vx_m_s,vy_m_s,omega_rad_s,fx_N,fy_N,torque_N_m,sliding_work_J\n";
}

std::string probe_rows(const Simulation& sim, const std::vector<int>& ids) {
  std::string out;
  char row[512];
  for (const int id : ids) {
    const std::size_t i = static_cast<std::size_t>(sim.index_of_id()[static_cast<std::size_t>(id)]);
    const Discs& d = sim.discs;
    std::snprintf(row, sizeof row, "%lld,%.17g,%d,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  static_cast<long long>(sim.step_count()), sim.time(), id, d.x[i], d.y[i], static_cast<int>(d.x_image[i]), d.theta[i],
                  sim.vx_now(i), sim.vy_now(i), sim.omega_now(i), sim.fx(i), sim.fy(i), sim.torque(i), d.sliding_work[i]);
    out += row;
  }
  return out;
}

}  // namespace dem2d
