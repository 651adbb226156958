#define BOOST_TEST_MODULE clusters_catalogue
#include <boost/test/unit_test.hpp>

#include "csv_refusal.hpp"
#include "clusters/caliper.hpp"
#include "clusters/catalogue.hpp"
#include "clusters/reference_tables.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

using namespace dem2d::clusters;

namespace {

std::string source_dir() {
  const char* dir = std::getenv("DEM2D_SOURCE_DIR");
  return dir ? dir : DEM2D_SOURCE_DIR;
}

// Minimum caliper width by sampling directions finely (independent of the hull algorithm).
double sampled_caliper(const std::vector<Eigen::Vector2d>& centres, double r) {
  double best = 1e300;
  for (int k = 0; k < 360000; ++k) {
    const double a = M_PI * k / 360000.0;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    double lo = 1e300, hi = -1e300;
    for (const auto& c : centres) {
      lo = std::min(lo, c.dot(u));
      hi = std::max(hi, c.dot(u));
    }
    best = std::min(best, hi - lo + 2 * r);
  }
  return best;
}

}  // namespace

BOOST_AUTO_TEST_CASE(eight_types_in_order_and_lookup) {
  const std::vector<std::string> names{"C3", "C4", "C5A", "C5B", "C6A", "C6B", "C6C", "C7A"};
  BOOST_REQUIRE_EQUAL(catalogue().size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    BOOST_TEST(catalogue()[k].name == names[k]);
    BOOST_TEST(find_cluster_type(names[k]) == &catalogue()[k]);
  }
  BOOST_REQUIRE(find_cluster_type("Single") != nullptr);
  BOOST_TEST(find_cluster_type("Single")->centres_d.size() == 1u);
  BOOST_TEST(find_cluster_type("Single")->disc_diameter_m == 0.300e-3);
  BOOST_TEST(find_cluster_type("C7") == nullptr);
  BOOST_TEST(find_cluster_type("") == nullptr);
}

BOOST_AUTO_TEST_CASE(bonds_are_the_touching_pairs) {
  // Expected bond counts of the triangular-lattice shapes (docs/design.md section 3.1).
  const std::map<std::string, std::size_t> bond_count{{"C3", 3},  {"C4", 5},  {"C5A", 7},
                                                      {"C5B", 6}, {"C6A", 9}, {"C6B", 9},
                                                      {"C6C", 9}, {"C7A", 12}};
  for (const ClusterType& t : catalogue()) {
    BOOST_TEST_CONTEXT(t.name) {
      BOOST_TEST(t.bonds.size() == bond_count.at(t.name));
      const int n = static_cast<int>(t.centres_d.size());
      std::vector<int> degree(static_cast<std::size_t>(n), 0);
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const double dist = (t.centres_d[j] - t.centres_d[i]).norm();
          const bool bonded =
              std::find(t.bonds.begin(), t.bonds.end(), std::make_pair(i, j)) != t.bonds.end();
          BOOST_TEST(bonded == (std::abs(dist - 1.0) < 1e-9));
          BOOST_TEST(dist > 1.0 - 1e-9);  // discs never overlap
          if (bonded) ++degree[static_cast<std::size_t>(i)], ++degree[static_cast<std::size_t>(j)];
        }
      for (int k = 0; k < n; ++k)
        BOOST_TEST(degree[static_cast<std::size_t>(k)] >= 2);
    }
  }
  // Spot checks of the local numbering: C6C hub 5 touches all; C7A hub 5 touches all.
  BOOST_TEST(find_cluster_type("C6C")->bonds.size() == 9u);
  for (const char* hubbed : {"C6C", "C7A"}) {
    const ClusterType& t = *find_cluster_type(hubbed);
    int hub_degree = 0;
    for (auto [i, j] : t.bonds)
      hub_degree += (i == 4 || j == 4);
    BOOST_TEST(hub_degree == static_cast<int>(t.centres_d.size()) - 1);
  }
}

