#define BOOST_TEST_MODULE neighbour_grid
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "contact/neighbour_list.hpp"
#include "core/discs.hpp"

using namespace dem2d;

namespace {

using PairSet = std::set<std::pair<std::int32_t, std::int32_t>>;

std::pair<std::int32_t, std::int32_t> key(std::int32_t a, std::int32_t b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }

double min_image(double dx, double w) {
  if (w > 0) dx -= w * std::round(dx / w);
  return dx;
}

// O(N^2) reference: unordered persistent-id pairs closer than r_i + r_j + skin.
PairSet brute_force(const Discs& d, double width, double skin) {
  PairSet s;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = min_image(d.x[j] - d.x[i], width), dy = d.y[j] - d.y[i];
      const double cut = d.radius[i] + d.radius[j] + skin;
      if (dx * dx + dy * dy < cut * cut) s.insert(key(d.id[i], d.id[j]));
    }
  return s;
}

// The list's pairs as persistent-id pairs; checks that no pair is listed twice and i != j.
PairSet listed(const NeighbourList& nl, const Discs& d, std::size_t* duplicates) {
  PairSet s;
  *duplicates = 0;
  BOOST_REQUIRE_EQUAL(nl.start().size(), d.size() + 1);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::int32_t k = nl.start()[i]; k < nl.start()[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nl.partner()[static_cast<std::size_t>(k)]);
      BOOST_REQUIRE(j < d.size());
      BOOST_REQUIRE(j != i);
      if (!s.insert(key(d.id[i], d.id[j])).second) ++*duplicates;
    }
  return s;
}

// Random dense polydisperse packing in [0, W) x [0, H) (W: the periodic width or the box width),
// with discs forced onto the seam and into the first and last cell columns.
Discs make_packing(std::uint32_t seed, std::size_t n, double width, double height, double r0, bool seam_discs) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, width), uy(0.0, height), ur(0.5 * r0, 1.5 * r0);
  Discs d;
  for (std::size_t i = 0; i < n; ++i) d.add(ux(rng), uy(rng), ur(rng), 2650.0, 1e-3);
  if (seam_discs && n >= 12) {
    const double cell = 2 * 1.5 * r0;
    d.x[0] = 0.0;
    d.x[1] = std::nextafter(width, 0.0);
    d.x[2] = 0.0;
    d.y[2] = d.y[1];  // across the seam from disc 1
    d.x[3] = std::nextafter(width, 0.0);
    d.y[3] = d.y[0] + 0.5 * r0;
    d.x[4] = 0.25 * cell;           // first column
    d.x[5] = width - 0.25 * cell;   // last column
    d.y[5] = d.y[4];
    d.x[6] = 0.99 * cell;           // near the first column's edge
    d.x[7] = width - 0.99 * cell;
    d.x[8] = 1e-300;                // denormal-ish, right of the seam
    d.x[9] = width * (1 - 1e-16);
    d.x[10] = 0.5 * r0;
    d.x[11] = width - 0.5 * r0;
    d.y[11] = d.y[10] + 0.1 * r0;
    for (std::size_t i = 0; i < 12; ++i) d.x[i] = std::min(std::max(d.x[i], 0.0), std::nextafter(width, 0.0));
  }
  return d;
}

void check_against_brute_force(const Discs& d0, double periodic_width, double skin, bool sort) {
  Discs d = d0;
  NeighbourList nl;
  nl.configure(periodic_width, skin, sort);
  nl.rebuild(d);
  const PairSet ref = brute_force(d0, periodic_width, skin);
  std::size_t dup = 0;
  const PairSet got = listed(nl, d, &dup);
  BOOST_TEST(dup == 0u);
  BOOST_TEST(got.size() == ref.size());
  BOOST_TEST(nl.pair_count() == ref.size());
  std::size_t missing = 0, extra = 0;
  for (const auto& p : ref) missing += got.count(p) ? 0 : 1;
  for (const auto& p : got) extra += ref.count(p) ? 0 : 1;
  BOOST_TEST(missing == 0u);
  BOOST_TEST(extra == 0u);
  BOOST_TEST(nl.history().size() == nl.pair_count());
}

}  // namespace

