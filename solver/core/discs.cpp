#include "core/discs.hpp"

#include <cmath>

namespace dem2d {

void Discs::resize(std::size_t n) {
  for_each_field([n](auto& field, auto fill) { field.resize(n, fill); });
}

void Discs::set_properties(std::size_t i, double r, double density, double thickness) {
  const double m = density * M_PI * r * r * thickness;  // m = rho pi r^2 t
  radius[i] = r;
  mass[i] = m;
  inv_mass[i] = 1.0 / m;
  inv_inertia[i] = 2.0 / (m * r * r);  // I = m r^2 / 2 (solid disc)
}

std::size_t Discs::add(double px, double py, double r, double density, double thickness) {
  const std::size_t i = size();
  resize(i + 1);
  x[i] = px;
  y[i] = py;
  id[i] = static_cast<std::int32_t>(i);
  set_properties(i, r, density, thickness);
  return i;
}

}  // namespace dem2d
