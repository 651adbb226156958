#pragma once
// Horizontal bands of the sample for the per-layer micromechanical measures: the layer profile's
// division (observe/layer_profile.hpp: [y_min, y_max] of the disc centres in equal depths), taken at
// the state measured, so that the bands follow the sample as it dilates or compacts (band k is the
// k-th of `layers` equal slices of the sample's height now, as profile layer k is of its height at
// the start). A point belongs to the band that holds it, [lo, hi) (the top band [lo, hi]).
#include <utility>
#include <vector>

namespace dem2d {

struct Band {
  double lo = 0, hi = 0;  // m
  bool top = false;       // the topmost band, closed at hi
  bool holds(double y) const { return y >= lo && (y < hi || (top && y == hi)); }
  // The fraction of the segment from height y0 to y1 inside the band (a horizontal segment: 1 if
  // the band holds its height, else 0).
  double fraction(double y0, double y1) const;
};

// `layers` bands of equal depth over [y_min, y_max] (none for layers <= 0 or y_max <= y_min).
std::vector<Band> layer_bands(double y_min, double y_max, int layers);

// The index of the band that holds y (bands in ascending order, as layer_bands gives them), or -1.
int band_holding(const std::vector<Band>& bands, double y);
// The first and one past the last band that the segment from y0 to y1 may reach.
std::pair<std::size_t, std::size_t> bands_reached(const std::vector<Band>& bands, double y0, double y1);

}  // namespace dem2d
