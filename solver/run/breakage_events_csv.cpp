#include "run/breakage_events_csv.hpp"

#include <cstdio>

namespace dem2d {

std::string break_events_csv(const Simulation& sim) {
  std::string out = "# dem2d breakage events: one row per disc leaving a cluster; criterion sliding_work (Eq. 1), overstress, or "
                    "declustering (left without a rigid sub-assembly)\n"
                    "step,time_s,disc_id,cluster,cluster_type,criterion,sliding_work_J,threshold_J,max_bond_tension_N,max_bond_shear_N\n";
  char b[512];
  for (const BreakEvent& e : sim.break_events) {
    std::snprintf(b, sizeof b, "%lld,%.12g,%d,%d,%s,%s,%.12g,%.12g,%.12g,%.12g\n", e.step, e.time, e.disc_id, e.cluster, e.cluster_type.c_str(),
                  e.criterion.c_str(), e.sliding_work, e.threshold_work, e.max_bond_tension, e.max_bond_shear);
    out += b;
  }
  return out;
}

}  // namespace dem2d
