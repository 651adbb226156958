// The paper's criterion (Eq. 1): disc i of a cluster breaks when its sliding work W_i (Eq. 2-3)
// reaches W_i^max = W0 V_i. V_i is the disc's volume pi r_i^2 t (volume = "disc", the default: a 2D
// disc of the domain's thickness t) or the sphere of the disc's radius (4/3) pi r_i^3 (volume =
// "sphere"): the paper calls V_i "the DEM particle's volume" without saying which (docs/design.md,
// "Eq. 1's volume"). The threshold is each disc's break_work, set when the simulation is built
// (sim/build_simulation.cpp) and infinite for a free disc.
#include <cmath>
#include <stdexcept>

#include "damage/damage_criterion.hpp"

namespace dem2d {

DiscVolume parse_disc_volume(const std::string& name) {
  if (name == "disc") return DiscVolume::disc;
  if (name == "sphere") return DiscVolume::sphere;
  throw std::invalid_argument("unknown Eq. 1 volume \"" + name + "\" (disc or sphere)");
}

double sliding_work_threshold(const DamageSettings& s, double radius, double thickness) {
  // Eq. 1: W_i^max = W0 V_i (the disc's product in this order: the thresholds of runs before the
  // sphere reading existed are reproduced to the bit)
  if (s.volume == DiscVolume::sphere) return s.W0 * (4.0 / 3.0 * M_PI * radius * radius * radius);
  return s.W0 * M_PI * radius * radius * thickness;
}

namespace {
void mark_sliding_work(const CriterionInput& in, const DamageSettings&, std::vector<std::int32_t>& out) {
  const Discs& d = in.discs;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d.sliding_work[i] >= d.break_work[i]) out.push_back(static_cast<std::int32_t>(i));
}
}  // namespace

DamageCriterion sliding_work_criterion() {
  return {"sliding_work", {{"W0_J_m3", &DamageSettings::W0}}, &DamageSettings::sliding_work, mark_sliding_work};
}

}  // namespace dem2d
