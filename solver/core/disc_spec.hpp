#pragma once
// One disc as a scene or a disc-state file gives it (SI units: m, rad, m/s, rad/s, J): the row of
// docs/scene_reference.md's [[disc]] and of the disc-state CSV (io/disc_state_csv.hpp).

namespace dem2d {

struct DiscSpec {
  double x = 0, y = 0, theta = 0, vx = 0, vy = 0, omega = 0, radius = 0;
  double sliding_work = 0;
  int cluster = -1;
  int x_image = 0;
};

}  // namespace dem2d
