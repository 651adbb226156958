#pragma once
// VTK XML PolyData (.vtp) snapshot of the discs for ParaView: one vertex per disc with id, radius,
// velocity, angular velocity, cluster and sliding work as point data (use a Glyph filter with the
// radius array, scale mode "scalar", factor 2, to see discs; docs/scene_reference.md "VTK output").
// The frame's time is the field TimeValue.
#include <string>

namespace dem2d {
class Simulation;
std::string vtk_polydata(const Simulation& sim, double time_s);
}  // namespace dem2d
