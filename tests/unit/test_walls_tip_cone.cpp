#define BOOST_TEST_MODULE walls_tip_cone
// Regression (found by the unit tests of the walls): a sawtooth tip must not be reported beside the
// face that is closer, which counted one contact twice and doubled the wall force near a tooth.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include "boundaries/wall.hpp"
using namespace dem2d;

// A convex tip is the closest feature only inside its normal cone (between the two face normals,
// 45..135 degrees for 45-degree faces). Outside it the closest point of the tooth is on a face
// interior, and that face alone must carry the contact: reporting the tip as well counts one contact
// twice (and makes the wall force jump at the cone's edge).
BOOST_AUTO_TEST_CASE(tip_is_not_reported_next_to_a_closer_face) {
  const double P = 1e-3, R = 1e-4, W = 8 * P;
  Wall w;
  w.shape = WallShape::sawtooth;
  w.ny = 1; w.nx = 0; w.period = P; w.height = 0.5 * P; w.teeth = 8;
  const double tx = 2.5 * P, ty = w.height;
  for (double ang : {30.0, 40.0, 44.0, 136.0, 150.0}) {
    const double a = ang * M_PI / 180, d = 0.9 * R;
    const double cx = tx + d * std::cos(a), cy = ty + d * std::sin(a);
    WallTouch t[8];
    const int n = wall_touches(w, W, cx, cy, R, t, 8);
    BOOST_TEST_CONTEXT("angle " << ang) {
      BOOST_TEST(n == 1);
      for (int q = 0; q < n; ++q) BOOST_TEST(t[q].feature % 2 == 0);  // a face, not the tip
    }
  }
}

// The summed overlap (the normal force / kn) must be continuous as the centre crosses the edge of
// the tip's normal cone at 45 degrees.
BOOST_AUTO_TEST_CASE(wall_force_continuous_at_the_tip_cone_edge) {
  const double P = 1e-3, R = 1e-4, W = 8 * P;
  Wall w;
  w.shape = WallShape::sawtooth;
  w.ny = 1; w.nx = 0; w.period = P; w.height = 0.5 * P; w.teeth = 8;
  auto overlap_sum = [&](double ang) {
    const double a = ang * M_PI / 180, d = 0.9 * R;
    WallTouch t[8];
    const int n = wall_touches(w, W, 2.5 * P + d * std::cos(a), w.height + d * std::sin(a), R, t, 8);
    double s = 0;
    for (int q = 0; q < n; ++q) s += R - t[q].dist;
    return s;
  };
  const double above = overlap_sum(45.001), below = overlap_sum(44.999);
  BOOST_TEST(below == above, boost::test_tools::tolerance(1e-3));
}
