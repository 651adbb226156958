#include "observe/solid_fraction.hpp"

#include <algorithm>
#include <cmath>

#include "observe/love_weber_stress.hpp"

namespace dem2d {

namespace {
double area_below(double y0, double r, double c) {
  const double u = std::clamp((c - y0) / r, -1.0, 1.0);
  return r * r * (std::asin(u) + u * std::sqrt(1.0 - u * u) + 0.5 * M_PI);
}
}  // namespace

double disc_area_between(double y0, double r, double lo, double hi) {
  if (hi <= y0 - r || lo >= y0 + r || hi <= lo) return 0.0;
  return area_below(y0, r, hi) - area_below(y0, r, lo);
}

std::vector<double> band_solid_fractions(const GranularSample& s, const std::vector<Band>& bands) {
  std::vector<double> area(bands.size(), 0.0);
  for (const SampleDisc& d : s.discs) {
    const auto [first, last] = bands_reached(bands, d.y - d.r, d.y + d.r);
    for (std::size_t b = first; b < last; ++b) area[b] += disc_area_between(d.y, d.r, bands[b].lo, bands[b].hi);
  }
  const double width = sample_width(s);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const double a = width * (bands[b].hi - bands[b].lo);
    area[b] = a > 0 ? area[b] / a : 0.0;
  }
  return area;
}

}  // namespace dem2d
