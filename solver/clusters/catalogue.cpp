#include "clusters/catalogue.hpp"

#include <cmath>
#include <stdexcept>

namespace dem2d::clusters {
namespace {

const double h = std::sqrt(3.0) / 2.0;
constexpr double pi = 3.141592653589793238462643383279502884;

// A disc at unit distance from the origin at the given angle (degrees), for the hub types.
Eigen::Vector2d at_degrees(double degrees) {
  const double a = degrees * pi / 180.0;
  return {std::cos(a), std::sin(a)};
}

// Centres listed in local-number order (docs/design.md section 3.1, units of d).
ClusterType make_type(std::string name, double diameter_mm, std::vector<Eigen::Vector2d> centres) {
  ClusterType t;
  t.name = std::move(name);
  t.disc_diameter_m = diameter_mm * 1e-3;
  t.centres_d = std::move(centres);
  t.bonds = touching_pairs(t.centres_d);
  return t;
}

std::vector<ClusterType> build_catalogue() {
  std::vector<ClusterType> types;
  types.push_back(make_type("C3", 0.173, {{0, 0}, {1, 0}, {0.5, h}}));
  types.push_back(make_type("C4", 0.150, {{0, 0}, {0.5, h}, {1, 0}, {1.5, h}}));
  types.push_back(make_type("C5A", 0.134, {{0.5, h}, {1.5, h}, {0, 0}, {1, 0}, {2, 0}}));
  // C5B is absent from Table 2; docs/design.md section 3.1 gives it the C5A diameter.
  types.push_back(make_type("C5B", 0.134, {{0.5, h}, {-0.5, h}, {0, 0}, {-0.5, -h}, {0.5, -h}}));
  types.push_back(
      make_type("C6A", 0.122, {{1, 2 * h}, {0.5, h}, {1.5, h}, {0, 0}, {1, 0}, {2, 0}}));
  types.push_back(make_type("C6B", 0.122, {{0.5, h}, {1.5, h}, {2.5, h}, {0, 0}, {1, 0}, {2, 0}}));
  // C6C: hub 5; 4, 2, 1, 3, 6 at 180, 120, 60, 0, -60 degrees.
  types.push_back(make_type(
      "C6C", 0.122,
      {at_degrees(60), at_degrees(120), at_degrees(0), at_degrees(180), {0, 0}, at_degrees(-60)}));
  // C7A ("C7" in Table 2): hub 5; 1, 2, 3, 7, 6, 4 at 120, 60, 0, -60, -120, 180 degrees.
  types.push_back(make_type("C7A", 0.113,
                            {at_degrees(120),
                             at_degrees(60),
                             at_degrees(0),
                             at_degrees(180),
                             {0, 0},
                             at_degrees(-120),
                             at_degrees(-60)}));
  return types;
}

}  // namespace

std::vector<std::pair<int, int>> touching_pairs(const std::vector<Eigen::Vector2d>& centres_d) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(centres_d.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (std::abs((centres_d[j] - centres_d[i]).norm() - 1.0) <= bond_distance_tolerance_d)
        pairs.emplace_back(i, j);
  return pairs;
}

const std::vector<ClusterType>& catalogue() {
  static const std::vector<ClusterType> types = build_catalogue();
  return types;
}

const ClusterType& single_disc_type() {
  static const ClusterType single = make_type("Single", 0.300, {{0, 0}});
  return single;
}

const ClusterType* find_cluster_type(const std::string& name) {
  if (name == single_disc_type().name) return &single_disc_type();
  for (const ClusterType& t : catalogue())
    if (t.name == name) return &t;
  return nullptr;
}

Eigen::Vector2d centroid_d(const ClusterType& type) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& c : type.centres_d)
    sum += c;
  return sum / static_cast<double>(type.centres_d.size());
}

std::vector<Eigen::Vector2d> place(const ClusterType& type, double size_scale,
                                   const Eigen::Vector2d& centre_m, double angle_rad) {
  if (!(size_scale > 0.0)) throw std::invalid_argument("place: size_scale must be > 0");
  const double d = type.disc_diameter_m * size_scale;
  const Eigen::Rotation2Dd rotation(angle_rad);
  const Eigen::Vector2d centroid = centroid_d(type);
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(type.centres_d.size());
  for (const Eigen::Vector2d& c : type.centres_d)
    centres.push_back(centre_m + rotation * ((c - centroid) * d));
  return centres;
}

double cluster_mass_kg(const ClusterType& type, double size_scale, double density_kg_m3,
                       double thickness_m) {
  const double r = 0.5 * type.disc_diameter_m * size_scale;
  return static_cast<double>(type.centres_d.size()) * density_kg_m3 * pi * r * r * thickness_m;
}

}  // namespace dem2d::clusters
