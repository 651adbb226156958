#pragma once
// The discs of a simulation as disc-state rows (io/disc_state_csv.hpp), in persistent-id order, with
// whole-step velocities (call sim.observe() first).
#include <vector>

#include "core/disc_spec.hpp"

namespace dem2d {

class Simulation;

std::vector<DiscSpec> disc_rows(const Simulation& sim);

}  // namespace dem2d
