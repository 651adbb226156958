#include "snapshot/vtk_collection.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <tuple>

#include "snapshot/vtk_forces.hpp"
#include "snapshot/vtk_walls.hpp"
#include "snapshot/vtk_discs.hpp"

namespace dem2d {
namespace {
const char* const kParts[] = {"discs", "forces", "walls"};

std::string frame_name(int part, long step) {
  char b[64];
  std::snprintf(b, sizeof b, "vtk/%s_%09ld.vtp", kParts[part], step);
  return b;
}
}  // namespace

std::vector<std::pair<std::string, std::string>> vtk_frame(const Simulation& sim, long step, double dt, VtkEncoding encoding) {
  const double t = static_cast<double>(step) * dt;
  return {{frame_name(0, step), vtk_discs(sim, t, encoding)},
          {frame_name(1, step), vtk_force_chains(sim, t, encoding)},
          {frame_name(2, step), vtk_walls(sim, t, encoding)}};
}

std::string vtk_collection(const std::vector<std::string>& written, double dt) {
  std::vector<std::tuple<long, int, std::string>> frames;
  for (const std::string& f : written)
    for (int part = 0; part < 3; ++part) {
      long step = 0;
      char tail = 0;
      const std::string prefix = std::string("vtk/") + kParts[part] + "_%ld.vt%c";
      if (std::sscanf(f.c_str(), prefix.c_str(), &step, &tail) == 2 && tail == 'p' && f == frame_name(part, step))
        frames.emplace_back(step, part, f);
    }
  std::sort(frames.begin(), frames.end());
  std::string o = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  char b[256];
  for (const auto& [step, part, name] : frames) {
    std::snprintf(b, sizeof b, "<DataSet timestep=\"%.17g\" group=\"\" part=\"%d\" file=\"%s\"/>\n", static_cast<double>(step) * dt, part,
                  name.c_str());
    o += b;
  }
  o += "</Collection>\n</VTKFile>\n";
  return o;
}

}  // namespace dem2d
