#pragma once
// The clusters of a running simulation: for each, its current type and shape (reference geometry in
// local-number order, remaining bonds) and its member discs (persistent ids, in the same order).
// Broken clusters stay in the list as dead entries so cluster indices stay stable.
#include <cstdint>
#include <string>
#include <vector>

#include "clusters/declustering.hpp"

namespace dem2d {

struct ClusterState {
  clusters::ClusterShape shape;        // type name, reference centres (m), radii, bonds (local indices)
  std::vector<std::int32_t> members;   // persistent disc ids; members[k] plays local number k + 1
  bool alive = true;
};

struct ClusterSet {
  std::vector<ClusterState> clusters;
  std::size_t alive_count() const {
    std::size_t n = 0;
    for (const auto& c : clusters) n += c.alive;
    return n;
  }
};

}  // namespace dem2d
