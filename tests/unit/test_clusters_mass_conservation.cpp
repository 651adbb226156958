#define BOOST_TEST_MODULE clusters_mass_conservation
#include <boost/test/unit_test.hpp>

#include "clusters/catalogue.hpp"
#include "clusters/declustering.hpp"
#include "clusters/reference_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <set>

using namespace dem2d::clusters;

namespace {

const DeclusteringTable& table() {
  static const DeclusteringTable t = [] {
    const char* dir = std::getenv("DEM2D_SOURCE_DIR");
    return load_table1(std::string(dir ? dir : DEM2D_SOURCE_DIR) +
                       "/reference_data/table1_declustering.csv");
  }();
  return t;
}

// A sample of one cluster being broken down: its surviving clusters (indices of the original
// discs, in each fragment's numbering) and its free discs, as the engine would keep them.
struct Sample {
  ClusterShape original;
  std::vector<Fragment> clusters;
  std::vector<int> free_discs;
};

Sample intact_sample(const ClusterType& type) {
  Sample s;
  s.original = intact_shape(type);
  Fragment whole{type.name, {}};
  for (int d = 0; d < static_cast<int>(type.centres_d.size()); ++d)
    whole.discs.push_back(d);
  s.clusters.push_back(whole);
  return s;
}

// Breaks the original discs `broken` at once: each cluster gets the subset it holds.
void break_discs(Sample& s, const std::vector<int>& broken, DeclusterMode mode) {
  std::vector<Fragment> next;
  for (const Fragment& cluster : s.clusters) {
    std::vector<int> local;
    for (std::size_t k = 0; k < cluster.discs.size(); ++k)
      if (std::count(broken.begin(), broken.end(), cluster.discs[k]))
        local.push_back(static_cast<int>(k));
    if (local.empty()) {
      next.push_back(cluster);
      continue;
    }
    const DeclusterResult r = decluster(fragment_shape(s.original, cluster), local, mode, table());
    for (Fragment f : r.fragments) {
      for (int& d : f.discs)
        d = cluster.discs[static_cast<std::size_t>(d)];
      next.push_back(f);
    }
    for (int d : r.free_discs)
      s.free_discs.push_back(cluster.discs[static_cast<std::size_t>(d)]);
  }
  s.clusters = next;
}

// Every disc in exactly one cluster or free; disc count and mass conserved.
void check_partition(const Sample& s, double disc_mass_kg) {
  const int n = static_cast<int>(s.original.centres.size());
  std::vector<int> owners(static_cast<std::size_t>(n), 0);
  double mass = 0.0;
  for (const Fragment& f : s.clusters) {
    BOOST_TEST(f.discs.size() >= 3u);
    for (int d : f.discs)
      ++owners.at(static_cast<std::size_t>(d));
    mass += static_cast<double>(f.discs.size()) * disc_mass_kg;
  }
  for (int d : s.free_discs)
    ++owners.at(static_cast<std::size_t>(d));
  mass += static_cast<double>(s.free_discs.size()) * disc_mass_kg;
  for (int d = 0; d < n; ++d)
    BOOST_TEST(owners[static_cast<std::size_t>(d)] == 1, "disc " << d);
  // Disc counts are integers and exact; the mass sum differs from n m only by rounding.
  BOOST_TEST(mass == n * disc_mass_kg, boost::test_tools::tolerance(1e-14));
}

double disc_mass(const ClusterType& t) {
  const double r = 0.5 * t.disc_diameter_m;
  return 2650.0 * 3.141592653589793 * r * r * 1e-3;
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_order_single_breaks_down_to_free_discs) {
  std::mt19937 rng(4242);
  for (DeclusterMode mode : {DeclusterMode::table, DeclusterMode::rigidity})
    for (const ClusterType& t : catalogue())
      for (int trial = 0; trial < 50; ++trial) {
        BOOST_TEST_CONTEXT(t.name << " " << to_string(mode) << " trial " << trial) {
          Sample s = intact_sample(t);
          std::vector<int> order(t.centres_d.size());
          for (std::size_t k = 0; k < order.size(); ++k)
            order[k] = static_cast<int>(k);
          std::shuffle(order.begin(), order.end(), rng);
          for (int disc : order) {
            break_discs(s, {disc}, mode);
            check_partition(s, disc_mass(t));
            BOOST_TEST(std::count(s.free_discs.begin(), s.free_discs.end(), disc) == 1);
          }
          BOOST_TEST(s.clusters.empty());
          BOOST_TEST(s.free_discs.size() == t.centres_d.size());
        }
      }
}

BOOST_AUTO_TEST_CASE(random_simultaneous_multi_disc_breaks) {
  std::mt19937 rng(777);
  for (DeclusterMode mode : {DeclusterMode::table, DeclusterMode::rigidity})
    for (const ClusterType& t : catalogue())
      for (int trial = 0; trial < 50; ++trial) {
        BOOST_TEST_CONTEXT(t.name << " " << to_string(mode) << " trial " << trial) {
          Sample s = intact_sample(t);
          std::vector<int> pending(t.centres_d.size());
          for (std::size_t k = 0; k < pending.size(); ++k)
            pending[k] = static_cast<int>(k);
          std::shuffle(pending.begin(), pending.end(), rng);
          while (!pending.empty()) {
            const std::size_t take = std::min<std::size_t>(pending.size(), 1 + rng() % 3);
            const std::vector<int> batch(pending.end() - static_cast<long>(take), pending.end());
            pending.resize(pending.size() - take);
            break_discs(s, batch, mode);
            check_partition(s, disc_mass(t));
          }
          BOOST_TEST(s.free_discs.size() == t.centres_d.size());
        }
      }
}

BOOST_AUTO_TEST_CASE(simultaneous_equals_sequential_in_rigidity_mode) {
  std::mt19937 rng(99);
  for (const ClusterType& t : catalogue()) {
    const int n = static_cast<int>(t.centres_d.size());
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
      std::vector<int> broken;
      for (int d = 0; d < n; ++d)
        if (mask & (1u << d)) broken.push_back(d);
      Sample at_once = intact_sample(t), one_by_one = intact_sample(t);
      break_discs(at_once, broken, DeclusterMode::rigidity);
      std::shuffle(broken.begin(), broken.end(), rng);
      for (int d : broken)
        break_discs(one_by_one, {d}, DeclusterMode::rigidity);
      std::set<std::set<int>> a, b;
      for (const Fragment& f : at_once.clusters)
        a.insert(std::set<int>(f.discs.begin(), f.discs.end()));
      for (const Fragment& f : one_by_one.clusters)
        b.insert(std::set<int>(f.discs.begin(), f.discs.end()));
      BOOST_TEST((a == b));
    }
  }
}
