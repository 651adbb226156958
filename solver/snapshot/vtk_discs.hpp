#pragma once
// The discs of a VTK frame (vtk/discs_<step>.vtp; docs/scene_reference.md "VTK output"): one vertex
// per disc at its centre, in id order, with point data
//   id, cluster (-1: free)                   Int32
//   radius (m), theta (rad), omega (rad/s), sliding_work (J), torque (N m)
//   velocity (m/s), force (N)                3 components (z = 0)
// velocity and omega are the whole-step ones of the state files; force and torque are those of the
// contacts, bonds and walls on the disc at this step (gravity not included). Call sim.observe() first.
#include <string>

#include "io/vtk_polydata.hpp"

namespace dem2d {
class Simulation;
std::string vtk_discs(const Simulation& sim, double time_s, VtkEncoding encoding);
}  // namespace dem2d
