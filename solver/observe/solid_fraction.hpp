#pragma once
// Solid fraction of a band (observe/layer_bands.hpp): the area of the discs inside the band, each
// disc's area cut exactly by the band's bounds (not counted by its centre), over the band's area
// (the sample's width times its depth; observe/love_weber_stress.hpp, sample_width). Overlapping
// discs count their common lens twice (a relative excess of order overlap / radius).
//   area of a disc of radius r, centre y0, below the height c, u = clamp((c - y0) / r, -1, 1):
//   A(c) = r^2 (asin(u) + u sqrt(1 - u^2) + pi / 2); inside [lo, hi]: A(hi) - A(lo).
#include <vector>

#include "observe/granular_sample.hpp"
#include "observe/layer_bands.hpp"

namespace dem2d {

// The area of the disc (centre height y0, radius r) between the heights lo and hi, m^2.
double disc_area_between(double y0, double r, double lo, double hi);

std::vector<double> band_solid_fractions(const GranularSample& s, const std::vector<Band>& bands);

}  // namespace dem2d