BOOST_AUTO_TEST_CASE(matches_brute_force_periodic) {
  const double r0 = 1e-4;
  for (std::uint32_t seed : {1u, 7u, 42u, 2024u}) {
    for (std::size_t n : {1u, 2u, 12u, 50u, 300u, 1000u, 2000u}) {
      // dense: solid fraction about 0.8 (overlaps allowed; the list does not care)
      const double area = static_cast<double>(n) * M_PI * r0 * r0 / 0.8;
      for (double aspect : {0.2, 1.0, 5.0}) {
        const double W = std::sqrt(area * aspect), H = area / W;
        const double skin = 0.3 * r0;
        if (4 * 1.5 * r0 > W) continue;
        BOOST_TEST_CONTEXT("seed " << seed << " n " << n << " W/H " << aspect) {
          const Discs d = make_packing(seed, n, W, H, r0, true);
          check_against_brute_force(d, W, skin, true);
          check_against_brute_force(d, W, skin, false);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(matches_brute_force_not_periodic) {
  const double r0 = 1e-4;
  for (std::uint32_t seed : {3u, 11u, 99u}) {
    for (std::size_t n : {1u, 2u, 12u, 100u, 700u, 2000u}) {
      const double area = static_cast<double>(n) * M_PI * r0 * r0 / 0.8;
      for (double aspect : {0.1, 1.0, 10.0}) {
        const double W = std::sqrt(area * aspect), H = area / W;
        BOOST_TEST_CONTEXT("seed " << seed << " n " << n << " W/H " << aspect) {
          const Discs d = make_packing(seed, n, W, H, r0, true);
          check_against_brute_force(d, 0.0, 0.2 * r0, true);
          check_against_brute_force(d, 0.0, 0.2 * r0, false);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(narrow_periodic_single_column) {
  // Widths of 2 to 3 cut-offs: the grid falls back to one column; and a width of just above 3.
  const double r0 = 1e-4;
  for (std::uint32_t seed : {5u, 6u, 8u}) {
    for (double w_cells : {2.0, 2.5, 2.99, 3.01, 3.5, 4.2}) {
      const double skin = 0.25 * r0, cell = 2 * 1.5 * r0 + skin;
      const double W = std::max(w_cells * cell, 4 * 1.5 * r0);
      for (std::size_t n : {12u, 80u, 400u}) {
        const double H = static_cast<double>(n) * M_PI * r0 * r0 / (0.8 * W);
        BOOST_TEST_CONTEXT("seed " << seed << " W/cell " << w_cells << " n " << n) {
          const Discs d = make_packing(seed, n, W, H, r0, true);
          check_against_brute_force(d, W, skin, true);
          check_against_brute_force(d, W, skin, false);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(seam_pair_is_found) {
  // Two discs touching across the seam only through the periodic image.
  Discs d;
  const double W = 1e-2, r = 1e-4;
  d.add(0.0, 0.5e-3, r, 2650, 1e-3);
  d.add(std::nextafter(W, 0.0), 0.5e-3, r, 2650, 1e-3);
  d.add(0.5 * W, 0.5e-3, r, 2650, 1e-3);
  NeighbourList nl;
  nl.configure(W, 0.1 * r, true);
  nl.rebuild(d);
  std::size_t dup = 0;
  const PairSet got = listed(nl, d, &dup);
  BOOST_TEST(got.size() == 1u);
  BOOST_TEST(got.count(key(0, 1)) == 1u);
  // not periodic: the same two discs are far apart
  Discs d2 = d;
  NeighbourList nl2;
  nl2.configure(0.0, 0.1 * r, true);
  nl2.rebuild(d2);
  BOOST_TEST(nl2.pair_count() == 0u);
}

BOOST_AUTO_TEST_CASE(far_away_disc_coarsens_grid_correctly) {
  // A disc that has flown far away makes the grid coarser (cells grow); the list must stay exact.
  const double r0 = 1e-4;
  for (std::uint32_t seed : {13u, 14u}) {
    Discs d = make_packing(seed, 500, 4e-3, 4e-3, r0, false);
    d.y[17] = 10.0;  // 10 m away
    d.x[18] = 5.0;
    check_against_brute_force(d, 0.0, 0.2 * r0, true);
    d.x[18] = 1e-3;
    check_against_brute_force(d, 4e-3, 0.2 * r0, true);
  }
}

BOOST_AUTO_TEST_CASE(resort_is_a_permutation) {
  const double r0 = 1e-4;
  for (std::uint32_t seed : {21u, 22u, 23u}) {
    for (double W : {0.0, 6e-3}) {
      const Discs before = make_packing(seed, 1500, 6e-3, 3e-3, r0, true);
      Discs d = before;
      NeighbourList nl;
      nl.configure(W, 0.2 * r0, true);
      const bool resorted = nl.rebuild(d);
      BOOST_TEST(resorted);
      const auto& order = nl.order();
      const auto& inv = nl.inverse_order();
      BOOST_REQUIRE_EQUAL(order.size(), before.size());
      BOOST_REQUIRE_EQUAL(inv.size(), before.size());
      std::vector<int> seen(before.size(), 0);
      std::size_t moved = 0;
      for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t o = static_cast<std::size_t>(order[k]);
        BOOST_REQUIRE(o < before.size());
        ++seen[o];
        BOOST_TEST(inv[o] == static_cast<std::int32_t>(k));
        BOOST_TEST(d.id[k] == before.id[o]);
        BOOST_TEST(d.x[k] == before.x[o]);  // bit for bit
        BOOST_TEST(d.y[k] == before.y[o]);
        BOOST_TEST(d.radius[k] == before.radius[o]);
        BOOST_TEST(d.mass[k] == before.mass[o]);
        BOOST_TEST(d.inv_inertia[k] == before.inv_inertia[o]);
        moved += o != k;
      }
      BOOST_TEST(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
      BOOST_TEST(moved > 0u);  // random input is not already in cell order
      // a second rebuild without motion keeps the order (identity permutation)
      const Discs sorted = d;
      nl.rebuild(d);
      for (std::size_t k = 0; k < d.size(); ++k) {
        BOOST_TEST(nl.order()[k] == static_cast<std::int32_t>(k));
        BOOST_TEST(d.id[k] == sorted.id[k]);
      }
    }
  }
}

namespace {
double code_of(std::int32_t a, std::int32_t b) {
  const auto p = key(a, b);
  return 1.0 + p.first * 4096.0 + p.second;  // unique per unordered pair, exactly representable
}

// Sets a unique history on every touching pair; returns the set of touching id pairs.
PairSet tag_touching(NeighbourList& nl, const Discs& d, double W) {
  PairSet touching;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::int32_t k = nl.start()[i]; k < nl.start()[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nl.partner()[static_cast<std::size_t>(k)]);
      const double dx = min_image(d.x[j] - d.x[i], W), dy = d.y[j] - d.y[i];
      const double rs = d.radius[i] + d.radius[j];
      if (dx * dx + dy * dy < rs * rs) {
        nl.history()[static_cast<std::size_t>(k)] = code_of(d.id[i], d.id[j]);
        touching.insert(key(d.id[i], d.id[j]));
      }
    }
  return touching;
}

void check_tags(const NeighbourList& nl, const Discs& d, const PairSet& touching) {
  PairSet found;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::int32_t k = nl.start()[i]; k < nl.start()[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nl.partner()[static_cast<std::size_t>(k)]);
      const double h = nl.history()[static_cast<std::size_t>(k)];
      if (h == 0.0) continue;
      BOOST_TEST(h == code_of(d.id[i], d.id[j]));
      found.insert(key(d.id[i], d.id[j]));
    }
  BOOST_TEST(found.size() == touching.size());
  BOOST_TEST((found == touching));
}
}  // namespace

BOOST_AUTO_TEST_CASE(history_survives_resorting_rebuild) {
  const double r0 = 1e-4;
  for (std::uint32_t seed : {31u, 32u}) {
    for (double W : {0.0, 5e-3}) {
      BOOST_TEST_CONTEXT("seed " << seed << " W " << W) {
        Discs d = make_packing(seed, 1200, 5e-3, 2.5e-3, r0, true);
        NeighbourList nl;
        // first build without sorting (discs in random order), then a re-sorting rebuild: a large permutation
        nl.configure(W, 0.2 * r0, false);
        BOOST_TEST(!nl.rebuild(d));
        const PairSet touching = tag_touching(nl, d, W);
        BOOST_REQUIRE(touching.size() > 100u);
        nl.configure(W, 0.2 * r0, true);
        BOOST_TEST(nl.rebuild(d));
        check_tags(nl, d, touching);

        // small motions (well inside skin / 2), then more re-sorting rebuilds
        std::mt19937 rng(seed + 1000);
        std::uniform_real_distribution<double> u(-0.01 * r0, 0.01 * r0);
        for (int round = 0; round < 3; ++round) {
          for (std::size_t i = 0; i < d.size(); ++i) {
            d.x[i] += u(rng);
            d.y[i] += u(rng);
            if (W > 0) d.x[i] = d.x[i] < 0 ? d.x[i] + W : (d.x[i] >= W ? d.x[i] - W : d.x[i]);
          }
          // relative motion stays below the skin: every tagged pair is still listed and keeps its tag
          nl.rebuild(d);
          check_tags(nl, d, touching);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(history_is_zero_for_new_pairs) {
  Discs d = make_packing(77, 300, 3e-3, 3e-3, 1e-4, false);
  NeighbourList nl;
  nl.configure(0.0, 2e-5, true);
  nl.rebuild(d);
  for (double h : nl.history()) BOOST_TEST(h == 0.0);
}
