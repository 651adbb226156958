#define BOOST_TEST_MODULE clusters_rigidity
#include <boost/test/unit_test.hpp>

#include "clusters/catalogue.hpp"
#include "clusters/declustering.hpp"
#include "clusters/rigidity.hpp"

#include <algorithm>
#include <cmath>
#include <set>

using namespace dem2d::clusters;
using Bonds = std::vector<std::pair<int, int>>;
using Centres = std::vector<Eigen::Vector2d>;

namespace {

const double h = std::sqrt(3.0) / 2.0;

std::vector<double> half(std::size_t n) {
  return std::vector<double>(n, 0.5);
}

std::vector<int> all_discs(std::size_t n) {
  std::vector<int> v(n);
  for (std::size_t k = 0; k < n; ++k)
    v[k] = static_cast<int>(k);
  return v;
}

// Naive reference: every subset tested, maximal by inclusion among the rigid ones.
std::vector<std::vector<int>> naive_maximal_rigid(const Centres& c, const std::vector<double>& r,
                                                  const Bonds& b) {
  const int n = static_cast<int>(c.size());
  std::vector<unsigned> rigid;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<int> discs;
    for (int d = 0; d < n; ++d)
      if (mask & (1u << d)) discs.push_back(d);
    if (is_rigid(c, r, b, discs)) rigid.push_back(mask);
  }
  std::vector<std::vector<int>> out;
  for (unsigned m : rigid) {
    bool maximal = true;
    for (unsigned o : rigid)
      maximal = maximal && !(o != m && (o & m) == m);
    if (!maximal) continue;
    std::vector<int> discs;
    for (int d = 0; d < n; ++d)
      if (m & (1u << d)) discs.push_back(d);
    out.push_back(discs);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Triangular lattice triangle of side `rows` discs (rows = 4: 10 discs).
Centres lattice_triangle(int rows) {
  Centres c;
  for (int row = 0; row < rows; ++row)
    for (int k = 0; k < rows - row; ++k)
      c.emplace_back(k + 0.5 * row, row * h);
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(triangle_rigid_pair_and_chain_not) {
  const Centres tri{{0, 0}, {1, 0}, {0.5, h}};
  const Bonds tri_bonds{{0, 1}, {1, 2}, {0, 2}};
  BOOST_TEST(is_rigid(tri, half(3), tri_bonds, {0, 1, 2}));
  Eigen::FullPivLU<Eigen::MatrixXd> lu(compatibility_matrix(tri, half(3), tri_bonds, {0, 1, 2}));
  lu.setThreshold(rigidity_rank_threshold);
  BOOST_TEST(lu.rank() == 6);  // 3n - 3, independent of the QR used inside
  BOOST_TEST(!is_rigid(tri, half(3), {{0, 1}}, {0, 1}));
  BOOST_TEST(maximal_rigid_fragments({{0, 0}, {1, 0}}, half(2), {{0, 1}}).empty());
  // Triangle with one bond missing: a chain, not rigid.
  BOOST_TEST(!is_rigid(tri, half(3), {{0, 1}, {1, 2}}, {0, 1, 2}));
  // Straight chain of 5 discs: all free.
  const Centres chain{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  BOOST_TEST(maximal_rigid_fragments(chain, half(5), {{0, 1}, {1, 2}, {2, 3}, {3, 4}}).empty());
  // Unequal radii, touching: still a rigid triangle.
  const std::vector<double> radii{0.3, 0.5, 0.7};
  Centres unequal{{0, 0}, {0.8, 0}};  // |01| = 0.8, |02| = 1.0, |12| = 1.2
  const double x = (1.0 - 1.44 + 0.64) / (2 * 0.8);
  unequal.emplace_back(x, std::sqrt(1.0 - x * x));
  BOOST_TEST(std::abs((unequal[2] - unequal[1]).norm() - 1.2) < 1e-12);
  BOOST_TEST(is_rigid(unequal, radii, tri_bonds, {0, 1, 2}));
}

BOOST_AUTO_TEST_CASE(ring_of_six_not_rigid_bowtie_rigid) {
  const ClusterType& c7a = *find_cluster_type("C7A");
  Bonds ring;  // C7A without its hub (disc 5, index 4)
  for (auto [i, j] : c7a.bonds)
    if (i != 4 && j != 4) ring.emplace_back(i, j);
  BOOST_TEST(ring.size() == 6u);
  BOOST_TEST(!is_rigid(c7a.centres_d, half(7), ring, {0, 1, 2, 3, 5, 6}));
  BOOST_TEST(maximal_rigid_fragments(c7a.centres_d, half(7), ring).empty());
  // Bowtie C5B: two triangles sharing disc 3. A pin-jointed bar framework would hinge there; the
  // tangential springs and the shared disc's rotation lock it.
  const ClusterType& c5b = *find_cluster_type("C5B");
  BOOST_TEST(is_rigid(c5b.centres_d, half(5), c5b.bonds, all_discs(5)));
  BOOST_TEST((maximal_rigid_fragments(c5b.centres_d, half(5), c5b.bonds) ==
              std::vector<std::vector<int>>{{0, 1, 2, 3, 4}}));
  // Every intact catalogue type is rigid.
  for (const ClusterType& t : catalogue())
    BOOST_TEST(
        is_rigid(t.centres_d, half(t.centres_d.size()), t.bonds, all_discs(t.centres_d.size())),
        t.name);
}

BOOST_AUTO_TEST_CASE(rigid_sets_sharing_a_disc_have_a_rigid_union) {
  // The disjointness argument of rigidity.hpp, checked on every pair of rigid subsets of every
  // type.
  int pairs = 0;
  for (const ClusterType& t : catalogue()) {
    const int n = static_cast<int>(t.centres_d.size());
    std::vector<unsigned> rigid;
    for (unsigned m = 1; m < (1u << n); ++m) {
      std::vector<int> d;
      for (int k = 0; k < n; ++k)
        if (m & (1u << k)) d.push_back(k);
      if (is_rigid(t.centres_d, half(n), t.bonds, d)) rigid.push_back(m);
    }
    for (unsigned a : rigid)
      for (unsigned b : rigid)
        if ((a & b) && a < b) {
          std::vector<int> u;
          for (int k = 0; k < n; ++k)
            if ((a | b) & (1u << k)) u.push_back(k);
          BOOST_TEST(is_rigid(t.centres_d, half(n), t.bonds, u));
          ++pairs;
        }
  }
  BOOST_TEST(pairs > 100);
}

BOOST_AUTO_TEST_CASE(fast_search_agrees_with_naive_search_and_fragments_are_disjoint) {
  for (const ClusterType& t : catalogue()) {
    const int n = static_cast<int>(t.centres_d.size());
    for (unsigned removed = 0; removed < (1u << n); ++removed) {
      Bonds kept;
      for (auto [i, j] : t.bonds)
        if (!(removed & (1u << i)) && !(removed & (1u << j))) kept.emplace_back(i, j);
      const auto fast = maximal_rigid_fragments(t.centres_d, half(n), kept);
      BOOST_TEST((fast == naive_maximal_rigid(t.centres_d, half(n), kept)));
      std::multiset<int> seen;
      for (const auto& f : fast)
        seen.insert(f.begin(), f.end());
      for (int d : seen)
        BOOST_TEST(seen.count(d) == 1u);
    }
  }
}

BOOST_AUTO_TEST_CASE(rhombus_with_a_dangling_disc) {
  // C4 rhombus (discs 0-3) plus disc 4 touching only disc 3: outside Table 1.
  ClusterShape shape = intact_shape(*find_cluster_type("C4"));
  shape.type_name = untabulated_type_name;
  shape.centres.emplace_back(2.5, h);
  shape.radii.push_back(0.5);
  shape.bonds.emplace_back(3, 4);
  // With nothing broken the rigid part is the rhombus; the dangling disc is free.
  DeclusterResult r = decluster_by_rigidity(shape, {});
  BOOST_REQUIRE_EQUAL(r.fragments.size(), 1u);
  BOOST_TEST(r.fragments[0].type_name == "C4");
  BOOST_TEST((r.fragments[0].discs == std::vector<int>{0, 1, 2, 3}));
  BOOST_TEST((r.free_discs == std::vector<int>{4}));
  // Breaking disc 0 leaves the triangle 1, 2, 3 as a C3.
  r = decluster_by_rigidity(shape, {0});
  BOOST_REQUIRE_EQUAL(r.fragments.size(), 1u);
  BOOST_TEST(r.fragments[0].type_name == "C3");
  BOOST_TEST((std::set<int>(r.fragments[0].discs.begin(), r.fragments[0].discs.end()) ==
              std::set<int>{1, 2, 3}));
  BOOST_TEST((r.free_discs == std::vector<int>{0, 4}));
}

BOOST_AUTO_TEST_CASE(untabulated_ten_disc_triangle) {
  // Lattice triangle of side 4 (10 discs): rigid, no catalogue type; corner 0 off leaves 9.
  ClusterShape shape;
  shape.type_name = untabulated_type_name;
  shape.centres = lattice_triangle(4);
  shape.radii = half(10);
  shape.bonds = touching_pairs(shape.centres);
  BOOST_TEST(shape.bonds.size() == 18u);
  DeclusterResult r = decluster_by_rigidity(shape, {0});
  BOOST_REQUIRE_EQUAL(r.fragments.size(), 1u);
  BOOST_TEST(r.fragments[0].type_name == untabulated_type_name);
  BOOST_TEST((r.fragments[0].discs == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  BOOST_TEST((r.free_discs == std::vector<int>{0}));
  // The two middle discs of the bottom row (1, 2) off: corners 0 and 3 keep one bond each and go
  // free; the upper six discs are a side-3 triangle, a C6A.
  r = decluster_by_rigidity(shape, {1, 2});
  BOOST_REQUIRE_EQUAL(r.fragments.size(), 1u);
  BOOST_TEST(r.fragments[0].type_name == "C6A");
  BOOST_TEST((std::set<int>(r.fragments[0].discs.begin(), r.fragments[0].discs.end()) ==
              std::set<int>{4, 5, 6, 7, 8, 9}));
  // C6A disc 1 is a corner; of the three automorphic choices the smallest index is taken.
  BOOST_TEST(r.fragments[0].discs.front() == 4);
  BOOST_TEST((r.free_discs == std::vector<int>{0, 1, 2, 3}));
  // Same answer in metres (scale invariance of the rule).
  ClusterShape metres = shape;
  for (auto& c : metres.centres)
    c *= 1.22e-4;
  for (auto& rad : metres.radii)
    rad *= 1.22e-4;
  const DeclusterResult rm = decluster_by_rigidity(metres, {1, 2});
  BOOST_TEST(rm.free_discs == r.free_discs);
  BOOST_REQUIRE_EQUAL(rm.fragments.size(), 1u);
  BOOST_TEST(rm.fragments[0].discs == r.fragments[0].discs);
}

BOOST_AUTO_TEST_CASE(search_limit_is_stated_and_enforced) {
  Centres line;
  Bonds bonds;
  for (int k = 0; k <= max_discs_per_rigidity_component; ++k) {
    line.emplace_back(k, 0.0);
    if (k) bonds.emplace_back(k - 1, k);
  }
  try {
    maximal_rigid_fragments(line, half(line.size()), bonds);
    BOOST_FAIL("17-disc component accepted");
  } catch (const std::length_error& e) {
    BOOST_TEST(std::string(e.what()).find(std::to_string(max_discs_per_rigidity_component)) !=
               std::string::npos);
  }
  // Two separate components of 16 each are fine (the limit is per bonded component).
  Centres two;
  Bonds two_bonds;
  for (int k = 0; k < 32; ++k) {
    two.emplace_back(k % 16, k < 16 ? 0.0 : 5.0);
    if (k % 16) two_bonds.emplace_back(k - 1, k);
  }
  BOOST_TEST(maximal_rigid_fragments(two, half(32), two_bonds).empty());
}
