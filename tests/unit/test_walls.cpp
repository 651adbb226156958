#define BOOST_TEST_MODULE walls
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "boundaries/wall.hpp"
#include "sim/simulation.hpp"

using namespace dem2d;
namespace tt = boost::test_tools;

namespace {

constexpr double kP = 1e-3;           // tooth period, m
constexpr int kTeeth = 8;
constexpr double kW = kTeeth * kP;    // periodic width, m
constexpr double kR = 1e-4;           // disc radius, m
const double kS2 = std::sqrt(2.0);

Wall flat_wall(double ox, double oy, double nx, double ny) {
  Wall w;
  w.shape = WallShape::flat;
  const double l = std::hypot(nx, ny);
  w.ox = ox;
  w.oy = oy;
  w.nx = nx / l;
  w.ny = ny / l;
  return w;
}

// 45 degree faces: H = P/2.
Wall saw(double oy = 0.0, bool up = true, double ox = 0.0) {
  Wall w;
  w.shape = WallShape::sawtooth;
  w.ox = ox;
  w.oy = oy;
  w.nx = 0;
  w.ny = up ? 1.0 : -1.0;
  w.period = kP;
  w.height = 0.5 * kP * std::tan(M_PI / 4);
  w.teeth = kTeeth;
  return w;
}

std::vector<WallTouch> touches(const Wall& w, double W, double cx, double cy, double reach) {
  WallTouch t[8];
  const int n = wall_touches(w, W, cx, cy, reach, t, 8);
  return std::vector<WallTouch>(t, t + n);
}

std::vector<int> features(const std::vector<WallTouch>& t) {
  std::vector<int> f;
  for (const auto& x : t) f.push_back(x.feature);
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(flat)

BOOST_AUTO_TEST_CASE(distance_and_closest_point) {
  const Wall w = flat_wall(1.0, 2.0, 0.6, 0.8);
  const double cx = 1.3, cy = 2.9;
  const double d = (cx - 1.0) * 0.6 + (cy - 2.0) * 0.8;  // 0.9
  const auto t = touches(w, 0.0, cx, cy, 1.0);
  BOOST_REQUIRE_EQUAL(t.size(), 1u);
  BOOST_TEST(t[0].feature == 0);
  BOOST_TEST(t[0].dist == d, tt::tolerance(1e-12));
  BOOST_TEST(t[0].px == cx - d * 0.6, tt::tolerance(1e-12));
  BOOST_TEST(t[0].py == cy - d * 0.8, tt::tolerance(1e-12));
  // the closest point is on the line
  BOOST_TEST(std::fabs((t[0].px - 1.0) * 0.6 + (t[0].py - 2.0) * 0.8) < 1e-12);
  // out of reach
  BOOST_TEST(touches(w, 0.0, cx, cy, 0.9 - 1e-9).empty());
  BOOST_TEST(touches(w, 0.0, cx, cy, 0.9 + 1e-9).size() == 1u);
  BOOST_TEST(wall_envelope_distance(w, cx, cy) == d, tt::tolerance(1e-12));
  BOOST_TEST(wall_envelope_distance(w, 1.0 - 0.6, 2.0 - 0.8) == -1.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(horizontal_floor_and_ceiling) {
  const Wall floor = flat_wall(0, 0, 0, 1), ceiling = flat_wall(0, 1e-2, 0, -1);
  const auto a = touches(floor, 0.0, 3e-3, 0.9e-4, kR);
  BOOST_REQUIRE_EQUAL(a.size(), 1u);
  BOOST_TEST(a[0].dist == 0.9e-4, tt::tolerance(1e-12));
  BOOST_TEST(a[0].px == 3e-3, tt::tolerance(1e-12));
  BOOST_TEST(a[0].py == 0.0);
  const auto b = touches(ceiling, 0.0, 3e-3, 1e-2 - 0.5e-4, kR);
  BOOST_REQUIRE_EQUAL(b.size(), 1u);
  BOOST_TEST(b[0].dist == 0.5e-4, tt::tolerance(1e-9));
  BOOST_TEST(b[0].py == 1e-2, tt::tolerance(1e-12));
  BOOST_TEST(touches(ceiling, 0.0, 3e-3, 5e-3, kR).empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sawtooth)

BOOST_AUTO_TEST_CASE(disc_on_a_rising_face) {
  const Wall w = saw();
  const double dist = kR - 1e-6;
  for (int k : {0, 2, 7}) {
    // midpoint of the rising face of tooth k; outward normal (-1, 1)/sqrt 2
    const double mx = k * kP + 0.25 * kP, my = 0.25 * kP;
    const double cx = mx - dist / kS2, cy = my + dist / kS2;
    const auto t = touches(w, kW, cx, cy, kR);
    BOOST_REQUIRE_EQUAL(t.size(), 1u);
    BOOST_TEST(t[0].feature == 2 * (2 * k + 0));
    BOOST_TEST(t[0].feature % 2 == 0);
    BOOST_TEST(t[0].dist == dist, tt::tolerance(1e-9));
    BOOST_TEST(t[0].px == mx, tt::tolerance(1e-9));
    BOOST_TEST(t[0].py == my, tt::tolerance(1e-9));
    const double nx = (cx - t[0].px) / t[0].dist, ny = (cy - t[0].py) / t[0].dist;
    BOOST_TEST(nx == -1 / kS2, tt::tolerance(1e-9));
    BOOST_TEST(ny == 1 / kS2, tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(disc_on_a_falling_face) {
  const Wall w = saw();
  const double dist = 0.8 * kR;
  const int k = 4;
  const double mx = k * kP + 0.75 * kP, my = 0.25 * kP;  // normal (1, 1)/sqrt 2
  const double cx = mx + dist / kS2, cy = my + dist / kS2;
  const auto t = touches(w, kW, cx, cy, kR);
  BOOST_REQUIRE_EQUAL(t.size(), 1u);
  BOOST_TEST(t[0].feature == 2 * (2 * k + 1));
  BOOST_TEST(t[0].dist == dist, tt::tolerance(1e-9));
  BOOST_TEST((cx - t[0].px) / t[0].dist == 1 / kS2, tt::tolerance(1e-9));
  BOOST_TEST((cy - t[0].py) / t[0].dist == 1 / kS2, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(disc_in_a_valley_touches_both_faces) {
  const Wall w = saw();
  const double dist = kR - 2e-6;
  for (int v : {1, 3, 6}) {  // valley at x = v P
    const double cx = v * kP, cy = dist * kS2;
    const auto t = touches(w, kW, cx, cy, kR);
    BOOST_REQUIRE_EQUAL(t.size(), 2u);
    // falling face of tooth v-1 and rising face of tooth v
    BOOST_TEST((features(t) == std::vector<int>{2 * (2 * (v - 1) + 1), 2 * (2 * v)}));
    const WallTouch& l = t[0].px < t[1].px ? t[0] : t[1];
    const WallTouch& r = t[0].px < t[1].px ? t[1] : t[0];
    BOOST_TEST(l.dist == dist, tt::tolerance(1e-9));
    BOOST_TEST(r.dist == dist, tt::tolerance(1e-9));
    BOOST_TEST(l.py == r.py, tt::tolerance(1e-9));
    BOOST_TEST(cx - l.px == r.px - cx, tt::tolerance(1e-9));  // mirror symmetric
    BOOST_TEST(r.px - cx == dist / kS2, tt::tolerance(1e-9));
    BOOST_TEST(l.py == dist / kS2, tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(disc_above_a_tip_touches_only_the_tip) {
  const Wall w = saw();
  const double H = w.height;
  for (int k : {0, 3, 7}) {
    const double tx = k * kP + 0.5 * kP;
    for (double dist : {0.5 * kR, kR - 1e-7}) {
      for (double ang_deg : {90.0, 60.0, 120.0, 45.5, 134.5}) {  // inside the tip's normal cone [45, 135]
        const double a = ang_deg * M_PI / 180;
        const double cx = tx + dist * std::cos(a), cy = H + dist * std::sin(a);
        const auto t = touches(w, kW, cx, cy, kR);
        BOOST_TEST_CONTEXT("tooth " << k << " angle " << ang_deg) {
          BOOST_REQUIRE_EQUAL(t.size(), 1u);
          BOOST_TEST(t[0].feature == 2 * k + 1);
          BOOST_TEST(t[0].feature % 2 == 1);
          BOOST_TEST(t[0].px == tx, tt::tolerance(1e-12));
          BOOST_TEST(t[0].py == H, tt::tolerance(1e-12));
          BOOST_TEST(t[0].dist == dist, tt::tolerance(1e-9));
        }
      }
    }
  }
  // out of reach above the tip
  BOOST_TEST(touches(w, kW, 2.5 * kP, H + kR + 1e-9, kR).empty());
}

BOOST_AUTO_TEST_CASE(features_are_periodic) {
  const Wall w = saw();
  const double dist = 0.7 * kR;
  // positions near x = 0 and near x = W and their images one width away
  const std::vector<std::pair<double, double>> centres = {
      {0.1 * kP - dist / kS2, 0.1 * kP + dist / kS2},        // rising face of tooth 0
      {0.0, dist * kS2},                                      // valley at the seam
      {kW - 0.2 * kP + dist / kS2, 0.2 * kP + dist / kS2},    // falling face of the last tooth
      {kW - 0.5 * kP, w.height + dist},                       // tip of the last tooth
      {0.3 * kP, 0.3 * kP + dist * kS2},                      // above a rising face
  };
  for (const auto& c : centres) {
    const auto a = touches(w, kW, c.first, c.second, kR);
    BOOST_REQUIRE(!a.empty());
    for (double shift : {-kW, kW, 2 * kW}) {
      const auto b = touches(w, kW, c.first + shift, c.second, kR);
      BOOST_REQUIRE_EQUAL(a.size(), b.size());
      BOOST_TEST(features(a) == features(b));
      for (const auto& ta : a)
        for (const auto& tb : b)
          if (ta.feature == tb.feature) {
            BOOST_TEST(ta.dist == tb.dist, tt::tolerance(1e-9));
            BOOST_TEST(ta.py == tb.py, tt::tolerance(1e-9));
            // the closest point follows the disc's image
            BOOST_TEST(tb.px - ta.px == shift, tt::tolerance(1e-9));
          }
    }
    for (const auto& t : a) {
      BOOST_TEST(t.feature >= 0);
      BOOST_TEST(t.feature < 4 * kTeeth);
    }
  }
}

BOOST_AUTO_TEST_CASE(disc_straddling_the_seam) {
  const Wall w = saw();
  const double dist = 0.9 * kR;
  // valley at x = 0 = W: faces of the last tooth (falling) and of tooth 0 (rising)
  const std::vector<int> expected = {0, 2 * (2 * (kTeeth - 1) + 1)};
  for (double cx : {0.0, 1e-12, std::nextafter(kW, 0.0), kW - 1e-12, 0.05 * kR, kW - 0.05 * kR}) {
    const double u = cx > 0.5 * kW ? cx - kW : cx;  // offset from the seam valley
    const double cy = dist * kS2;
    const auto t = touches(w, kW, cx, cy, kR);
    BOOST_TEST_CONTEXT("cx " << cx) {
      BOOST_REQUIRE_EQUAL(t.size(), 2u);
      BOOST_TEST(features(t) == expected);
      for (const auto& x : t) {
        BOOST_TEST(std::fabs(x.px - cx) < kR);  // the closest point is next to the disc, not one width away
        BOOST_TEST(x.dist == std::hypot(cx - x.px, cy - x.py), tt::tolerance(1e-9));
        BOOST_TEST(x.dist < kR);
      }
      // the face on the side the disc leans to is the closer one
      if (u != 0.0) {
        const WallTouch& near = t[0].dist < t[1].dist ? t[0] : t[1];
        BOOST_TEST(((u > 0) == (near.feature == 0)));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(valley_origin_and_height_offsets) {
  // A wall with its valley at x = 0.3 P and base at y = 1 mm: geometry translates.
  const Wall w = saw(1e-3, true, 0.3 * kP);
  const double dist = 0.6 * kR;
  const double cx = 0.3 * kP + 2 * kP, cy = 1e-3 + dist * kS2;
  const auto t = touches(w, kW, cx, cy, kR);
  BOOST_REQUIRE_EQUAL(t.size(), 2u);
  BOOST_TEST((features(t) == std::vector<int>{2 * 3, 2 * 4}));
  for (const auto& x : t) BOOST_TEST(x.dist == dist, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(teeth_facing_down) {
  const Wall w = saw(5e-3, false);  // valleys at y = 5 mm, tips at 5 mm - H
  const double dist = 0.8 * kR;
  // valley (upside down) at x = 2P
  const auto a = touches(w, kW, 2 * kP, 5e-3 - dist * kS2, kR);
  BOOST_REQUIRE_EQUAL(a.size(), 2u);
  for (const auto& x : a) {
    BOOST_TEST(x.dist == dist, tt::tolerance(1e-9));
    BOOST_TEST(x.py > 5e-3 - dist * kS2);  // above the centre
  }
  // below a tip
  const auto b = touches(w, kW, 2.5 * kP, 5e-3 - w.height - dist, kR);
  BOOST_REQUIRE_EQUAL(b.size(), 1u);
  BOOST_TEST(b[0].feature == 2 * 2 + 1);
  BOOST_TEST(b[0].py == 5e-3 - w.height, tt::tolerance(1e-12));
  BOOST_TEST(wall_envelope_distance(w, 1e-3, 5e-3 - w.height - dist) == dist, tt::tolerance(1e-9));
  BOOST_TEST(touches(w, kW, 2.5 * kP, 5e-3 - w.height - kR - 1e-9, kR).empty());
}

BOOST_AUTO_TEST_CASE(envelope_distance) {
  const Wall w = saw(2e-3);
  // above the tips by d, wherever x is
  for (double x : {0.0, 0.25 * kP, 0.5 * kP, 3.7 * kP})
    BOOST_TEST(wall_envelope_distance(w, x, 2e-3 + w.height + 3e-5) == 3e-5, tt::tolerance(1e-9));
  BOOST_TEST(wall_envelope_distance(w, 0.0, 2e-3) == -w.height, tt::tolerance(1e-12));
  // a disc touching any feature lies within its radius of the envelope
  for (double x = 0; x < kW; x += 0.0137 * kP)
    for (double y = 2e-3; y < 2e-3 + w.height + 2 * kR; y += 0.05 * kR)
      if (!touches(w, kW, x, y, kR).empty()) BOOST_TEST(wall_envelope_distance(w, x, y) < kR);
}

BOOST_AUTO_TEST_CASE(max_out_is_respected) {
  const Wall w = saw();
  WallTouch t[1];
  BOOST_TEST(wall_touches(w, kW, 3 * kP, 0.9 * kR * kS2, kR, t, 1) == 1);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(simulation)

// A disc dropped into a sawtooth valley under gravity settles with two symmetric face forces whose
// sum carries its weight.
BOOST_AUTO_TEST_CASE(disc_settles_in_a_valley) {
  for (double mu : {0.0, 0.5}) {
    BOOST_TEST_CONTEXT("mu " << mu) {
      Simulation sim;
      const double g = 9.81, rho = 2650, thick = 1e-3;
      sim.settings.periodic_width = kW;
      sim.settings.gy = -g;
      linear_law(sim.settings.disc_law).kn = 1e3;
      linear_law(sim.settings.disc_law).kt = 1e3;
      linear_law(sim.settings.disc_law).mu = mu;
      sim.settings.skin = 0.5 * kR;
      Wall w = saw();
      w.name = "saw";
      linear_law(w.law).kn = 1e3;
      linear_law(w.law).kt = 8e2;
      linear_law(w.law).mu = mu;
      linear_law(w.law).zeta_n = 0.5;
      linear_law(w.law).zeta_t = 0.5;
      sim.walls.push_back(w);
      const int valley = 5;
      sim.discs.add(valley * kP, kR * kS2 + 2e-6, kR, rho, thick);
      const double m = sim.discs.mass[0];
      const double omega = std::sqrt(linear_law(w.law).kn / m);
      sim.settings.dt = 0.05 * 2 / omega;
      sim.initialise();
      const long steps = static_cast<long>(2000 * 2 * M_PI / omega / sim.settings.dt);  // many periods
      BOOST_REQUIRE(sim.advance(steps));
      sim.observe();
      BOOST_TEST(std::fabs(sim.vy_now(0)) < 1e-9);
      BOOST_TEST(std::fabs(sim.vx_now(0)) < 1e-9);
      // resting: the contact force on the disc balances its weight
      BOOST_TEST(sim.fy(0) == m * g, tt::tolerance(1e-6));
      BOOST_TEST(std::fabs(sim.fx(0)) < 1e-6 * m * g);
      BOOST_TEST(sim.walls[0].fy == -m * g, tt::tolerance(1e-6));
      BOOST_TEST(sim.contact_count() == 2u);
      // the two faces: equal overlaps (symmetric), normal forces kn delta summing to m g
      const auto t = touches(sim.walls[0], kW, sim.discs.x[0], sim.discs.y[0], kR);
      BOOST_REQUIRE_EQUAL(t.size(), 2u);
      BOOST_TEST((features(t) == std::vector<int>{2 * (2 * (valley - 1) + 1), 2 * (2 * valley)}));
      const double f0 = linear_law(w.law).kn * (kR - t[0].dist), f1 = linear_law(w.law).kn * (kR - t[1].dist);
      BOOST_TEST(f0 > 0.0);
      BOOST_TEST(f0 == f1, tt::tolerance(1e-6));
      double sx = 0, sy = 0;
      for (const auto& x : t) {
        const double fn = linear_law(w.law).kn * (kR - x.dist);
        sx += fn * (sim.discs.x[0] - x.px) / x.dist;
        sy += fn * (sim.discs.y[0] - x.py) / x.dist;
      }
      if (mu == 0.0) {
        // frictionless: the normal forces alone carry the weight, m g / sqrt 2 along each face normal
        BOOST_TEST(sy == m * g, tt::tolerance(1e-6));
        BOOST_TEST(f0 == m * g / kS2, tt::tolerance(1e-6));
      } else {
        // with friction the tangential springs (loaded while the disc sank) carry part of it
        BOOST_TEST(sy > 0.0);
        BOOST_TEST(sy <= m * g * (1 + 1e-6));
      }
      BOOST_TEST(std::fabs(sx) < 1e-6 * m * g);
      BOOST_TEST(std::fabs(sim.torque(0)) < 1e-6 * m * g * kR);
      BOOST_TEST(sim.discs.x[0] == valley * kP, tt::tolerance(1e-9));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
