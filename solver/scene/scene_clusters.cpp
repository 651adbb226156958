#include "scene/scene_clusters.hpp"

#include <cmath>

namespace dem2d {

void add_cluster(Scene& s, const clusters::ClusterType& type, double size_scale, const Eigen::Vector2d& centre, double angle,
                 double vx, double vy, double om) {
  const auto centres = clusters::place(type, size_scale, centre, angle);
  const double r = 0.5 * type.disc_diameter_m * size_scale;
  Scene::Cluster c;
  c.shape = clusters::intact_shape(type);
  const int index = static_cast<int>(s.clusters.size());
  const int first = static_cast<int>(s.discs.size());
  for (std::size_t k = 0; k < centres.size(); ++k) {
    DiscSpec d;
    d.radius = r;
    d.x = centres[k].x();
    d.y = centres[k].y();
    if (s.settings.periodic_width > 0) {  // a cluster may straddle the seam
      const double image = std::floor(d.x / s.settings.periodic_width);
      d.x -= image * s.settings.periodic_width;
      d.x_image = static_cast<int>(image);
    }
    // rigid-body velocity: v + omega x (p - c)
    d.vx = vx - om * (centres[k].y() - centre.y());
    d.vy = vy + om * (centres[k].x() - centre.x());
    d.omega = om;
    d.theta = angle;
    d.cluster = index;
    c.discs.push_back(first + static_cast<int>(k));
    c.shape.centres[k] = centres[k];
    c.shape.radii[k] = r;
    s.discs.push_back(d);
  }
  for (const auto& b : type.bonds) s.bonds.push_back({first + b.first, first + b.second});
  s.clusters.push_back(c);
}

}  // namespace dem2d
