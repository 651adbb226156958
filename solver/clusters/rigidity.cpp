#include "clusters/rigidity.hpp"

#include <algorithm>
#include <bitset>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace dem2d::clusters {
namespace {

using Bonds = std::vector<std::pair<int, int>>;

// Bonds as (i < j), duplicates removed, indices checked against n.
Bonds normalised_bonds(const Bonds& bonds, int n) {
  Bonds out;
  for (auto [i, j] : bonds) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j)
      throw std::invalid_argument("rigidity: bond (" + std::to_string(i) + "," + std::to_string(j) +
                                  ") is not a pair of distinct discs of " + std::to_string(n));
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void check_sizes(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& radii) {
  if (centres.size() != radii.size())
    throw std::invalid_argument("rigidity: centres and radii differ in length");
  for (double r : radii)
    if (!(r > 0.0)) throw std::invalid_argument("rigidity: every radius must be > 0");
}

int popcount(std::uint32_t m) {
  return static_cast<int>(std::bitset<32>(m).count());
}

// True when the discs of `mask` form one connected piece of the bond graph `adjacency`.
bool connected(std::uint32_t mask, const std::vector<std::uint32_t>& adjacency) {
  std::uint32_t reached = mask & (~mask + 1u);  // lowest member
  for (std::uint32_t frontier = reached; frontier != 0;) {
    std::uint32_t next = 0;
    for (int k = 0; k < 32; ++k)
      if (frontier & (1u << k)) next |= adjacency[static_cast<std::size_t>(k)];
    next &= mask & ~reached;
    reached |= next;
    frontier = next;
  }
  return reached == mask;
}

// Connected components of the bond graph, each sorted ascending.
std::vector<std::vector<int>> components(int n, const Bonds& bonds) {
  std::vector<int> label(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    label[static_cast<std::size_t>(i)] = i;
  auto root = [&](int i) {
    while (label[static_cast<std::size_t>(i)] != i)
      i = label[static_cast<std::size_t>(i)];
    return i;
  };
  for (auto [i, j] : bonds)
    label[static_cast<std::size_t>(std::max(root(i), root(j)))] = std::min(root(i), root(j));
  std::vector<std::vector<int>> groups(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    groups[static_cast<std::size_t>(root(i))].push_back(i);
  std::vector<std::vector<int>> out;
  for (auto& g : groups)
    if (!g.empty()) out.push_back(std::move(g));
  return out;
}

}  // namespace

Eigen::MatrixXd compatibility_matrix(const std::vector<Eigen::Vector2d>& centres,
                                     const std::vector<double>& radii, const Bonds& bonds,
                                     const std::vector<int>& discs) {
  check_sizes(centres, radii);
  const int n = static_cast<int>(centres.size());
  std::vector<int> column(static_cast<std::size_t>(n), -1);
  double mean_radius = 0.0;
  for (std::size_t a = 0; a < discs.size(); ++a) {
    const int d = discs[a];
    if (d < 0 || d >= n) throw std::invalid_argument("rigidity: disc index out of range");
    column[static_cast<std::size_t>(d)] = static_cast<int>(3 * a);
    mean_radius += radii[static_cast<std::size_t>(d)];
  }
  mean_radius /= std::max<std::size_t>(discs.size(), 1);
  Bonds internal;
  for (auto [i, j] : normalised_bonds(bonds, n))
    if (column[static_cast<std::size_t>(i)] >= 0 && column[static_cast<std::size_t>(j)] >= 0)
      internal.emplace_back(i, j);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(2 * internal.size()),
                                            static_cast<Eigen::Index>(3 * discs.size()));
  for (std::size_t b = 0; b < internal.size(); ++b) {
    const auto [i, j] = internal[b];
    const Eigen::Vector2d nrm =
        (centres[static_cast<std::size_t>(j)] - centres[static_cast<std::size_t>(i)]).normalized();
    const Eigen::Vector2d tan(-nrm.y(), nrm.x());
    const Eigen::Index row = static_cast<Eigen::Index>(2 * b);
    const Eigen::Index ci = column[static_cast<std::size_t>(i)];
    const Eigen::Index cj = column[static_cast<std::size_t>(j)];
    A.block<1, 2>(row, ci) = -nrm.transpose();
    A.block<1, 2>(row, cj) = nrm.transpose();
    A.block<1, 2>(row + 1, ci) = -tan.transpose();
    A.block<1, 2>(row + 1, cj) = tan.transpose();
    // Rotation columns hold r_mean * theta, so the entries are r_i / r_mean.
    A(row + 1, ci + 2) = -radii[static_cast<std::size_t>(i)] / mean_radius;
    A(row + 1, cj + 2) = -radii[static_cast<std::size_t>(j)] / mean_radius;
  }
  return A;
}

bool is_rigid(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& radii,
              const Bonds& bonds, const std::vector<int>& discs) {
  if (discs.size() < 3) return false;
  const Eigen::MatrixXd A = compatibility_matrix(centres, radii, bonds, discs);
  if (A.rows() == 0) return false;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(rigidity_rank_threshold);
  return qr.rank() == static_cast<Eigen::Index>(3 * discs.size() - 3);
}

std::vector<std::vector<int>> maximal_rigid_fragments(const std::vector<Eigen::Vector2d>& centres,
                                                      const std::vector<double>& radii,
                                                      const Bonds& bonds) {
  check_sizes(centres, radii);
  const int n = static_cast<int>(centres.size());
  const Bonds unique_bonds = normalised_bonds(bonds, n);
  std::vector<std::vector<int>> fragments;
  for (const std::vector<int>& comp : components(n, unique_bonds)) {
    const int m = static_cast<int>(comp.size());
    if (m < 3) continue;
    if (m > max_discs_per_rigidity_component)
      throw std::length_error("maximal_rigid_fragments: a bonded component of " +
                              std::to_string(m) + " discs exceeds the exact-search limit of " +
                              std::to_string(max_discs_per_rigidity_component) + " discs");
    std::vector<int> local(static_cast<std::size_t>(n), -1);
    for (int a = 0; a < m; ++a)
      local[static_cast<std::size_t>(comp[static_cast<std::size_t>(a)])] = a;
    std::vector<std::uint32_t> adjacency(32, 0u);
    for (auto [i, j] : unique_bonds) {
      const int a = local[static_cast<std::size_t>(i)], b = local[static_cast<std::size_t>(j)];
      if (a < 0 || b < 0) continue;
      adjacency[static_cast<std::size_t>(a)] |= 1u << b;
      adjacency[static_cast<std::size_t>(b)] |= 1u << a;
    }
    std::vector<std::uint32_t> masks;
    for (std::uint32_t mask = 1; mask < (1u << m); ++mask)
      if (popcount(mask) >= 3) masks.push_back(mask);
    // Largest first; among equal sizes, ascending mask, so the search is deterministic.
    std::stable_sort(masks.begin(), masks.end(),
                     [](std::uint32_t a, std::uint32_t b) { return popcount(a) > popcount(b); });
    std::uint32_t taken = 0;
    for (std::uint32_t mask : masks) {
      if (mask & taken) continue;
      // Necessary conditions before the rank test: every disc keeps >= 2 internal bonds
      // (one bond leaves it 3 DOF against 2 rows), 2 b >= 3 k - 3, and one connected piece.
      int twice_bonds = 0;
      bool degree_ok = true;
      for (int a = 0; a < m && degree_ok; ++a) {
        if (!(mask & (1u << a))) continue;
        const int degree = popcount(adjacency[static_cast<std::size_t>(a)] & mask);
        degree_ok = degree >= 2;
        twice_bonds += degree;
      }
      const int k = popcount(mask);
      if (!degree_ok || twice_bonds < 3 * k - 3 || !connected(mask, adjacency)) continue;
      std::vector<int> discs;
      for (int a = 0; a < m; ++a)
        if (mask & (1u << a)) discs.push_back(comp[static_cast<std::size_t>(a)]);
      if (!is_rigid(centres, radii, unique_bonds, discs)) continue;
      // No larger rigid set contains it: a larger one not overlapping `taken` was visited
      // first, and one overlapping a found set lies inside it (the union would be rigid).
      fragments.push_back(discs);
      taken |= mask;
    }
  }
  std::sort(fragments.begin(), fragments.end());
  return fragments;
}

}  // namespace dem2d::clusters
