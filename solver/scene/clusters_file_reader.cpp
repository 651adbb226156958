#include "scene/clusters_file_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "io/text_file.hpp"
#include "io/input_error.hpp"
#include "io/toml_reader.hpp"

namespace dem2d {

namespace {
constexpr std::size_t kMaxClustersFileBytes = 256u << 20;

std::vector<int> indices(TomlTable& t, const std::string& key, int limit) {
  std::vector<int> out;
  for (const double v : t.numbers(key, Range::non_negative())) {
    if (v != std::floor(v) || v >= limit) t.refuse(key, "must hold integers in [0, " + std::to_string(limit) + ")");
    out.push_back(static_cast<int>(v));
  }
  return out;
}
}  // namespace

void read_clusters_file(const std::string& path, int first_disc, int file_discs, Scene& s) {
  const toml::value root = parse_toml(read_text_file(path, kMaxClustersFileBytes), path);
  TomlTable top(root, "", path);
  const int first_cluster = static_cast<int>(s.clusters.size());
  for (auto& t : top.tables("cluster")) {
    Scene::Cluster c;
    const long index = t.integer("index", -1, 0, 100000000);
    if (index != static_cast<long>(s.clusters.size()) - first_cluster)
      t.refuse("index", "clusters must be listed in index order 0, 1, 2, ...; expected " + std::to_string(s.clusters.size() - first_cluster));
    c.shape.type_name = t.text("type");
    c.alive = t.boolean("alive", true);
    const std::vector<int> members = indices(t, "members", file_discs);
    std::vector<int> sorted = members;
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice != sorted.end()) t.refuse("members", "disc " + std::to_string(*twice) + " is listed twice");
    const auto x = t.numbers("reference_x_m", Range::any()), y = t.numbers("reference_y_m", Range::any());
    c.shape.radii = t.numbers("radius_m", Range::positive());
    if (x.size() != members.size() || y.size() != members.size() || c.shape.radii.size() != members.size())
      t.refuse("members", "members, reference_x_m, reference_y_m and radius_m must have the same length");
    if (c.alive && members.size() < 2) t.refuse("members", "an alive cluster needs at least two discs");
    const std::vector<int> sb = indices(t, "shape_bonds", static_cast<int>(members.size()));
    if (sb.size() % 2) t.refuse("shape_bonds", "must hold pairs of local indices (an even count)");
    t.finish();
    for (std::size_t k = 0; k < members.size(); ++k) {
      const int d = first_disc + members[k];
      DiscSpec& disc = s.discs[static_cast<std::size_t>(d)];
      // (a dead cluster keeps the members it had; they now belong to its fragments or to none)
      if (c.alive && disc.cluster != index + first_cluster)
        t.refuse("members", "disc " + std::to_string(members[k]) + " has cluster " + std::to_string(disc.cluster) +
                                " in the state file, not " + std::to_string(index));
      if (std::fabs(disc.radius - c.shape.radii[k]) > 1e-9 * disc.radius)
        t.refuse("radius_m", "disc " + std::to_string(members[k]) + " has another radius in the state file");
      c.discs.push_back(d);
      c.shape.centres.emplace_back(x[k], y[k]);
    }
    for (std::size_t k = 0; k < sb.size(); k += 2) c.shape.bonds.emplace_back(sb[k], sb[k + 1]);
    s.clusters.push_back(c);
  }
  const int clusters_read = static_cast<int>(s.clusters.size()) - first_cluster;
  std::vector<char> listed(static_cast<std::size_t>(file_discs), 0);
  for (int c = first_cluster; c < first_cluster + clusters_read; ++c)
    for (const int d : s.clusters[static_cast<std::size_t>(c)].discs) listed[static_cast<std::size_t>(d - first_disc)] = 1;
  for (int d = first_disc; d < first_disc + file_discs; ++d) {
    const int cl = s.discs[static_cast<std::size_t>(d)].cluster;
    if (cl >= clusters_read + first_cluster)
      top.refuse("cluster", "disc " + std::to_string(d - first_disc) + " of the state file has cluster " + std::to_string(cl) +
                                ", but this file lists only " + std::to_string(clusters_read) + " clusters");
    if (cl >= 0 && !listed[static_cast<std::size_t>(d - first_disc)])
      top.refuse("cluster", "disc " + std::to_string(d - first_disc) + " of the state file has cluster " + std::to_string(cl) +
                                ", but is not among that cluster's members");
  }
  std::set<std::pair<int, int>> bonded;
  for (auto& t : top.tables("bond")) {
    const auto ij = t.pair("discs");
    std::array<int, 2> b{};
    for (int k = 0; k < 2; ++k) {
      const double v = ij[static_cast<std::size_t>(k)];
      if (v != std::floor(v) || v < 0 || v >= file_discs)
        t.refuse("discs", "must be two disc ids in [0, " + std::to_string(file_discs) + ")");
      b[static_cast<std::size_t>(k)] = first_disc + static_cast<int>(v);
    }
    const int ca = s.discs[static_cast<std::size_t>(b[0])].cluster, cb = s.discs[static_cast<std::size_t>(b[1])].cluster;
    if (b[0] == b[1] || ca < 0 || ca != cb) t.refuse("discs", "a bond joins two different discs of one cluster");
    if (!bonded.insert({std::min(b[0], b[1]), std::max(b[0], b[1])}).second)
      t.refuse("discs", "repeats the bond between discs " + std::to_string(b[0] - first_disc) + " and " + std::to_string(b[1] - first_disc) +
                            " (a second spring would double its stiffness)");
    s.bonds.push_back(b);
    s.bond_rest_length.push_back(t.number("rest_length_m", Range::positive()));
    s.bond_xi.push_back(t.number("tangential_m", 0.0, Range::any()));
    t.finish();
  }
  top.finish();
}

}  // namespace dem2d
