#include "damage/damage_criterion.hpp"

namespace dem2d {

const std::vector<DamageCriterion>& damage_criteria() {
  static const std::vector<DamageCriterion> table{
      sliding_work_criterion(),  // Eq. 1: W_i >= W0 V_i
      overstress_criterion(),    // a bond's tension or shear above its limit
  };
  return table;
}

}  // namespace dem2d
