#define BOOST_TEST_MODULE clusters_table1
#include <boost/test/unit_test.hpp>

#include "csv_refusal.hpp"
#include "clusters/catalogue.hpp"
#include "clusters/catalogue_report.hpp"
#include "clusters/declustering.hpp"
#include "clusters/reference_tables.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <string>

using namespace dem2d::clusters;

namespace {

std::string table1_path() {
  const char* dir = std::getenv("DEM2D_SOURCE_DIR");
  return std::string(dir ? dir : DEM2D_SOURCE_DIR) + "/reference_data/table1_declustering.csv";
}

const DeclusteringTable& table() {
  static const DeclusteringTable t = load_table1(table1_path());
  return t;
}

std::map<std::string, int> type_counts(const DeclusterResult& r) {
  std::map<std::string, int> counts;
  for (const Fragment& f : r.fragments)
    ++counts[f.type_name];
  return counts;
}

// Fragments as comparable values: (type, discs in local numbering).
std::set<std::pair<std::string, std::vector<int>>> as_set(const DeclusterResult& r) {
  std::set<std::pair<std::string, std::vector<int>>> s;
  for (const Fragment& f : r.fragments)
    s.emplace(f.type_name, f.discs);
  return s;
}

// Applies the breaks one call at a time in the given order (each call a single break).
DeclusterResult break_in_order(const ClusterType& type, const std::vector<int>& order) {
  const ClusterShape intact = intact_shape(type);
  std::vector<Fragment> fragments{{type.name, {}}};
  for (int d = 0; d < static_cast<int>(type.centres_d.size()); ++d)
    fragments[0].discs.push_back(d);
  for (int disc : order) {
    auto it = std::find_if(fragments.begin(), fragments.end(), [&](const Fragment& f) {
      return std::count(f.discs.begin(), f.discs.end(), disc) > 0;
    });
    if (it == fragments.end()) continue;
    const Fragment parent = *it;
    fragments.erase(it);
    const int local = static_cast<int>(std::find(parent.discs.begin(), parent.discs.end(), disc) -
                                       parent.discs.begin());
    for (Fragment f :
         decluster_by_table(fragment_shape(intact, parent), {local}, table()).fragments) {
      for (int& d : f.discs)
        d = parent.discs[static_cast<std::size_t>(d)];
      f.discs = *match_numbering(*find_cluster_type(f.type_name), f.discs, intact.bonds);
      fragments.push_back(f);
    }
  }
  DeclusterResult r;
  r.fragments = fragments;
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(csv_has_the_42_rows_of_table1) {
  BOOST_TEST(table().rows.size() == 42u);
  BOOST_TEST((table().fragment_types == std::vector<std::string>{"C3", "C4", "C5A", "C5B", "C6C"}));
  for (const ClusterType& t : catalogue())
    for (int k = 1; k <= static_cast<int>(t.centres_d.size()); ++k) {
      const Table1Row* row = table().find(t.name, k);
      BOOST_REQUIRE_MESSAGE(row, t.name << " disc " << k << " missing");
      int discs = row->singles;  // every disc of the cluster is accounted for
      for (const auto& [type, count] : row->fragments)
        discs += count * static_cast<int>(find_cluster_type(type)->centres_d.size());
      BOOST_TEST(discs == static_cast<int>(t.centres_d.size()));
    }
}

BOOST_AUTO_TEST_CASE(every_break_event_matches_table1_in_both_modes) {
  int events = 0;
  for (const ClusterType& t : catalogue())
    for (int k = 0; k < static_cast<int>(t.centres_d.size()); ++k) {
      const Table1Row& row = *table().find(t.name, k + 1);
      for (DeclusterMode mode : {DeclusterMode::table, DeclusterMode::rigidity}) {
        BOOST_TEST_CONTEXT(t.name << " break " << k + 1 << " mode " << to_string(mode)) {
          const DeclusterResult r = decluster(intact_shape(t), {k}, mode, table());
          BOOST_TEST(static_cast<int>(r.free_discs.size()) == row.singles);
          BOOST_TEST(type_counts(r) == row.fragments);
          BOOST_TEST(std::count(r.free_discs.begin(), r.free_discs.end(), k) == 1);
        }
      }
      ++events;
    }
  BOOST_TEST(events == 42);
}

BOOST_AUTO_TEST_CASE(fragments_carry_their_type_numbering) {
  // Paper's example: C6A disc 1 off -> C5A of discs 2..6 + disc 1 free.
  const DeclusterResult r =
      decluster(intact_shape(*find_cluster_type("C6A")), {0}, DeclusterMode::table, table());
  BOOST_REQUIRE_EQUAL(r.fragments.size(), 1u);
  BOOST_TEST(r.fragments[0].type_name == "C5A");
  BOOST_TEST((r.free_discs == std::vector<int>{0}));
  // The numbering maps C5A's bonds onto bonds of the parent.
  const ClusterShape piece =
      fragment_shape(intact_shape(*find_cluster_type("C6A")), r.fragments[0]);
  std::set<std::pair<int, int>> got;
  for (auto [i, j] : piece.bonds)
    got.emplace(std::min(i, j), std::max(i, j));
  const auto& c5a = find_cluster_type("C5A")->bonds;
  const std::set<std::pair<int, int>> expected(c5a.begin(), c5a.end());
  BOOST_TEST((got == expected));
  // The fragment then obeys its own row: C5A disc 4 (its hub) off frees everything.
  const DeclusterResult next = decluster(piece, {3}, DeclusterMode::table, table());
  BOOST_TEST(next.fragments.empty());
  BOOST_TEST(next.free_discs.size() == 5u);
}

BOOST_AUTO_TEST_CASE(table_mode_order_independence_on_every_type) {
  // Every subset of discs of every type, in every processing order (sum_k C(n,k) k! orders, 13699
  // for C7A): the same fragments, type and numbering. No case where the order matters was found.
  for (const ClusterType& t : catalogue()) {
    const int n = static_cast<int>(t.centres_d.size());
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
      std::vector<int> broken;
      for (int d = 0; d < n; ++d)
        if (mask & (1u << d)) broken.push_back(d);
      const DeclusterResult reference = decluster_by_table(intact_shape(t), broken, table());
      // Simultaneous rigidity-mode removal gives the same fragments.
      BOOST_TEST((as_set(decluster_by_rigidity(intact_shape(t), broken)) == as_set(reference)));
      std::vector<int> order = broken;
      int mismatches = 0;
      do {
        mismatches += as_set(break_in_order(t, order)) != as_set(reference);
      } while (std::next_permutation(order.begin(), order.end()));
      BOOST_TEST(mismatches == 0, t.name << " broken " << mask);
    }
  }
}

BOOST_AUTO_TEST_CASE(table_mode_refuses_what_the_table_does_not_cover) {
  // A straight chain of 4 touching discs with two extra discs making an untabulated rigid shape.
  ClusterShape odd;
  odd.type_name = untabulated_type_name;
  odd.centres = {{0, 0}, {1, 0}, {0.5, 0.8660254037844386}, {2, 0}};
  odd.radii = {0.5, 0.5, 0.5, 0.5};
  odd.bonds = {{0, 1}, {0, 2}, {1, 2}, {1, 3}};
  try {
    decluster(odd, {0}, DeclusterMode::table, table());
    BOOST_FAIL("table mode accepted an untabulated shape");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("rigidity mode") != std::string::npos);
  }
  // Wrong bonds for a named type are refused as well.
  ClusterShape wrong = intact_shape(*find_cluster_type("C4"));
  wrong.bonds.pop_back();
  BOOST_CHECK_THROW(decluster(wrong, {0}, DeclusterMode::table, table()), std::runtime_error);
  // A table whose row disagrees with the geometry is reported as such.
  DeclusteringTable altered = table();
  for (Table1Row& row : altered.rows)
    if (row.type == "C4" && row.breaking_disc == 1) row.singles = 2;
  try {
    decluster(intact_shape(*find_cluster_type("C4")), {0}, DeclusterMode::table, altered);
    BOOST_FAIL("disagreement not detected");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("disagree") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(table1_loader_reports_file_and_line) {
  // a count that is not a number is refused
  dem2d::test::check_refusal_names_line("/tmp/dem2d_bad_table1.csv", "# c\ntype,breaking_disc,singles,C3\nC3,1,3,0\nC4,1,x,1\n", 4,
                                 [](const std::string& p) { load_table1(p); });
}

BOOST_AUTO_TEST_CASE(report_lists_every_event_in_both_modes) {
  const std::string text = catalogue_text(table(), 2650.0, 1e-3);
  const std::string json = catalogue_json(table(), 2650.0, 1e-3);
  auto count = [](const std::string& s, const std::string& what) {
    int n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1))
      ++n;
    return n;
  };
  BOOST_TEST(count(text, " break ") == 42);
  BOOST_TEST(count(text, "ERROR") == 0);
  BOOST_TEST(count(json, "\"broken_disc\"") == 84);
  BOOST_TEST(count(json, "\"error\"") == 0);
  BOOST_TEST(count(json, "\"min_caliper_m\"") == 9);  // Single + 8 types
  BOOST_TEST(count(json, "\"lees_angularity\":0}") == 1);  // Single: no corner
  BOOST_TEST(text.find("C6A  break 1  table: C5A[") != std::string::npos);
  BOOST_TEST(json_quote("a\"b\\c\n") == "\"a\\\"b\\\\c\\n\"");
}
