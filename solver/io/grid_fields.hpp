#pragma once
// Fields on a regular 2D grid of cells (the coarse-grained fields of `dem2d cg`,
// observe/coarse_grained_fields.hpp) and their two file formats:
//   CSV: one row per cell, `i,j,x_m,y_m` (the cell centre) then one column per field component;
//   VTK XML ImageData (.vti): the grid as an image of nx x ny cells (origin, spacing), the fields as
//   cell data (a vector field as three components, z = 0), readable by ParaView and VTK's
//   vtkXMLImageDataReader.
// Values are written with 17 significant digits.
#include <string>
#include <utility>
#include <vector>

namespace dem2d {

struct GridFields {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0, dx = 0, dy = 0;  // the lower-left corner and the cell size, m
  struct Field {
    std::string name;                          // the .vti array's name, e.g. "velocity_m_s"
    std::vector<std::string> columns;          // the CSV's column per component (1 scalar, 2 vector, 4 tensor)
    std::vector<std::vector<double>> values;   // [component][cell], cell (i, j) at i + nx j
  };
  std::vector<Field> fields;
  std::vector<std::string> comments;           // "# ..." lines of the CSV, and a comment in the .vti

  void scalar(const std::string& name, std::vector<double> v) { fields.push_back({name, {name}, {std::move(v)}}); }
  // x, y components (the .vti: three components, z = 0)
  void vector(const std::string& name, std::vector<std::string> columns, std::vector<double> x, std::vector<double> y) {
    fields.push_back({name, std::move(columns), {std::move(x), std::move(y)}});
  }
  // xx, xy, yx, yy components (the .vti: the nine components of a 3 x 3 tensor, row-major, z rows
  // and columns zero)
  void tensor(const std::string& name, std::vector<std::string> columns, std::vector<double> xx, std::vector<double> xy, std::vector<double> yx,
              std::vector<double> yy) {
    fields.push_back({name, std::move(columns), {std::move(xx), std::move(xy), std::move(yx), std::move(yy)}});
  }
};

std::string grid_fields_csv(const GridFields& g);
std::string grid_fields_vti(const GridFields& g, double time_s);
// A ParaView collection (.pvd) of .vti files: (time s, file name relative to the .pvd) in time order.
std::string grid_fields_collection(const std::vector<std::pair<double, std::string>>& frames);

}  // namespace dem2d
