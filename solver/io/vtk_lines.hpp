#pragma once
// VTK XML PolyData (.vtp) of line cells: points, each cell a polyline through some of them, and
// per-cell data arrays. Shared by the force-chain and wall frames (snapshot/vtk_forces.hpp, snapshot/vtk_walls.hpp).
#include <cstdint>
#include <string>
#include <vector>

namespace dem2d {

struct VtkLines {
  std::vector<double> x, y;                // points (z = 0), m
  std::vector<std::int64_t> connectivity;  // point indices of every cell, cell after cell
  std::vector<std::int64_t> offsets;       // end of each cell in connectivity
  struct Array {
    std::string name;
    bool integer = false;
    std::vector<double> values;  // one per cell
  };
  std::vector<Array> cell_data;

  // A cell is the points added by point() since the last end_cell().
  std::size_t point(double px, double py);
  void end_cell() { offsets.push_back(static_cast<std::int64_t>(connectivity.size())); }
  void segment(double x0, double y0, double x1, double y1);  // one two-point cell
  Array& array(const std::string& name, bool integer = false);
};

std::string vtk_lines_polydata(const VtkLines& lines, double time_s);

}  // namespace dem2d
