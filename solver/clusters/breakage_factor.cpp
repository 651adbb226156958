#include "clusters/breakage_factor.hpp"

#include <algorithm>
#include <stdexcept>

namespace dem2d::clusters {
namespace {

double total_mass(const std::vector<Grain>& grains) {
  if (grains.empty()) throw std::invalid_argument("breakage factor: no grains");
  double mass = 0.0;
  for (const Grain& g : grains) {
    if (!(g.mass_kg > 0.0) || !(g.min_caliper_m > 0.0))
      throw std::invalid_argument("breakage factor: every grain needs mass > 0 and size > 0");
    mass += g.mass_kg;
  }
  return mass;
}

}  // namespace

double paper_d50(const std::vector<Grain>& grains) {
  const double mass = total_mass(grains);
  double weighted = 0.0;
  for (const Grain& g : grains)
    weighted += g.mass_kg * g.min_caliper_m;
  return weighted / mass;
}

double mass_median_size(const std::vector<Grain>& grains) {
  const double mass = total_mass(grains);
  std::vector<Grain> sorted = grains;
  std::sort(sorted.begin(), sorted.end(),
            [](const Grain& a, const Grain& b) { return a.min_caliper_m < b.min_caliper_m; });
  // Points (D_k, F_k) of the cumulative curve, one per distinct size.
  std::vector<double> size, fraction;
  double passing = 0.0;
  for (const Grain& g : sorted) {
    passing += g.mass_kg;
    if (!size.empty() && size.back() == g.min_caliper_m) {
      fraction.back() = passing / mass;
    } else {
      size.push_back(g.min_caliper_m);
      fraction.push_back(passing / mass);
    }
  }
  if (fraction.front() >= 0.5) return size.front();
  for (std::size_t k = 1; k < size.size(); ++k)
    if (fraction[k] >= 0.5) {
      const double s = (0.5 - fraction[k - 1]) / (fraction[k] - fraction[k - 1]);
      return size[k - 1] + s * (size[k] - size[k - 1]);
    }
  return size.back();  // reached only through rounding of the last fraction
}

double breakage_factor(double d50_initial, double d50_final) {
  if (!(d50_initial > 0.0) || !(d50_final > 0.0))
    throw std::invalid_argument("breakage_factor: D50 values must be > 0");
  return d50_initial / d50_final;
}

}  // namespace dem2d::clusters
