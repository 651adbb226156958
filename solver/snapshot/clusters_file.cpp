#include "snapshot/clusters_file.hpp"

#include "io/json.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

namespace {
template <class V, class F>
std::string list(const V& v, F item) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + item(v[k]);
  return s + "]";
}
}  // namespace

std::string clusters_toml(const Simulation& sim) {
  std::string out = "# dem2d clusters: the clusters and bonds of the disc state beside this file (same disc ids)\n";
  const auto num = [](double v) { return Json::number(v); };
  for (std::size_t c = 0; c < sim.clusters.clusters.size(); ++c) {
    const ClusterState& cl = sim.clusters.clusters[c];
    out += "\n[[cluster]]\nindex = " + std::to_string(c) + "\ntype = \"" + cl.shape.type_name + "\"\nalive = " +
           (cl.alive ? "true" : "false") + "\n";
    out += "members = " + list(cl.members, [](std::int32_t id) { return std::to_string(id); }) + "\n";
    std::vector<double> x, y;
    for (const auto& p : cl.shape.centres) {
      x.push_back(p.x());
      y.push_back(p.y());
    }
    out += "reference_x_m = " + list(x, num) + "\nreference_y_m = " + list(y, num) + "\nradius_m = " + list(cl.shape.radii, num) + "\n";
    std::string sb = "[";
    for (std::size_t b = 0; b < cl.shape.bonds.size(); ++b)
      sb += (b ? ", " : "") + std::to_string(cl.shape.bonds[b].first) + ", " + std::to_string(cl.shape.bonds[b].second);
    out += "shape_bonds = " + sb + "]\n";
  }
  const Bonds& b = sim.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::int32_t a = sim.discs.id[static_cast<std::size_t>(b.i[k])], c = sim.discs.id[static_cast<std::size_t>(b.j[k])];
    out += "\n[[bond]]\ndiscs = [" + std::to_string(a) + ", " + std::to_string(c) + "]\nrest_length_m = " + num(b.rest_length[k]) +
           "\ntangential_m = " + num(b.xi[k]) + "\n";
  }
  return out;
}

}  // namespace dem2d
