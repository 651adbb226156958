#pragma once
// Adding catalogue clusters (and single discs) to a scene: their discs, bonds and reference shape.
#include <Eigen/Dense>

#include "clusters/catalogue.hpp"
#include "scene/scene.hpp"

namespace dem2d {

// Places `type` at `centre` (its centroid) rotated by `angle`, moving as a rigid body with velocity
// (vx, vy) and spin omega. Discs across the periodic seam are wrapped (x_image records it).
void add_cluster(Scene& s, const clusters::ClusterType& type, double size_scale, const Eigen::Vector2d& centre, double angle,
                 double vx, double vy, double omega);

}  // namespace dem2d
