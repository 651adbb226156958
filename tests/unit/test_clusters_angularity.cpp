#define BOOST_TEST_MODULE clusters_angularity
#include <boost/test/unit_test.hpp>

#include "csv_refusal.hpp"
#include "clusters/angularity.hpp"
#include "clusters/catalogue.hpp"
#include "clusters/convex_hull.hpp"
#include "clusters/inscribed_circle.hpp"
#include "clusters/reference_tables.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

using namespace dem2d::clusters;
using V = Eigen::Vector2d;

namespace {

const double s3 = std::sqrt(3.0);

std::vector<V> regular_polygon(int n, double circumradius) {
  std::vector<V> v;
  for (int k = 0; k < n; ++k)
    v.emplace_back(circumradius * std::cos(2 * M_PI * k / n), circumradius * std::sin(2 * M_PI * k / n));
  return v;
}

// Largest distance to the outline over a grid of points (independent of the candidate search):
// for a convex polygon, the smallest distance to the edge segments of a point inside.
double grid_inscribed_radius(const std::vector<V>& poly, int cells) {
  V lo = poly[0], hi = poly[0];
  for (const V& p : poly) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double best = 0;
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j) {
      const V p = lo + (hi - lo).cwiseProduct(V(double(i) / cells, double(j) / cells));
      double d = 1e300;
      bool inside = true;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const V a = poly[k], b = poly[(k + 1) % poly.size()];
        inside = inside && ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) >= 0;
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        d = std::min(d, (p - (a + t * (b - a))).norm());
      }
      if (inside) best = std::max(best, d);
    }
  return best;
}

}  // namespace

BOOST_AUTO_TEST_CASE(single_disc_and_straight_chain_have_no_corner) {
  for (auto conv : {CornerConvention::rounded_hull, CornerConvention::tangent_polygon}) {
    const ClusterAngularity one = lees_angularity(single_disc_type(), conv);
    BOOST_TEST(one.value == 0.0);
    BOOST_TEST(one.corners.empty());
    BOOST_TEST(one.circle.radius == 0.5);
    const ClusterAngularity chain = lees_angularity({V(0, 0), V(1, 0), V(2, 0)}, 0.5, conv);
    BOOST_TEST(chain.value == 0.0);
    BOOST_TEST((chain.circle.centre - V(1, 0)).norm() < 1e-15);
  }
}

