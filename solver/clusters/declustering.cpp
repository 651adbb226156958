#include "clusters/declustering.hpp"

#include "clusters/rigidity.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace dem2d::clusters {
namespace {

using Bonds = std::vector<std::pair<int, int>>;
using BondSet = std::set<std::pair<int, int>>;

BondSet bond_set(const Bonds& bonds) {
  BondSet set;
  for (auto [i, j] : bonds)
    set.emplace(std::min(i, j), std::max(i, j));
  return set;
}

void check_shape(const ClusterShape& shape) {
  const int n = static_cast<int>(shape.centres.size());
  if (shape.radii.size() != shape.centres.size())
    throw std::invalid_argument("decluster: " + shape.type_name +
                                ": centres and radii differ in length");
  for (auto [i, j] : shape.bonds)
    if (i < 0 || j < 0 || i >= n || j >= n || i == j)
      throw std::invalid_argument("decluster: " + shape.type_name + ": bond (" + std::to_string(i) +
                                  "," + std::to_string(j) + ") out of range");
}

// Broken discs sorted, duplicates removed, range-checked.
std::vector<int> sorted_broken(const ClusterShape& shape, std::vector<int> broken) {
  for (int b : broken)
    if (b < 0 || b >= static_cast<int>(shape.centres.size()))
      throw std::invalid_argument("decluster: " + shape.type_name + ": broken disc " +
                                  std::to_string(b) + " out of range");
  std::sort(broken.begin(), broken.end());
  broken.erase(std::unique(broken.begin(), broken.end()), broken.end());
  return broken;
}

// The first catalogue type (of `candidates`) whose bond graph the sub-assembly has.
std::optional<Fragment> identify(const std::vector<int>& discs, const Bonds& bonds,
                                 const std::vector<const ClusterType*>& candidates) {
  for (const ClusterType* type : candidates)
    if (auto numbering = match_numbering(*type, discs, bonds))
      return Fragment{type->name, *numbering};
  return std::nullopt;
}

std::vector<const ClusterType*> all_catalogue_types() {
  std::vector<const ClusterType*> types;
  for (const ClusterType& t : catalogue())
    types.push_back(&t);
  return types;
}

// Free discs = those in no fragment.
DeclusterResult finish(std::vector<Fragment> fragments, int disc_count) {
  std::vector<bool> in_fragment(static_cast<std::size_t>(disc_count), false);
  for (const Fragment& f : fragments)
    for (int d : f.discs)
      in_fragment[static_cast<std::size_t>(d)] = true;
  DeclusterResult result;
  std::sort(fragments.begin(), fragments.end(), [](const Fragment& a, const Fragment& b) {
    return *std::min_element(a.discs.begin(), a.discs.end()) <
           *std::min_element(b.discs.begin(), b.discs.end());
  });
  result.fragments = std::move(fragments);
  for (int d = 0; d < disc_count; ++d)
    if (!in_fragment[static_cast<std::size_t>(d)]) result.free_discs.push_back(d);
  return result;
}

// Maximal rigid sets of the shape without the `removed` discs (indices of `shape`).
std::vector<std::vector<int>> rigid_sets_without(const ClusterShape& shape,
                                                 const std::vector<int>& removed) {
  const std::set<int> gone(removed.begin(), removed.end());
  Bonds kept;
  for (auto [i, j] : shape.bonds)
    if (!gone.count(i) && !gone.count(j)) kept.emplace_back(i, j);
  return maximal_rigid_fragments(shape.centres, shape.radii, kept);
}

std::string describe_counts(int singles, const std::map<std::string, int>& counts) {
  std::ostringstream out;
  out << singles << " single(s)";
  for (const auto& [type, count] : counts)
    out << ", " << count << " " << type;
  return out.str();
}

// Table 1 applied to one disc of a shape that is exactly its (tabulated) catalogue type.
DeclusterResult break_one_by_table(const ClusterShape& shape, int disc,
                                   const DeclusteringTable& table) {
  const ClusterType* type = find_cluster_type(shape.type_name);
  if (!type || !table.covers(shape.type_name))
    throw std::runtime_error("decluster (table mode): Table 1 (" + table.source +
                             ") does not cover cluster type '" + shape.type_name +
                             "'; use rigidity mode for shapes the table does not list");
  if (type->centres_d.size() != shape.centres.size() ||
      bond_set(type->bonds) != bond_set(shape.bonds))
    throw std::runtime_error("decluster (table mode): the discs and bonds given for '" +
                             shape.type_name + "' are not that type in its catalogue numbering");
  const Table1Row* row = table.find(shape.type_name, disc + 1);
  if (!row)
    throw std::runtime_error("decluster (table mode): " + table.source + " has no row for " +
                             shape.type_name + " breaking disc " + std::to_string(disc + 1));
  std::vector<const ClusterType*> tabulated;
  for (const std::string& name : table.fragment_types)
    if (const ClusterType* t = find_cluster_type(name)) tabulated.push_back(t);
  std::vector<Fragment> fragments;
  std::map<std::string, int> counts;
  for (const std::vector<int>& set : rigid_sets_without(shape, {disc})) {
    std::optional<Fragment> f = identify(set, shape.bonds, tabulated);
    if (!f) {
      std::ostringstream discs;
      for (int d : set)
        discs << ' ' << d + 1;
      throw std::runtime_error("decluster (table mode): breaking disc " + std::to_string(disc + 1) +
                               " of " + shape.type_name + " leaves a rigid fragment (discs" +
                               discs.str() +
                               ") whose shape Table 1 does not cover; use rigidity mode");
    }
    ++counts[f->type_name];
    fragments.push_back(std::move(*f));
  }
  DeclusterResult result = finish(std::move(fragments), static_cast<int>(shape.centres.size()));
  const int singles = static_cast<int>(result.free_discs.size());
  if (singles != row->singles || counts != row->fragments)
    throw std::runtime_error("decluster (table mode): geometry and Table 1 disagree for " +
                             shape.type_name + " breaking disc " + std::to_string(disc + 1) +
                             ": table says " + describe_counts(row->singles, row->fragments) +
                             ", geometry gives " + describe_counts(singles, counts));
  return result;
}

}  // namespace

