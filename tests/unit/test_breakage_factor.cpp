#define BOOST_TEST_MODULE breakage_factor
#include <boost/test/unit_test.hpp>

#include "clusters/breakage_factor.hpp"
#include "clusters/caliper.hpp"
#include "clusters/catalogue.hpp"

#include <stdexcept>

using namespace dem2d::clusters;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(paper_d50_is_the_mass_weighted_mean) {
  // (1*1 + 1*2 + 2*3) / 4 = 9/4.
  const std::vector<Grain> g{{1.0, 1.0}, {1.0, 2.0}, {2.0, 3.0}};
  BOOST_TEST(paper_d50(g) == 2.25, tt::tolerance(1e-15));
  // (3*1 + 1*3) / 4 = 1.5.
  BOOST_TEST(paper_d50({{3.0, 1.0}, {1.0, 3.0}}) == 1.5, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(mass_median_interpolates_the_cumulative_curve) {
  // Sizes 1, 2, 3 with masses 1, 1, 2: F = 0.25, 0.5, 1 -> median 2 (on a point).
  BOOST_TEST(mass_median_size({{1.0, 1.0}, {1.0, 2.0}, {2.0, 3.0}}) == 2.0, tt::tolerance(1e-15));
  // Sizes 1, 3 with masses 1, 3: F = 0.25, 1 -> 1 + (0.25/0.75) * 2 = 5/3.
  BOOST_TEST(mass_median_size({{1.0, 1.0}, {3.0, 3.0}}) == 5.0 / 3.0, tt::tolerance(1e-15));
  // Smallest size already holds >= 50 %: the median is that size.
  BOOST_TEST(mass_median_size({{3.0, 1.0}, {1.0, 3.0}}) == 1.0);
  // Order of the input and equal sizes (merged into one point) do not matter:
  // sizes 2 (mass 1+1), 4 (mass 2), 6 (mass 4): F = 0.25, 0.5, 1 -> 4.
  BOOST_TEST(mass_median_size({{2.0, 6.0}, {1.0, 2.0}, {2.0, 4.0}, {1.0, 2.0}, {2.0, 6.0}}) == 4.0,
             tt::tolerance(1e-15));
  // Mean and median differ: the paper's D50 is not a median.
  const std::vector<Grain> g{{1.0, 1.0}, {3.0, 3.0}};
  BOOST_TEST(paper_d50(g) == 2.5, tt::tolerance(1e-15));
  BOOST_TEST(mass_median_size(g) != paper_d50(g));
}

BOOST_AUTO_TEST_CASE(unbroken_sample_has_b_equal_one_and_breakage_raises_it) {
  // 50 C3 and 75 C5A as in a mixed bed, unbroken: B = 1 for both D50 definitions.
  std::vector<Grain> sample;
  for (const char* name : {"C3", "C5A"}) {
    const ClusterType& t = *find_cluster_type(name);
    const Grain grain{
        cluster_mass_kg(t, 1.0, 2650.0, 1e-3),
        min_caliper_width(place(t, 1.0, Eigen::Vector2d::Zero(), 0.0), 0.5 * t.disc_diameter_m)};
    sample.insert(sample.end(), std::string(name) == "C3" ? 50 : 75, grain);
  }
  BOOST_TEST(breakage_factor(paper_d50(sample), paper_d50(sample)) == 1.0);
  BOOST_TEST(breakage_factor(mass_median_size(sample), mass_median_size(sample)) == 1.0);
  // One C3 fully broken into three free 0.173 mm discs: D50 falls, B > 1.
  std::vector<Grain> broken = sample;
  const ClusterType& c3 = *find_cluster_type("C3");
  const double disc_mass = cluster_mass_kg(c3, 1.0, 2650.0, 1e-3) / 3.0;
  broken.erase(broken.begin());
  broken.insert(broken.end(), 3, Grain{disc_mass, c3.disc_diameter_m});
  BOOST_TEST(breakage_factor(paper_d50(sample), paper_d50(broken)) > 1.0);
  // Hand value: D50i / D50f.
  BOOST_TEST(breakage_factor(0.3e-3, 0.2e-3) == 1.5, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(invalid_inputs_are_refused) {
  BOOST_CHECK_THROW(paper_d50({}), std::invalid_argument);
  BOOST_CHECK_THROW(mass_median_size({{0.0, 1.0}}), std::invalid_argument);
  BOOST_CHECK_THROW(breakage_factor(1.0, 0.0), std::invalid_argument);
}
