#pragma once
// The cluster catalogue: disc diameters of Table 2 of Jensen et al. (2001) and the geometry and
// local numbering of docs/design.md section 3.1 (the paper's Figure 2 is not in the text).
#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

namespace dem2d::clusters {

// One cluster shape. Discs are equal; centres are in units of the disc diameter d.
struct ClusterType {
  std::string name;
  double disc_diameter_m = 0.0;            // Table 2 (C5B: the C5A diameter, docs/design.md section 3.1)
  std::vector<Eigen::Vector2d> centres_d;  // index = local number - 1
  std::vector<std::pair<int, int>> bonds;  // touching pairs (i < j), 0-based local indices
};

// Two discs of a catalogue type are bonded when their centres are one diameter apart within this
// tolerance (in units of d).
inline constexpr double bond_distance_tolerance_d = 1e-9;

// The eight cluster types in the order C3, C4, C5A, C5B, C6A, C6B, C6C, C7A.
const std::vector<ClusterType>& catalogue();

// The unclustered grain: one 0.300 mm disc (Table 2, "Single").
const ClusterType& single_disc_type();

// The catalogue type (or "Single") with this name; nullptr when unknown.
const ClusterType* find_cluster_type(const std::string& name);

// Pairs (i < j) of centres whose distance is 1 within bond_distance_tolerance_d (units of d).
std::vector<std::pair<int, int>> touching_pairs(const std::vector<Eigen::Vector2d>& centres_d);

// Centroid of the type's disc centres, in units of d.
Eigen::Vector2d centroid_d(const ClusterType& type);

// Disc centres in metres of the type scaled by size_scale (disc diameter = disc_diameter_m *
// size_scale), with the centroid of the centres at centre_m, rotated counter-clockwise by
// angle_rad.
std::vector<Eigen::Vector2d> place(const ClusterType& type, double size_scale,
                                   const Eigen::Vector2d& centre_m, double angle_rad);

// Mass of the whole cluster: n rho pi (d/2)^2 t (docs/design.md section 3.2).
double cluster_mass_kg(const ClusterType& type, double size_scale, double density_kg_m3,
                       double thickness_m);

}  // namespace dem2d::clusters
