#include "snapshot/vtk_writer.hpp"

#include <cstdio>

#include "sim/simulation.hpp"

namespace dem2d {

std::string vtk_polydata(const Simulation& sim, double time_s) {
  const Discs& d = sim.discs;
  const std::size_t n = d.size();
  const auto& index = sim.index_of_id();
  std::string o = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  char t[64];
  std::snprintf(t, sizeof t, "%.17g", time_s);
  o += "<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n" + std::string(t) +
       "\n</DataArray>\n</FieldData>\n";
  o += "<Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" + std::to_string(n) + "\">\n";
  char b[160];
  auto array = [&](const char* name, int comps, auto value) {
    o += std::string("<DataArray type=\"Float64\" Name=\"") + name + "\" NumberOfComponents=\"" + std::to_string(comps) + "\" format=\"ascii\">\n";
    for (std::size_t id = 0; id < n; ++id) {
      value(static_cast<std::size_t>(index[id]), b);
      o += b;
    }
    o += "</DataArray>\n";
  };
  o += "<Points>\n";
  array("position", 3, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%.9g %.9g 0\n", d.x[i], d.y[i]); });
  o += "</Points>\n<PointData Scalars=\"radius\">\n";
  array("id", 1, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%d\n", d.id[i]); });
  array("radius", 1, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%.9g\n", d.radius[i]); });
  array("velocity", 3, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%.9g %.9g 0\n", sim.vx_now(i), sim.vy_now(i)); });
  array("omega", 1, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%.9g\n", sim.omega_now(i)); });
  array("cluster", 1, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%d\n", d.cluster[i]); });
  array("sliding_work", 1, [&](std::size_t i, char* s) { std::snprintf(s, 160, "%.9g\n", d.sliding_work[i]); });
  o += "</PointData>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o += std::to_string(k) + "\n";
  o += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o += std::to_string(k + 1) + "\n";
  o += "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return o;
}

}  // namespace dem2d
