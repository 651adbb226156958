#include "observe/layer_bands.hpp"

#include <algorithm>


namespace dem2d {

double Band::fraction(double y0, double y1) const {
  const double a = std::min(y0, y1), b = std::max(y0, y1);
  if (b == a) return holds(a) ? 1.0 : 0.0;
  const double inside = std::min(b, hi) - std::max(a, lo);
  return inside > 0 ? inside / (b - a) : 0.0;
}

std::vector<Band> layer_bands(double y_min, double y_max, int layers) {
  if (layers <= 0 || !(y_max > y_min)) return {};
  std::vector<Band> bands(static_cast<std::size_t>(layers));
  const double depth = (y_max - y_min) / layers;
  for (int k = 0; k < layers; ++k) {
    Band& b = bands[static_cast<std::size_t>(k)];
    b.lo = y_min + k * depth;
    b.hi = k + 1 == layers ? y_max : y_min + (k + 1) * depth;
    b.top = k + 1 == layers;
  }
  return bands;
}

int band_holding(const std::vector<Band>& bands, double y) {
  const auto [first, last] = bands_reached(bands, y, y);
  for (std::size_t b = first; b < last; ++b)
    if (bands[b].holds(y)) return static_cast<int>(b);
  return -1;
}

std::pair<std::size_t, std::size_t> bands_reached(const std::vector<Band>& bands, double y0, double y1) {
  const double a = std::min(y0, y1), b = std::max(y0, y1);
  // the first band whose top is at or above a, up to the first whose bottom is above b
  const auto first = std::lower_bound(bands.begin(), bands.end(), a, [](const Band& x, double v) { return x.hi < v; });
  const auto last = std::upper_bound(first, bands.end(), b, [](double v, const Band& x) { return v < x.lo; });
  return {static_cast<std::size_t>(first - bands.begin()), static_cast<std::size_t>(last - bands.begin())};
}

}  // namespace dem2d
