#pragma once
// A run's VTK frames and their ParaView collection (run.pvd).
// Every frame at step k is three files: vtk/discs_<k>.vtp (snapshot/vtk_discs.hpp), vtk/forces_<k>.vtp
// (snapshot/vtk_forces.hpp) and vtk/walls_<k>.vtp (snapshot/vtk_walls.hpp), <k> nine digits; its time is k dt.
// run.pvd lists them as parts 0, 1, 2 of each time step, so ParaView opens the run as one time
// series with three blocks.
#include <string>
#include <utility>
#include <vector>

#include "io/vtk_polydata.hpp"

namespace dem2d {
class Simulation;
// The files of the frame at step k (name relative to the output folder, content). Observe sim first.
std::vector<std::pair<std::string, std::string>> vtk_frame(const Simulation& sim, long step, double dt, VtkEncoding encoding);
// run.pvd for the frame files among `written` (the output folder's files, in any order).
std::string vtk_collection(const std::vector<std::string>& written, double dt);
}  // namespace dem2d
