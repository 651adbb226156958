#pragma once
// Random granular samples (the paper's section IV): N grains of one type, or the paper's CMIX mix
// (per 500: 50 C3 and 75 each of C4, C5A, C6A, C6B, C6C, C7A), or single 0.300 mm discs, at random
// positions and orientations without overlap inside a region; seeded GSL Mersenne twister, so the
// same seed gives the same sample.
#include <cstdint>
#include <string>

#include "scene/scene.hpp"

namespace dem2d {

struct SampleSpec {
  std::string grains;        // a cluster type, "Single" or "CMIX"
  int count = 0;             // grains (clusters or single discs)
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // region, m; periodic across the seam when it spans the width
  std::uint64_t seed = 1;
  double size_scale = 1.0;   // multiplies the Table 2 sizes
  long max_attempts = 10000; // random tries per grain before giving up
};

// Appends the grains to `s` (discs, bonds, clusters). Throws std::runtime_error naming the grain
// that could not be placed.
void generate_sample(Scene& s, const SampleSpec& spec);

}  // namespace dem2d
