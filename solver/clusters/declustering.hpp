#pragma once
// What remains of a cluster when some of its discs break off (paper Section II, Table 1; docs/design.md
// sections 2.5 and 3).
//
// Two modes:
//  - table (paper-faithful): Table 1, read from reference_data/table1_declustering.csv, says how
//    many fragments of each type remain and how many discs go free. Which discs form the fragments
//    is found geometrically (the maximal rigid sub-assemblies of the remaining discs, the rule that
//    reproduces all 42 rows; the text's "two contacts per disc" rule leaves a ring for C7A disc 5,
//    which Table 1 frees), each is mapped onto its named type by contact-graph isomorphism, and the
//    counts are checked against the table row. Anything the table does not list throws.
//  - rigidity: the fragments are the maximal rigid sub-assemblies of what remains; shapes the table
//    never lists are handled and named "untabulated".
#include "clusters/catalogue.hpp"
#include "clusters/reference_tables.hpp"

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dem2d::clusters {

enum class DeclusterMode { table, rigidity };

std::string to_string(DeclusterMode mode);
// "table" or "rigidity"; anything else throws std::invalid_argument.
DeclusterMode parse_decluster_mode(const std::string& text);

// Name of a fragment (or cluster) whose bond graph is no catalogue type.
inline const char* const untabulated_type_name = "untabulated";

// A cluster in its current state: its type name (catalogue name or "untabulated"), its discs in
// local-number order (index = local number - 1), their reference centres and radii in any one
// length unit (catalogue units of d or placed metres), and the bonds that remain (0-based pairs).
struct ClusterShape {
  std::string type_name;
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> radii;
  std::vector<std::pair<int, int>> bonds;
};

// A fragment that stays a cluster. `discs` are indices into the input shape's discs, ordered by
// the fragment type's local numbering when tabulated (ascending when "untabulated").
struct Fragment {
  std::string type_name;
  std::vector<int> discs;
};

// Fragments listed by their smallest disc; free discs ascending. Every input disc is in exactly one
// fragment or free.
struct DeclusterResult {
  std::vector<Fragment> fragments;
  std::vector<int> free_discs;
};

// The intact catalogue type as a shape: centres in units of d, radii 0.5, all bonds.
ClusterShape intact_shape(const ClusterType& type);

// The fragment as a shape of its own (discs renumbered 0..k-1 in the fragment's order, bonds among
// them), ready for the next breakage.
ClusterShape fragment_shape(const ClusterShape& parent, const Fragment& fragment);

// The numbering that maps `type` onto the sub-assembly `discs` of a bond graph: result[k] is the
// disc playing local number k+1. Brute force over permutations (types have <= 7 discs); of several
// automorphic numberings the lexicographically smallest is returned. nullopt when not isomorphic.
std::optional<std::vector<int>> match_numbering(const ClusterType& type,
                                                const std::vector<int>& discs,
                                                const std::vector<std::pair<int, int>>& bonds);

// Rigidity mode. All discs of `broken` (0-based) are removed at once, then the maximal rigid
// sub-assemblies of the rest are the fragments (order-independent by construction).
DeclusterResult decluster_by_rigidity(const ClusterShape& shape, const std::vector<int>& broken);

// Table mode. The shape must be a type that Table 1 covers, numbered as the catalogue. Several
// broken discs are applied one at a time in increasing local disc number of `shape`; a disc already
// freed by an earlier one is skipped. (The result does not depend on that order: each single break
// keeps the maximal rigid sets, and the maximal rigid sets of a maximal rigid set minus a disc are
// those of the whole minus both; test_clusters_table1 checks every order.) Throws
// std::runtime_error when the table lacks the row or a fragment shape, or the counts disagree.
DeclusterResult decluster_by_table(const ClusterShape& shape, const std::vector<int>& broken,
                                   const DeclusteringTable& table);

DeclusterResult decluster(const ClusterShape& shape, const std::vector<int>& broken,
                          DeclusterMode mode, const DeclusteringTable& table);

}  // namespace dem2d::clusters