BOOST_AUTO_TEST_CASE(equal_mass_within_0_8_percent) {
  const ClusterType& single = single_disc_type();
  const double reference = cluster_mass_kg(single, 1.0, 2650.0, 1e-3);
  BOOST_TEST(reference == 2650.0 * M_PI * 0.15e-3 * 0.15e-3 * 1e-3,
             boost::test_tools::tolerance(1e-12));
  for (const ClusterType& t : catalogue()) {
    const double m = cluster_mass_kg(t, 1.0, 2650.0, 1e-3);
    BOOST_TEST_CONTEXT(t.name) {
      BOOST_TEST(std::abs(m / reference - 1.0) < 0.008);
    }
    // Mass scales with size_scale^2.
    BOOST_TEST(cluster_mass_kg(t, 2.0, 2650.0, 1e-3) == 4.0 * m,
               boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(caliper_widths_of_design_table) {
  const std::map<std::string, double> expected{{"C3", 1.866},  {"C4", 1.866},  {"C5A", 1.866},
                                               {"C6B", 1.866}, {"C5B", 2.000}, {"C6C", 2.500},
                                               {"C6A", 2.732}, {"C7A", 2.732}};
  for (const ClusterType& t : catalogue()) {
    BOOST_TEST_CONTEXT(t.name) {
      const double w = min_caliper_width(t.centres_d, 0.5);
      BOOST_TEST(std::abs(w - expected.at(t.name)) < 5e-4);
      BOOST_TEST(std::abs(w - sampled_caliper(t.centres_d, 0.5)) < 1e-6);
      // Placed in metres, rotated: width scales with d and does not depend on the angle.
      const auto placed = place(t, 2.0, Eigen::Vector2d(0.01, -0.02), 0.7);
      const double wm = min_caliper_width(placed, t.disc_diameter_m);
      BOOST_TEST(wm == w * 2.0 * t.disc_diameter_m, boost::test_tools::tolerance(1e-9));
    }
  }
  BOOST_TEST(min_caliper_width({Eigen::Vector2d(3, 4)}, 0.5) == 1.0);
  BOOST_TEST(min_caliper_width({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)}, 0.5) == 1.0);
  BOOST_TEST(min_caliper_width({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, 0.5) == 1.0);  // collinear chain
  BOOST_TEST(min_caliper_width({{0, 0}, {2, 0}, {0, 1}, {2, 1}}, 0.25) == 1.5,
             boost::test_tools::tolerance(1e-12));  // rectangle 2 x 1
}

BOOST_AUTO_TEST_CASE(place_centres_on_centroid_and_rotates) {
  for (const ClusterType& t : catalogue()) {
    const Eigen::Vector2d centre(1e-3, 2e-3);
    const double angle = 0.3;
    const auto placed = place(t, 1.5, centre, angle);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : placed)
      mean += p;
    mean /= static_cast<double>(placed.size());
    BOOST_TEST((mean - centre).norm() < 1e-15);
    const double d = 1.5 * t.disc_diameter_m;
    for (auto [i, j] : t.bonds)
      BOOST_TEST((placed[j] - placed[i]).norm() == d, boost::test_tools::tolerance(1e-12));
    // Direction of disc 1 -> disc 2 turned by the angle.
    const Eigen::Vector2d ref = t.centres_d[1] - t.centres_d[0];
    const Eigen::Vector2d got = (placed[1] - placed[0]) / d;
    BOOST_TEST((got - Eigen::Rotation2Dd(angle) * ref).norm() < 1e-12);
    BOOST_TEST((got - ref).norm() > 0.1);  // it did turn
  }
}

BOOST_AUTO_TEST_CASE(diameters_agree_with_table2_csv) {
  const auto rows = load_table2(source_dir() + "/reference_data/table2_disc_diameters.csv");
  std::map<std::string, double> diameter;
  for (const auto& r : rows)
    diameter[r.type] = r.disc_diameter_m;
  BOOST_TEST(rows.size() == 8u);  // Single + the seven types of Table 2
  BOOST_TEST(diameter.count("C5B") == 0u);
  BOOST_TEST(single_disc_type().disc_diameter_m == diameter.at("Single"),
             boost::test_tools::tolerance(1e-12));
  for (const ClusterType& t : catalogue()) {
    const std::string row = t.name == "C5B" ? "C5A" : t.name;  // C5B takes the C5A diameter
    BOOST_TEST_CONTEXT(t.name) {
      BOOST_TEST(t.disc_diameter_m == diameter.at(row), boost::test_tools::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(table2_loader_names_file_and_line) {
  // a diameter that is not a number is refused
  dem2d::test::check_refusal_names_line("/tmp/dem2d_bad_table2.csv", "# comment\ntype,disc_diameter_m\nC3,0.173e-3\nC4,abc\n", 4,
                                 [](const std::string& p) { load_table2(p); });
  BOOST_CHECK_THROW(load_table2("/nonexistent/table2.csv"), std::runtime_error);
}