std::string to_string(DeclusterMode mode) {
  return mode == DeclusterMode::table ? "table" : "rigidity";
}

DeclusterMode parse_decluster_mode(const std::string& text) {
  if (text == "table") return DeclusterMode::table;
  if (text == "rigidity") return DeclusterMode::rigidity;
  throw std::invalid_argument("declustering mode must be 'table' or 'rigidity', got '" + text +
                              "'");
}

ClusterShape intact_shape(const ClusterType& type) {
  return {type.name, type.centres_d, std::vector<double>(type.centres_d.size(), 0.5), type.bonds};
}

ClusterShape fragment_shape(const ClusterShape& parent, const Fragment& fragment) {
  ClusterShape shape;
  shape.type_name = fragment.type_name;
  std::map<int, int> local;
  for (std::size_t k = 0; k < fragment.discs.size(); ++k) {
    const int d = fragment.discs[k];
    local[d] = static_cast<int>(k);
    shape.centres.push_back(parent.centres.at(static_cast<std::size_t>(d)));
    shape.radii.push_back(parent.radii.at(static_cast<std::size_t>(d)));
  }
  for (auto [i, j] : parent.bonds)
    if (local.count(i) && local.count(j)) shape.bonds.emplace_back(local[i], local[j]);
  return shape;
}

std::optional<std::vector<int>> match_numbering(const ClusterType& type,
                                                const std::vector<int>& discs, const Bonds& bonds) {
  if (type.centres_d.size() != discs.size()) return std::nullopt;
  const std::set<int> members(discs.begin(), discs.end());
  BondSet internal;
  for (auto [i, j] : bond_set(bonds))
    if (members.count(i) && members.count(j)) internal.emplace(i, j);
  if (internal.size() != type.bonds.size()) return std::nullopt;
  std::vector<int> perm(members.begin(), members.end());
  do {
    bool same = true;
    for (auto [a, b] : type.bonds) {
      const int i = perm[static_cast<std::size_t>(a)], j = perm[static_cast<std::size_t>(b)];
      if (!internal.count({std::min(i, j), std::max(i, j)})) {
        same = false;
        break;
      }
    }
    if (same) return perm;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return std::nullopt;
}

DeclusterResult decluster_by_rigidity(const ClusterShape& shape, const std::vector<int>& broken) {
  check_shape(shape);
  const std::vector<const ClusterType*> types = all_catalogue_types();
  std::vector<Fragment> fragments;
  for (const std::vector<int>& set : rigid_sets_without(shape, sorted_broken(shape, broken))) {
    std::optional<Fragment> f = identify(set, shape.bonds, types);
    fragments.push_back(f ? std::move(*f) : Fragment{untabulated_type_name, set});
  }
  return finish(std::move(fragments), static_cast<int>(shape.centres.size()));
}

DeclusterResult decluster_by_table(const ClusterShape& shape, const std::vector<int>& broken,
                                   const DeclusteringTable& table) {
  check_shape(shape);
  const int n = static_cast<int>(shape.centres.size());
  std::vector<Fragment> fragments{Fragment{shape.type_name, {}}};
  for (int d = 0; d < n; ++d)
    fragments.front().discs.push_back(d);
  for (int disc : sorted_broken(shape, broken)) {  // increasing local disc number
    auto holder = std::find_if(fragments.begin(), fragments.end(), [disc](const Fragment& f) {
      return std::find(f.discs.begin(), f.discs.end(), disc) != f.discs.end();
    });
    if (holder == fragments.end()) continue;  // already free
    const Fragment parent = *holder;
    fragments.erase(holder);
    const ClusterShape piece = fragment_shape(shape, parent);
    const int local = static_cast<int>(std::find(parent.discs.begin(), parent.discs.end(), disc) -
                                       parent.discs.begin());
    for (Fragment f : break_one_by_table(piece, local, table).fragments) {
      for (int& d : f.discs)
        d = parent.discs[static_cast<std::size_t>(d)];
      // Renumber in the indices of `shape`, so the numbering does not depend on the path.
      f.discs = *match_numbering(*find_cluster_type(f.type_name), f.discs, shape.bonds);
      fragments.push_back(std::move(f));
    }
  }
  return finish(std::move(fragments), n);
}

DeclusterResult decluster(const ClusterShape& shape, const std::vector<int>& broken,
                          DeclusterMode mode, const DeclusteringTable& table) {
  return mode == DeclusterMode::table ? decluster_by_table(shape, broken, table)
                                      : decluster_by_rigidity(shape, broken);
}

}  // namespace dem2d::clusters
