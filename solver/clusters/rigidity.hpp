#pragma once
// The rigidity rule of docs/design.md sections 2.5 and 3.4: which sub-assemblies of bonded discs stay clusters.
//
// Each disc has 3 DOF (ux, uy, theta); each bond (i, j) has 2 rows in the compatibility matrix:
//   normal:      (u_j - u_i) . n
//   tangential:  (u_j - u_i) . t - (r_i theta_i + r_j theta_j),
// n = unit vector from centre i to centre j, t = (-n_y, n_x). A set of n >= 3 discs is rigid when
// the matrix of its internal bonds has rank 3n - 3 (only the rigid-body motions remain).
#include <Eigen/Dense>
#include <utility>
#include <vector>

namespace dem2d::clusters {

// Rank threshold: a pivot of the column-pivoting Householder QR counts as non-zero when it exceeds
// this fraction of the largest pivot. The rotation columns are scaled by the mean radius so every
// entry is O(1) whatever the length unit.
inline constexpr double rigidity_rank_threshold = 1e-9;

// The exact search visits subsets of each connected bond component; components larger than this
// are refused (2^16 subsets, still well under a second).
inline constexpr int max_discs_per_rigidity_component = 16;

// Compatibility matrix of the bonds whose both ends are in `discs` (columns: ux, uy, r_mean*theta
// of each disc of `discs`, in that order).
Eigen::MatrixXd compatibility_matrix(const std::vector<Eigen::Vector2d>& centres,
                                     const std::vector<double>& radii,
                                     const std::vector<std::pair<int, int>>& bonds,
                                     const std::vector<int>& discs);

// True when `discs` (>= 3 of them) is rigid under its internal bonds; false for fewer than 3.
bool is_rigid(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& radii,
              const std::vector<std::pair<int, int>>& bonds, const std::vector<int>& discs);

// The maximal rigid sub-assemblies of the discs (all of them), each sorted ascending, listed by
// their smallest disc. Discs in none are free.
//
// They are disjoint: if rigid sets A and B share disc k, every motion allowed by A's and B's bonds
// moves A rigidly and B rigidly, and both rigid motions are fixed by disc k's (ux, uy, theta)
// (theta is the rotation, u_k fixes the translation), so they are the same motion and A u B is
// rigid. A rigid set is connected in the bond graph, so each connected component is searched on its
// own, largest subsets first; a component of more than max_discs_per_rigidity_component discs
// throws std::length_error.
std::vector<std::vector<int>> maximal_rigid_fragments(
    const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& radii,
    const std::vector<std::pair<int, int>>& bonds);

}  // namespace dem2d::clusters
