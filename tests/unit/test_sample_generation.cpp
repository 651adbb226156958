#define BOOST_TEST_MODULE sample_generation
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <stdexcept>

#include "scene/sample_generation.hpp"

using namespace dem2d;

namespace {
Scene periodic_box(double width) {
  Scene s;
  s.settings.periodic_width = width;
  s.density = 2650;
  s.settings.thickness = 1e-3;
  return s;
}
SampleSpec cmix(int count, std::uint64_t seed) {
  SampleSpec g;
  g.grains = "CMIX";
  g.count = count;
  g.x0 = 0;
  g.x1 = 0.015;
  g.y0 = 0.5e-3;
  g.y1 = 0.040;
  g.seed = seed;
  g.size_scale = 2.0;
  return g;
}
}  // namespace

BOOST_AUTO_TEST_CASE(cmix_has_the_papers_composition) {
  Scene s = periodic_box(0.015);
  generate_sample(s, cmix(500, 1));
  std::map<std::string, int> n;
  for (const auto& c : s.clusters) ++n[c.shape.type_name];
  BOOST_TEST(s.clusters.size() == 500u);
  BOOST_TEST(n["C3"] == 50);
  for (const char* t : {"C4", "C5A", "C6A", "C6B", "C6C", "C7A"}) BOOST_TEST(n[t] == 75, t);
}

BOOST_AUTO_TEST_CASE(no_overlap_and_inside_the_region_across_the_seam) {
  Scene s = periodic_box(0.015);
  const SampleSpec g = cmix(500, 3);
  generate_sample(s, g);
  const double W = s.settings.periodic_width;
  bool seam_crossed = false;
  for (std::size_t i = 0; i < s.discs.size(); ++i) {
    const DiscSpec& a = s.discs[i];
    BOOST_TEST(a.x >= 0.0);
    BOOST_TEST(a.x < W);
    BOOST_TEST(a.y - a.radius >= g.y0);
    BOOST_TEST(a.y + a.radius <= g.y1);
    seam_crossed = seam_crossed || a.x_image != 0;
    for (std::size_t j = i + 1; j < s.discs.size(); ++j) {
      const DiscSpec& b = s.discs[j];
      double dx = b.x - a.x;
      dx -= W * std::round(dx / W);
      const double gap = std::hypot(dx, b.y - a.y) - a.radius - b.radius;
      if (a.cluster >= 0 && a.cluster == b.cluster) BOOST_TEST(gap > -1e-12 * a.radius);  // bonded neighbours touch
      else BOOST_TEST(gap >= 0.0);
    }
  }
  BOOST_TEST(seam_crossed);  // with 500 clusters some straddle the periodic seam
}

BOOST_AUTO_TEST_CASE(same_seed_same_sample_other_seed_other_sample) {
  Scene a = periodic_box(0.015), b = periodic_box(0.015), c = periodic_box(0.015);
  generate_sample(a, cmix(100, 11));
  generate_sample(b, cmix(100, 11));
  generate_sample(c, cmix(100, 12));
  BOOST_REQUIRE(a.discs.size() == b.discs.size());
  bool same = true, differs = false;
  for (std::size_t i = 0; i < a.discs.size(); ++i) same = same && a.discs[i].x == b.discs[i].x && a.discs[i].y == b.discs[i].y;
  for (std::size_t i = 0; i < std::min(a.discs.size(), c.discs.size()); ++i) differs = differs || a.discs[i].x != c.discs[i].x;
  BOOST_TEST(same);
  BOOST_TEST(differs);
}

BOOST_AUTO_TEST_CASE(single_discs_and_an_impossible_request) {
  Scene s = periodic_box(0.003);
  SampleSpec g;
  g.grains = "Single";
  g.count = 20;
  g.x0 = 0;
  g.x1 = 0.003;
  g.y0 = 0;
  g.y1 = 0.003;
  generate_sample(s, g);
  BOOST_TEST(s.discs.size() == 20u);
  BOOST_TEST(s.clusters.empty());
  BOOST_TEST(s.discs[0].radius == 0.15e-3);
  Scene t = periodic_box(0.003);
  g.count = 1000;  // 1000 discs of 0.3 mm cannot fit in 3 mm x 3 mm
  g.max_attempts = 200;
  BOOST_CHECK_THROW(generate_sample(t, g), std::runtime_error);
}