// Closed forms of Lees' sum for regular polygons: alpha = 180 (n - 2) / n, x = R, r = R cos(pi / n).
BOOST_AUTO_TEST_CASE(regular_polygons_closed_form) {
  BOOST_TEST(lees_angularity_of_polygon({V(0, 0), V(1, 0), V(1, 1), V(0, 1)}) == 360 * std::sqrt(2.0),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(lees_angularity_of_polygon({V(0, 0), V(1, 0), V(0.5, s3 / 2)}) == 720.0, boost::test_tools::tolerance(1e-12));
  for (int n = 3; n <= 12; ++n) {
    const double expected = n * (360.0 / n) / std::cos(M_PI / n);
    BOOST_TEST(lees_angularity_of_polygon(regular_polygon(n, 2.5)) == expected, boost::test_tools::tolerance(1e-12));
  }
}

// A 2 x 1 rectangle: the optimal centres form the segment y = 1/2, 1/2 <= x <= 3/2; we take its
// midpoint, so x = sqrt(5) / 2 at every corner and A = 4 * 90 * (sqrt(5) / 2) / (1 / 2).
BOOST_AUTO_TEST_CASE(tied_inscribed_circle_takes_the_midpoint) {
  const std::vector<V> rect = {V(0, 0), V(2, 0), V(2, 1), V(0, 1)};
  const InscribedCircle c = max_inscribed_circle(rect);
  BOOST_TEST(c.radius == 0.5, boost::test_tools::tolerance(1e-14));
  BOOST_TEST((c.centre - V(1, 0.5)).norm() < 1e-14);
  BOOST_TEST(lees_angularity_of_polygon(rect) == 360 * std::sqrt(5.0), boost::test_tools::tolerance(1e-12));
}

// The candidate search against a 400 x 400 grid: never below the grid's best, and above it by
// at most the grid's spacing (the distance function is 1-Lipschitz).
BOOST_AUTO_TEST_CASE(inscribed_circle_matches_a_grid_search) {
  std::vector<std::vector<V>> polygons = {regular_polygon(5, 1.0), {V(0, 0), V(3, 0), V(2.2, 0.7), V(0.4, 1.1)}};
  for (const ClusterType& t : catalogue())
    polygons.push_back(convex_hull(t.centres_d, 1.0));
  for (const auto& poly : polygons) {
    const double r = max_inscribed_circle(poly).radius;
    V lo = poly[0], hi = poly[0];
    for (const V& p : poly) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double spacing = (hi - lo).norm() / 400;
    const double grid = grid_inscribed_radius(poly, 400);
    BOOST_TEST(r >= grid - 1e-12);
    BOOST_TEST(r <= grid + spacing);
  }
}

// C3 and C4 by hand. C3: centre triangle of side 1, r = 1/(2 sqrt 3) + 1/2, three 60-degree corners
// with x = 1/sqrt 3 + 1/2; its tangent polygon is an equilateral triangle (720). C4: rhombus of side
// 1, r = sqrt(3)/4 + 1/2; 60-degree corners x = sqrt(3)/2 + 1/2, 120-degree corners x = 1.
BOOST_AUTO_TEST_CASE(c3_and_c4_by_hand) {
  const double r3 = 1 / (2 * s3) + 0.5;
  const double c3 = 3 * 120 * (1 / s3 + 0.5) / r3;
  BOOST_TEST(lees_angularity(*find_cluster_type("C3"), CornerConvention::rounded_hull).value == c3,
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(lees_angularity(*find_cluster_type("C3"), CornerConvention::tangent_polygon).value == 720.0,
             boost::test_tools::tolerance(1e-12));
  const double r4 = s3 / 4 + 0.5;
  const double c4 = (2 * 120 * (s3 / 2 + 0.5) + 2 * 60 * 1.0) / r4;
  const ClusterAngularity a4 = lees_angularity(*find_cluster_type("C4"), CornerConvention::rounded_hull);
  BOOST_TEST(a4.value == c4, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(a4.corners.size() == 4u);
  BOOST_TEST(a4.circle.radius == r4, boost::test_tools::tolerance(1e-12));
}

// C5A's middle bottom disc lies on a hull edge: no corner there.
BOOST_AUTO_TEST_CASE(centre_on_a_hull_edge_is_no_corner) {
  BOOST_TEST(lees_angularity(*find_cluster_type("C5A"), CornerConvention::rounded_hull).corners.size() == 4u);
}

// Vanishing discs: the rounded hull tends to the centre polygon, whose vertices are its corners.
BOOST_AUTO_TEST_CASE(small_discs_tend_to_the_centre_polygon) {
  for (const ClusterType& t : catalogue()) {
    const double polygon = lees_angularity_of_polygon(convex_hull(t.centres_d, 1.0));
    for (auto conv : {CornerConvention::rounded_hull, CornerConvention::tangent_polygon})
      BOOST_TEST(lees_angularity(t.centres_d, 1e-9, conv).value == polygon, boost::test_tools::tolerance(1e-6));
  }
}

// A is a ratio of lengths and a sum over angles: the same for a rotated, scaled, shifted cluster.
BOOST_AUTO_TEST_CASE(invariant_under_rotation_scale_and_shift) {
  for (const ClusterType& t : catalogue())
    for (auto conv : {CornerConvention::rounded_hull, CornerConvention::tangent_polygon}) {
      const double a = lees_angularity(t, conv).value;
      BOOST_TEST(a > 0.0);
      for (double angle : {0.3, 1.0, 2.5, -0.7}) {
        const auto placed = place(t, 3.7, V(0.02, -0.5), angle);
        BOOST_TEST(lees_angularity(placed, 0.5 * t.disc_diameter_m * 3.7, conv).value == a,
                   boost::test_tools::tolerance(1e-9));
      }
    }
}

BOOST_AUTO_TEST_CASE(refuses_bad_input) {
  BOOST_CHECK_THROW(lees_angularity(std::vector<V>{}, 0.5, CornerConvention::rounded_hull), std::invalid_argument);
  BOOST_CHECK_THROW(lees_angularity({V(0, 0)}, 0.0, CornerConvention::rounded_hull), std::invalid_argument);
  BOOST_CHECK_THROW(max_inscribed_circle({V(0, 0), V(1, 0)}), std::invalid_argument);
  BOOST_CHECK_THROW(max_inscribed_circle({V(0, 0), V(0, 1), V(1, 0)}), std::invalid_argument);  // clockwise
}

// The paper's values as data: C3, C4, C5A in reference_data/angularity_lees.csv; a bad row is refused
// with the file and line.
BOOST_AUTO_TEST_CASE(reference_file_loads_and_bad_rows_are_refused) {
  const std::vector<AngularityRow> rows = load_angularity_lees(default_angularity_lees_path());
  BOOST_TEST(rows.size() == 3u);
  for (const AngularityRow& r : rows) BOOST_TEST(find_cluster_type(r.type) != nullptr);
  // a negative angularity is refused
  dem2d::test::check_refusal_names_line("/tmp/dem2d_bad_angularity.csv", "# c\ntype,lees_angularity\nC3,513\nC4,-1\n", 4,
                                 [](const std::string& p) { load_angularity_lees(p); });
}
