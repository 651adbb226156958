#pragma once
// The walls and the periodic cell for ParaView, as lines: each wall's profile at its current
// position (a sawtooth across the periodic width, a flat wall across the discs' extent) and, in a
// periodic domain, the cell's two vertical boundaries x = 0 and x = W. Per-line data: kind (0 wall,
// 1 periodic boundary), wall (the wall's index, -1 for a boundary), both Int32.
#include <string>

#include "io/vtk_polydata.hpp"

namespace dem2d {
class Simulation;
std::string vtk_walls(const Simulation& sim, double time_s, VtkEncoding encoding);
}  // namespace dem2d
