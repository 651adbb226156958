#include "clusters/caliper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dem2d::clusters {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull by Andrew's monotone chain, counter-clockwise, collinear points dropped. A turn
// counts as collinear when |cross| <= tolerance * scale^2.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p, double scale) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const double eps = 1e-12 * scale * scale;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= eps)
      --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= eps)
      --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

}  // namespace

double min_caliper_width(const std::vector<Eigen::Vector2d>& centres, double radius) {
  if (centres.empty()) throw std::invalid_argument("min_caliper_width: no discs");
  if (!(radius > 0.0)) throw std::invalid_argument("min_caliper_width: radius must be > 0");
  double scale = 0.0;
  for (const Eigen::Vector2d& c : centres)
    scale = std::max(scale, (c - centres[0]).norm());
  if (scale == 0.0) return 2.0 * radius;
  const std::vector<Eigen::Vector2d> hull = convex_hull(centres, scale);
  if (hull.size() < 3) return 2.0 * radius;  // collinear centres: zero extent across the line
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < hull.size(); ++e) {
    const Eigen::Vector2d& a = hull[e];
    const Eigen::Vector2d& b = hull[(e + 1) % hull.size()];
    const Eigen::Vector2d normal = Eigen::Vector2d(-(b - a).y(), (b - a).x()).normalized();
    double extent = 0.0;
    for (const Eigen::Vector2d& c : hull)
      extent = std::max(extent, std::abs((c - a).dot(normal)));
    best = std::min(best, extent);
  }
  return best + 2.0 * radius;
}

}  // namespace dem2d::clusters
