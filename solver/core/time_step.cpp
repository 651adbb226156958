#include "core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem2d {

double critical_step(double omega, double zeta) {
  if (omega <= 0) return std::numeric_limits<double>::infinity();
  return (2.0 / omega) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

double contact_critical_step(double kn, double kt, double zeta_n, double zeta_t, double inv_m_i,
                             double inv_m_j) {
  const double inv_m = inv_m_i + inv_m_j;
  const double omega_n = std::sqrt(kn * inv_m);
  const double omega_t = std::sqrt(3.0 * kt * inv_m);  // 1/m + r^2/I = 3/m per disc
  // The tangential dashpot is c_t = 2 zeta_t sqrt(kt m_eff) with the translational m_eff, but the
  // tangential mode's mass is m_eff / 3: its true damping ratio is sqrt(3) zeta_t.
  return std::min(critical_step(omega_n, zeta_n), critical_step(omega_t, std::sqrt(3.0) * zeta_t));
}

}  // namespace dem2d
