#pragma once
// VTK XML PolyData (.vtp) snapshot of the discs for ParaView: one vertex per disc with radius,
// velocity, angular velocity, cluster and sliding work as point data (use a Glyph filter with the
// radius array, scale mode "scalar", factor 2, to see discs).
#include <string>

namespace dem2d {
class Simulation;
std::string vtk_polydata(const Simulation& sim);
}  // namespace dem2d
