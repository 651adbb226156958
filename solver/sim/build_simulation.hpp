#pragma once
// Assembles a Simulation from a checked Scene: only the parts the scene names.
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace dem2d {
// Returns an initialised simulation (forces at t = 0 computed).
Simulation build_simulation(const Scene& scene);
}  // namespace dem2d
