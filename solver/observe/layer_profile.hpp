#pragma once
// Layer profiles (paper section IV, Figures 5-8): the discs are divided into `layers` horizontal
// layers of equal depth, and each layer's mean horizontal displacement and mean rotation since the
// start of the run are reported ("the mean displacement of all particles within the layer").
//
// A disc belongs to the layer that holds its centre at the start of the run; the layers divide
// [y_min, y_max] of the starting centres into equal depths (the top edge belongs to the last
// layer), so every disc is in exactly one layer for the whole run. Displacements are unwrapped
// across the periodic seam (x + x_image W).
#include <cstdint>
#include <string>
#include <vector>

namespace dem2d {

class Simulation;

// Start positions and orientations by persistent disc id.
struct LayerReference {
  std::vector<double> x, y, theta;
  double y_min = 0, y_max = 0;
};

struct LayerRow {
  double y_low = 0, y_high = 0;  // m, at the start
  std::size_t discs = 0;
  double mean_dx = 0, mean_dy = 0, mean_rotation = 0;  // m, m, rad (counter-clockwise positive)
};

LayerReference layer_reference(const Simulation& sim);
// Layer index (0 = bottom) of a starting height.
int layer_of(double y, const LayerReference& ref, int layers);
// The profile of the current state (call observe() first).
std::vector<LayerRow> layer_profile(const Simulation& sim, const LayerReference& ref, int layers);
// The layers file: the profile and, per band, the micromechanical columns (observe/micromechanics.hpp;
// `micro` holds one row per layer, or none for the profile alone).
struct MicroRow;
std::string layer_profile_csv(const std::vector<LayerRow>& rows, const std::vector<MicroRow>& micro, double time);

}  // namespace dem2d
