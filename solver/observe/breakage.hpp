#pragma once
// The grains of a simulation now, for the breakage factor B = D50i / D50f (Eq. 4-5): every alive
// cluster (mass of its discs, minimum caliper width of its reference shape) and every free disc
// (mass, diameter). See clusters/breakage_factor.hpp for the paper's D50 and the true mass median.
#include <vector>

#include "clusters/breakage_factor.hpp"

namespace dem2d {
class Simulation;
std::vector<clusters::Grain> current_grains(const Simulation& sim);
std::size_t free_disc_count(const Simulation& sim);
}  // namespace dem2d
