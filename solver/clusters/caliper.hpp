#pragma once
// Minimum caliper width of a grain made of equal discs: the "minimum diameter" D_i of Eq. 5 of
// Jensen et al. (2001).
#include <Eigen/Dense>
#include <vector>

namespace dem2d::clusters {

// Minimum over all directions u of the width of the union of discs of radius r:
//   w(u) = max_i c_i.u - min_i c_i.u + 2 r.
// The minimum is attained perpendicular to an edge of the convex hull of the centres; one disc, two
// discs and collinear centres give 2 r. Units follow the inputs.
double min_caliper_width(const std::vector<Eigen::Vector2d>& centres, double radius);

}  // namespace dem2d::clusters
