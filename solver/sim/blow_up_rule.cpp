#include "sim/blow_up_rule.hpp"

#include <cmath>
#include <sstream>

namespace dem2d {

std::string blow_up_reason(const EnergyLedger& e, const std::vector<Wall>& walls, double max_energy_growth) {
  const struct { const char* name; double value; } energies[] = {
      {"kinetic", e.kinetic},   {"elastic", e.elastic},           {"initial", e.initial},
      {"friction", e.friction}, {"viscous", e.viscous},           {"external work", e.external},
      {"bond breakage", e.bond_breakage}, {"sliding work", e.sliding_work}};
  std::ostringstream m;
  for (const auto& q : energies)
    if (!std::isfinite(q.value)) {
      m << "non-finite energy: " << q.name << " = " << q.value << " J";
      return m.str();
    }
  for (const Wall& w : walls)
    for (const double v : {w.fx, w.fy, w.ox, w.oy, w.dx_total, w.dy_total, w.vx, w.vy})
      if (!std::isfinite(v)) {
        m << "non-finite force, position or velocity of wall " << w.name;
        return m.str();
      }
  if (e.relative_growth() > max_energy_growth) {
    m << "energy grew: kinetic + elastic is " << e.relative_growth() << " times the energy put in";
    return m.str();
  }
  return "";
}

}  // namespace dem2d
