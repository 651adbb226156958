#define BOOST_TEST_MODULE glue_touching
// glue = "touching" takes a disc as touching the wall as [[bond]] takes two discs (scene/touching.hpp):
// an overlap or a gap of at most 1e-6 of the radius. A disc placed exactly on the wall is glued (it
// was not when glue needed a strictly positive overlap); one 2e-6 of its radius away is not, and a
// rule that glues nothing is refused (tests/bad_input/glue_touches_nothing.toml).
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/input_error.hpp"
#include "scene/scene.hpp"
#include "sim/build_simulation.hpp"

using namespace dem2d;
namespace fs = std::filesystem;

namespace {
// Two discs of radius 1 mm under a lid at y = 2 mm: disc 0 at y = 1 mm (touching exactly), disc 1
// with its top `gap2` below the lid.
std::string scene_file(double gap2) {
  const fs::path p = fs::temp_directory_path() / ("dem2d_test_glue_touching_" + std::to_string(::getpid()) + ".toml");
  std::ofstream f(p);
  f.precision(17);
  f << "[time]\ndt_fraction = 0.1\nduration_s = 1e-3\n"
    << "[material]\ndensity_kg_m3 = 2500.0\nthickness_m = 1e-3\nkn_N_m = 1e5\nkt_N_m = 1e5\nfriction = 0.5\ndamping_ratio = 0.1\n"
    << "[[disc]]\nx_m = 0.0\ny_m = 1e-3\nradius_m = 1e-3\n"
    << "[[disc]]\nx_m = 5e-3\ny_m = " << 1e-3 - gap2 << "\nradius_m = 1e-3\n"
    << "[[wall]]\nname = \"lid\"\npoint_m = [0.0, 2e-3]\nnormal = [0.0, -1.0]\nglue = \"touching\"\n";
  return p.string();
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_disc_placed_on_the_wall_is_glued) {
  const std::string path = scene_file(0.0);
  const Simulation sim = build_simulation(load_scene(path));
  fs::remove(path);
  BOOST_TEST(sim.walls[0].glued_ids.size() == 2u);
}

BOOST_AUTO_TEST_CASE(the_tolerance_is_that_of_bonds) {
  const std::string path = scene_file(2e-9);  // 2e-6 of the radius: beyond the tolerance
  const Simulation sim = build_simulation(load_scene(path));
  fs::remove(path);
  BOOST_TEST(sim.walls[0].glued_ids.size() == 1u);
  BOOST_TEST(sim.walls[0].glued_ids[0] == 0);
}
