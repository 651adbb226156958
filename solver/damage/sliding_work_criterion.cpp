// The paper's criterion (Eq. 1): disc i of a cluster breaks when its sliding work W_i (Eq. 2-3)
// reaches W0 V_i, V_i = pi r_i^2 t. The threshold W0 V_i is each disc's break_work, set when the
// simulation is built (sim/build_simulation.cpp) and infinite for a free disc.
#include "damage/damage_criterion.hpp"

namespace dem2d {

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
