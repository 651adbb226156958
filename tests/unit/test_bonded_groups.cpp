#define BOOST_TEST_MODULE bonded_groups
// A [[bond]] group: only its bonded pairs skip the contact law (contact/bonded_pairs.hpp); two discs
// of the group that no bond joins touch through an ordinary contact. Three discs of radius r in an
// equilateral triangle, A-B and A-X bonded, X moving towards B: X and B must come into contact with
// a normal force (before, the whole group was one cluster without contacts inside it).
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene.hpp"
#include "sim/build_simulation.hpp"

using namespace dem2d;
namespace fs = std::filesystem;

namespace {
std::string scene_file(bool bond_xb) {
  const fs::path p = fs::temp_directory_path() / ("dem2d_test_bonded_groups_" + std::to_string(::getpid()) + (bond_xb ? "_xb" : "") + ".toml");
  const double r = 1e-3, h = std::sqrt(3.0) * r;
  std::ofstream f(p);
  f.precision(17);
  f << "[time]\ndt_fraction = 0.1\nduration_s = 1e-3\n"
    << "[material]\ndensity_kg_m3 = 2500.0\nthickness_m = 1e-3\nkn_N_m = 1e5\nkt_N_m = 1e5\nfriction = 0.5\ndamping_ratio = 0.0\n"
    << "[[disc]]\nx_m = 0.0\ny_m = 0.0\nradius_m = " << r << "\n"          // A
    << "[[disc]]\nx_m = " << 2 * r << "\ny_m = 0.0\nradius_m = " << r << "\n"  // B
    // X, touching A and B, moving towards B's centre at 0.05 m/s
    << "[[disc]]\nx_m = " << r << "\ny_m = " << h << "\nradius_m = " << r << "\nvx_m_s = 0.025\nvy_m_s = " << -0.05 * std::sqrt(3.0) / 2 << "\n"
    << "[[bond]]\ndiscs = [0, 1]\n[[bond]]\ndiscs = [0, 2]\n";
  if (bond_xb) f << "[[bond]]\ndiscs = [1, 2]\n";
  return p.string();
}

// The largest normal force of a disc-disc contact row between discs a and b over `steps` steps.
double max_contact_force(Simulation& sim, int a, int b, int steps) {
  double fmax = 0;
  for (int k = 0; k < steps; ++k) {
    sim.advance(1);
    sim.observe();
    for (const ContactRow& r : sim.contacts().rows)
      if (r.kind == "contact" && std::min(r.id_i, r.id_j) == std::min(a, b) && std::max(r.id_i, r.id_j) == std::max(a, b)) fmax = std::max(fmax, r.fn);
  }
  return fmax;
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_non_bonded_disc_of_a_group_touches_through_a_contact) {
  const std::string path = scene_file(false);
  Simulation sim = build_simulation(load_scene(path));
  fs::remove(path);
  BOOST_TEST(sim.discs.cluster[0] == sim.discs.cluster[1]);  // one bonded group
  // within 200 steps X moves into B (its speed times the step is about 1e-7 m per step)
  const double f = max_contact_force(sim, 1, 2, 200);
  BOOST_TEST(f > 1e-3);
  for (const ContactRow& r : sim.contacts().rows)  // the bonded pairs are bonds, never contacts
    BOOST_TEST(!(r.kind == "contact" && (std::min(r.id_i, r.id_j) == 0)));
}

BOOST_AUTO_TEST_CASE(a_bonded_pair_is_held_by_its_bond_alone) {
  const std::string path = scene_file(true);
  Simulation sim = build_simulation(load_scene(path));
  fs::remove(path);
  BOOST_TEST(max_contact_force(sim, 1, 2, 200) == 0.0);
  std::size_t bonds = 0;
  for (const ContactRow& r : sim.contacts().rows) bonds += r.kind == "bond";
  BOOST_TEST(bonds == 3u);
}
