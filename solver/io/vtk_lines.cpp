#include "io/vtk_lines.hpp"

#include <cstdio>

namespace dem2d {

std::size_t VtkLines::point(double px, double py) {
  x.push_back(px);
  y.push_back(py);
  const std::size_t k = x.size() - 1;
  connectivity.push_back(static_cast<std::int64_t>(k));
  return k;
}

void VtkLines::segment(double x0, double y0, double x1, double y1) {
  point(x0, y0);
  point(x1, y1);
  end_cell();
}

VtkLines::Array& VtkLines::array(const std::string& name, bool integer) {
  for (Array& a : cell_data)
    if (a.name == name) return a;
  cell_data.push_back({name, integer, {}});
  return cell_data.back();
}

std::string vtk_lines_polydata(const VtkLines& l, double time_s) {
  char b[96];
  std::string o = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  std::snprintf(b, sizeof b, "%.17g", time_s);
  o += "<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n" + std::string(b) +
       "\n</DataArray>\n</FieldData>\n";
  o += "<Piece NumberOfPoints=\"" + std::to_string(l.x.size()) + "\" NumberOfLines=\"" + std::to_string(l.offsets.size()) + "\">\n";
  o += "<Points>\n<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < l.x.size(); ++k) {
    std::snprintf(b, sizeof b, "%.9g %.9g 0\n", l.x[k], l.y[k]);
    o += b;
  }
  o += "</DataArray>\n</Points>\n<CellData>\n";
  for (const VtkLines::Array& a : l.cell_data) {
    o += std::string("<DataArray type=\"") + (a.integer ? "Int32" : "Float64") + "\" Name=\"" + a.name + "\" format=\"ascii\">\n";
    for (const double v : a.values) {
      if (a.integer) std::snprintf(b, sizeof b, "%d\n", static_cast<int>(v));
      else std::snprintf(b, sizeof b, "%.9g\n", v);
      o += b;
    }
    o += "</DataArray>\n";
  }
  o += "</CellData>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const std::int64_t c : l.connectivity) o += std::to_string(c) + "\n";
  o += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (const std::int64_t c : l.offsets) o += std::to_string(c) + "\n";
  o += "</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return o;
}

}  // namespace dem2d
