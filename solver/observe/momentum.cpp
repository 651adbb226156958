#include "observe/momentum.hpp"

#include <cmath>

namespace dem2d {

Momentum leapfrog_momentum(const Discs& d, double periodic_width) {
  Momentum m;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double x = d.x[i] + (periodic_width > 0 ? d.x_image[i] * periodic_width : 0.0);
    const double px = d.mass[i] * d.vx[i], py = d.mass[i] * d.vy[i], spin = d.omega[i] / d.inv_inertia[i];
    m.px += px;
    m.py += py;
    m.L += x * py - d.y[i] * px + spin;
    m.p_scale += std::hypot(px, py);
    m.L_scale += std::fabs(x * py - d.y[i] * px) + std::fabs(spin);
  }
  return m;
}

}  // namespace dem2d
