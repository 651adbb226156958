// The paper's suggested fracture criterion (section II): both discs of a cluster bond break off when
// the bond carries a tensile normal force above max_bond_tension_N or a shear force above
// max_bond_shear_N (either limit infinite when not given).
#include <cmath>

#include "damage/damage_criterion.hpp"

namespace dem2d {

namespace {
void mark_overstress(const CriterionInput& in, const DamageSettings& s, std::vector<std::int32_t>& out) {
  const Bonds& b = in.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.cluster[k] < 0 || static_cast<std::size_t>(b.cluster[k]) >= in.clusters) continue;  // a plain [[bond]]
    if (-b.fn[k] <= s.max_tension && std::fabs(b.ft[k]) <= s.max_shear) continue;
    out.push_back(b.i[k]);
    out.push_back(b.j[k]);
  }
}
}  // namespace

DamageCriterion overstress_criterion() {
  return {"overstress",
          {{"max_bond_tension_N", &DamageSettings::max_tension}, {"max_bond_shear_N", &DamageSettings::max_shear}},
          &DamageSettings::overstress,
          mark_overstress};
}

}  // namespace dem2d
