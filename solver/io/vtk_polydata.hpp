#pragma once
// VTK XML PolyData (.vtp; https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html): points
// (z = 0), vertex or line cells, point and cell data arrays, and the frame's time as the field
// TimeValue. Shared by the disc, force-chain and wall frames (snapshot/vtk_*.hpp).
// Encodings: binary (the default): every array in one <AppendedData encoding="raw"> block, each a
// UInt64 header and the little-endian values, compressed with zlib (vtkZLibDataCompressor, blocks of
// 32 KiB) when dem2d was built with zlib (vtk_compression()); ascii: the values as text, 17
// significant digits (the same numbers as binary).
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace dem2d {

struct VtkArray {
  enum Type { float64, int32 };
  std::string name;
  Type type = float64;
  int components = 1;
  std::vector<double> values;  // `components` per tuple, tuple after tuple
};

struct VtkPolyData {
  enum Cells { verts, lines };
  Cells cells = lines;
  std::vector<double> x, y;                // points, m
  std::vector<std::int64_t> connectivity;  // point indices of every cell, cell after cell
  std::vector<std::int64_t> offsets;       // end of each cell in connectivity
  std::deque<VtkArray> point_data, cell_data;  // a deque: references to its arrays stay valid as arrays are added

  // A cell is the points added by point() since the last end_cell().
  std::size_t point(double px, double py);
  void end_cell() { offsets.push_back(static_cast<std::int64_t>(connectivity.size())); }
  void segment(double x0, double y0, double x1, double y1);  // one two-point line cell
  // The array of that name (made, empty, on first use: an empty frame keeps its arrays).
  VtkArray& cell_array(const std::string& name, VtkArray::Type type = VtkArray::float64, int components = 1);
  VtkArray& point_array(const std::string& name, VtkArray::Type type = VtkArray::float64, int components = 1);
};

enum class VtkEncoding { binary, ascii };

std::string vtk_polydata_xml(const VtkPolyData& data, double time_s, VtkEncoding encoding);
std::string vtk_compression();  // "zlib <version>" when binary frames are compressed, else "none"

}  // namespace dem2d
