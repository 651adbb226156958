#define BOOST_TEST_MODULE scene_loader
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/time_step.hpp"
#include "io/disc_state_csv.hpp"
#include "snapshot/disc_rows.hpp"
#include "io/input_error.hpp"
#include "scene/scene.hpp"
#include "scene/step_presets.hpp"
#include "sim/build_simulation.hpp"

using namespace dem2d;
namespace fs = std::filesystem;
namespace tt = boost::test_tools;

namespace {

// One temporary folder for the whole module.
struct TempDir {
  fs::path dir;
  TempDir() {
    dir = fs::temp_directory_path() / ("dem2d_test_scene_loader_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};
TempDir& temp() {
  static TempDir t;
  return t;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp().dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// 1-based line of the first line containing `needle`.
long line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string l;
  long n = 0;
  while (std::getline(in, l)) {
    ++n;
    if (l.find(needle) != std::string::npos) return n;
  }
  BOOST_FAIL("needle not in text: " + needle);
  return -1;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  BOOST_REQUIRE_MESSAGE(p != std::string::npos, "not in the scene: " + from);
  return text.replace(p, from.size(), to);
}

const std::string kBase =
    "# a small valid scene\n"
    "[time]\n"
    "dt_fraction = 0.1\n"
    "duration_s = 1e-3\n"
    "\n"
    "[material]\n"
    "density_kg_m3 = 2650.0\n"
    "thickness_m = 1e-3\n"
    "kn_N_m = 1.2e6\n"
    "kt_N_m = 1.0e6\n"
    "friction = 0.4\n"
    "damping_ratio = 0.1\n"
    "\n"
    "[[disc]]\n"
    "x_m = 0.0\n"
    "y_m = 2.0e-4\n"
    "radius_m = 1.5e-4\n"
    "\n"
    "[[disc]]\n"
    "x_m = 5.0e-4\n"
    "y_m = 2.0e-4\n"
    "radius_m = 1.0e-4\n"
    "vx_m_s = -0.1\n"
    "\n"
    "[[wall]]\n"
    "name = \"floor\"\n"
    "point_m = [0.0, 0.0]\n"
    "normal = [0.0, 1.0]\n";

// Loads `text` (written to `name`) and requires an InputError naming the file, the line and the key,
// with `reason` in its message.
void expect_refusal(const std::string& name, const std::string& text, long line, const std::string& key,
                    const std::string& reason) {
  const std::string path = write(name, text);
  bool thrown = false;
  try {
    load_scene(path);
  } catch (const InputError& e) {
    thrown = true;
    const std::string what = e.what();
    BOOST_TEST_CONTEXT(name << ": " << what) {
      BOOST_TEST(e.file() == path);
      BOOST_TEST(e.line() == line);
      BOOST_TEST(e.key() == key);
      BOOST_TEST(what.find(reason) != std::string::npos);
      BOOST_TEST(what.find(path) == 0u);  // the message starts with the file
      if (line > 0) BOOST_TEST(what.find(path + ":" + std::to_string(line) + ":") == 0u);
      if (!key.empty()) BOOST_TEST(what.find("key '" + key + "'") != std::string::npos);
    }
  }
  BOOST_TEST(thrown, name << " was not refused with an InputError");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(valid)

BOOST_AUTO_TEST_CASE(base_scene_loads_with_the_documented_defaults) {
  const std::string path = write("base.toml", kBase);
  const Scene s = load_scene(path);
  BOOST_TEST(s.file == path);
  BOOST_TEST(s.name == "base");  // no [scene]: the file stem
  // [time]
  BOOST_TEST(s.dt_fraction == 0.1);
  BOOST_TEST(s.dt_given == 0.0);
  BOOST_TEST(!s.allow_unstable_dt);
  BOOST_TEST(s.duration == 1e-3);
  // [domain] absent: not periodic, no gravity
  BOOST_TEST(s.settings.periodic_width == 0.0);
  BOOST_TEST(s.settings.gx == 0.0);
  BOOST_TEST(s.settings.gy == 0.0);
  // [material]
  BOOST_TEST(s.density == 2650.0);
  BOOST_TEST(s.settings.thickness == 1e-3);
  BOOST_TEST(linear_law(s.settings.disc_law).kn == 1.2e6);
  BOOST_TEST(linear_law(s.settings.disc_law).kt == 1.0e6);
  BOOST_TEST(linear_law(s.settings.disc_law).mu == 0.4);
  BOOST_TEST(linear_law(s.settings.disc_law).zeta_n == 0.1);
  BOOST_TEST(linear_law(s.settings.disc_law).zeta_t == 0.1);  // tangential_damping_ratio defaults to damping_ratio
  // discs
  BOOST_REQUIRE_EQUAL(s.discs.size(), 2u);
  BOOST_TEST(s.discs[0].x == 0.0);
  BOOST_TEST(s.discs[0].y == 2.0e-4);
  BOOST_TEST(s.discs[0].radius == 1.5e-4);
  BOOST_TEST(s.discs[0].vx == 0.0);
  BOOST_TEST(s.discs[0].vy == 0.0);
  BOOST_TEST(s.discs[0].omega == 0.0);
  BOOST_TEST(s.discs[0].theta == 0.0);
  BOOST_TEST(s.discs[0].cluster == -1);
  BOOST_TEST(s.discs[0].sliding_work == 0.0);
  BOOST_TEST(s.discs[0].x_image == 0);
  BOOST_TEST(s.discs[1].vx == -0.1);
  // wall: flat, velocity-controlled at rest, law from [material], no glue
  BOOST_REQUIRE_EQUAL(s.walls.size(), 1u);
  const Wall& w = s.walls[0];
  BOOST_TEST(w.name == "floor");
  BOOST_TEST((w.shape == WallShape::flat));
  BOOST_TEST((w.motion == WallMotion::velocity));
  BOOST_TEST(w.vx == 0.0);
  BOOST_TEST(w.vy == 0.0);
  BOOST_TEST(w.nx == 0.0);
  BOOST_TEST(w.ny == 1.0);
  BOOST_TEST(linear_law(w.law).kn == linear_law(s.settings.disc_law).kn);
  BOOST_TEST(linear_law(w.law).kt == linear_law(s.settings.disc_law).kt);
  BOOST_TEST(linear_law(w.law).mu == linear_law(s.settings.disc_law).mu);
  BOOST_TEST(linear_law(w.law).zeta_n == linear_law(s.settings.disc_law).zeta_n);
  BOOST_TEST(linear_law(w.law).zeta_t == linear_law(s.settings.disc_law).zeta_t);
  BOOST_TEST(!w.glue_touching);
  // no bonds; bond law defaults to the material
  BOOST_TEST(s.bonds.empty());
  BOOST_TEST(s.bond_law.kn == linear_law(s.settings.disc_law).kn);
  // [checks], [neighbours], [output] defaults
  BOOST_TEST(s.settings.max_overlap_fraction == 0.5);
  BOOST_TEST(s.settings.max_energy_growth == 100.0);
  BOOST_TEST(s.settings.energy_check_interval == 1000);
  BOOST_TEST(s.settings.skin == 0.5 * 1.0e-4);  // half the smallest radius
  BOOST_TEST(s.settings.sort_discs);
  BOOST_TEST(s.vtk_interval == 0);
  BOOST_TEST(s.state_times.empty());
  // derived time step: the lightest disc with the disc law and with the wall's law
  const double m_min = 2650.0 * M_PI * 1e-8 * 1e-3;
  const double crit = std::min(contact_critical_step(1.2e6, 1.0e6, 0.1, 0.1, 1 / m_min, 1 / m_min),
                               contact_critical_step(1.2e6, 1.0e6, 0.1, 0.1, 1 / m_min, 0.0));
  BOOST_TEST(s.dt_crit == crit, tt::tolerance(1e-14));
  BOOST_TEST(s.settings.dt == 0.1 * s.dt_crit, tt::tolerance(1e-14));
  BOOST_TEST(s.steps == static_cast<long>(std::ceil(s.duration / s.settings.dt - 1e-9)));
  BOOST_TEST(s.output_interval == std::max(1L, s.steps / 1000));
}

// [time] preset names a dt_fraction (scene/step_presets.hpp); each gives the same step as that fraction
BOOST_AUTO_TEST_CASE(time_preset_gives_its_dt_fraction) {
  const Scene explicit_step = load_scene(write("fraction.toml", replace(kBase, "dt_fraction = 0.1\n", "dt_fraction = 0.02\n")));
  const Scene preset = load_scene(write("preset.toml", replace(kBase, "dt_fraction = 0.1\n", "preset = \"reference\"\n")));
  BOOST_TEST(preset.dt_fraction == 0.02);
  BOOST_TEST(preset.settings.dt == explicit_step.settings.dt);
  for (const StepPreset& p : kStepPresets) {
    const Scene s = load_scene(write("each.toml", replace(kBase, "dt_fraction = 0.1\n", std::string("preset = \"") + p.name + "\"\n")));
    BOOST_TEST(s.dt_fraction == p.dt_fraction, p.name);
  }
}

BOOST_AUTO_TEST_CASE(optional_tables_are_read) {
  std::string t = kBase;
  t = replace(t, "[time]\n", "[scene]\nname = \"named\"\ndescription = \"x\"\n\n[time]\n");
  t += "\n[domain]\ngravity_m_s2 = [0.5, -9.81]\n"
       "\n[checks]\nmax_overlap_fraction = 0.25\nenergy_check_interval_steps = 0\n"
       "\n[neighbours]\nskin_m = 3e-5\nsort_discs = false\n"
       "\n[output]\ninterval_steps = 7\nstate_times_s = [0.0, 5e-4]\n";
  t = replace(t, "damping_ratio = 0.1\n", "damping_ratio = 0.1\ntangential_damping_ratio = 0.3\n");
  const Scene s = load_scene(write("optional.toml", t));
  BOOST_TEST(s.name == "named");
  BOOST_TEST(s.settings.gx == 0.5);
  BOOST_TEST(s.settings.gy == -9.81);
  BOOST_TEST(s.settings.max_overlap_fraction == 0.25);
  BOOST_TEST(s.settings.energy_check_interval == 0);
  BOOST_TEST(s.settings.skin == 3e-5);
  BOOST_TEST(!s.settings.sort_discs);
  BOOST_TEST(s.output_interval == 7);
  BOOST_TEST(s.state_times.size() == 2u);
  BOOST_TEST(linear_law(s.settings.disc_law).zeta_t == 0.3);
  BOOST_TEST(linear_law(s.walls[0].law).zeta_t == 0.3);  // the wall inherits the material's tangential ratio
}

BOOST_AUTO_TEST_CASE(integers_accepted_for_numbers_and_normal_normalised) {
  std::string t = replace(kBase, "thickness_m = 1e-3", "thickness_m = 1");
  t = replace(t, "normal = [0.0, 1.0]", "normal = [0, 2]");
  const Scene s = load_scene(write("integers.toml", t));
  BOOST_TEST(s.settings.thickness == 1.0);
  BOOST_TEST(s.walls[0].ny == 1.0);
}

BOOST_AUTO_TEST_CASE(shipped_example_scenes_load) {
  const fs::path dir = fs::path(DEM2D_SOURCE_DIR) / "validation" / "analytic" / "scenes";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    BOOST_TEST_CONTEXT(e.path().string()) {
      BOOST_CHECK_NO_THROW(load_scene(e.path().string()));
    }
    ++n;
  }
  BOOST_TEST(n > 0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(refusals)

BOOST_AUTO_TEST_CASE(unknown_key) {
  const std::string t = replace(kBase, "friction = 0.4\n", "friction = 0.4\ncolour = \"red\"\n");
  expect_refusal("unknown.toml", t, line_of(t, "colour"), "material.colour", "unknown key");
}

BOOST_AUTO_TEST_CASE(unknown_top_level_table) {
  const std::string t = kBase + "\n[solver]\nthreads = 4\n";
  expect_refusal("unknown_table.toml", t, line_of(t, "[solver]"), "solver", "unknown key");
}

BOOST_AUTO_TEST_CASE(misspelt_key_gets_a_suggestion) {
  {
    const std::string t = kBase + "frction = 0.2\n";  // in the [[wall]] table
    expect_refusal("misspelt_wall.toml", t, line_of(t, "frction"), "wall[0].frction", "did you mean 'friction'?");
  }
  {
    const std::string t = replace(kBase, "damping_ratio = 0.1\n", "damping_ratio = 0.1\ntangential_damping_ratoi = 0.2\n");
    expect_refusal("misspelt_material.toml", t, line_of(t, "ratoi"), "material.tangential_damping_ratoi",
                   "did you mean 'tangential_damping_ratio'?");
  }
  {
    const std::string t = kBase + "\n[ouput]\ninterval_steps = 3\n";
    expect_refusal("misspelt_table.toml", t, line_of(t, "[ouput]"), "ouput", "did you mean 'output'?");
  }
  {
    // a misspelt required key: the misspelling is named, on its line, with the required key
    const std::string t = replace(kBase, "friction = 0.4", "frction = 0.4");
    expect_refusal("misspelt_required.toml", t, line_of(t, "frction"), "material.frction", "did you mean 'friction'?");
  }
}

BOOST_AUTO_TEST_CASE(wrong_types) {
  {
    const std::string t = replace(kBase, "density_kg_m3 = 2650.0", "density_kg_m3 = \"heavy\"");
    expect_refusal("type_string.toml", t, line_of(t, "density_kg_m3"), "material.density_kg_m3", "must be a number, not a string");
  }
  {
    const std::string t = replace(kBase, "radius_m = 1.0e-4", "radius_m = true");
    expect_refusal("type_bool.toml", t, line_of(t, "radius_m = true"), "disc[1].radius_m", "must be a number, not a boolean");
  }
  {
    const std::string t = replace(kBase, "duration_s = 1e-3", "duration_s = 1e-3\nallow_unstable_dt = 1");
    expect_refusal("type_int_for_bool.toml", t, line_of(t, "allow_unstable_dt"), "time.allow_unstable_dt", "must be true or false");
  }
  {
    const std::string t = kBase + "\n[output]\ninterval_steps = 1.5\n";
    expect_refusal("type_float_for_int.toml", t, line_of(t, "interval_steps"), "output.interval_steps", "must be an integer");
  }
  {
    const std::string t = replace(kBase, "point_m = [0.0, 0.0]", "point_m = [0.0, 0.0, 1.0]");
    expect_refusal("type_pair.toml", t, line_of(t, "point_m"), "wall[0].point_m", "array of two numbers");
  }
}

BOOST_AUTO_TEST_CASE(missing_required_keys) {
  {
    const std::string t = replace(kBase, "duration_s = 1e-3\n", "");
    expect_refusal("missing_duration.toml", t, line_of(t, "[time]"), "time.duration_s", "is required");
  }
  {
    const std::string t = replace(kBase, "radius_m = 1.5e-4\n", "");
    expect_refusal("missing_radius.toml", t, line_of(t, "[[disc]]"), "disc[0].radius_m", "is required");
  }
  {
    const std::string t = replace(kBase, "name = \"floor\"\n", "");
    expect_refusal("missing_name.toml", t, line_of(t, "[[wall]]"), "wall[0].name", "is required");
  }
  {
    // a missing top-level table names no line
    const std::string t = replace(replace(replace(replace(replace(replace(replace(kBase, "[material]\n", ""),
        "density_kg_m3 = 2650.0\n", ""), "thickness_m = 1e-3\n", ""), "kn_N_m = 1.2e6\n", ""),
        "kt_N_m = 1.0e6\n", ""), "friction = 0.4\n", ""), "damping_ratio = 0.1\n", "");
    expect_refusal("missing_material.toml", t, 0, "material", "[material] table is required");
  }
}

BOOST_AUTO_TEST_CASE(negative_stiffness) {
  {
    const std::string t = replace(kBase, "kn_N_m = 1.2e6", "kn_N_m = -1.2e6");
    expect_refusal("neg_kn.toml", t, line_of(t, "kn_N_m"), "material.kn_N_m", "outside the allowed range (0, inf]");
  }
  {
    const std::string t = replace(kBase, "kt_N_m = 1.0e6", "kt_N_m = 0");
    expect_refusal("zero_kt.toml", t, line_of(t, "kt_N_m"), "material.kt_N_m", "outside the allowed range");
  }
  {
    const std::string t = kBase + "kn_N_m = -5.0\n";  // the wall's own stiffness
    expect_refusal("neg_wall_kn.toml", t, line_of(t, "kn_N_m = -5.0"), "wall[0].kn_N_m", "outside the allowed range");
  }
}

BOOST_AUTO_TEST_CASE(negative_friction) {
  const std::string t = replace(kBase, "friction = 0.4", "friction = -0.1");
  expect_refusal("neg_mu.toml", t, line_of(t, "friction"), "material.friction", "-0.1 is outside the allowed range [0, inf]");
  // mu = 0 is allowed
  BOOST_CHECK_NO_THROW(load_scene(write("mu_zero.toml", replace(kBase, "friction = 0.4", "friction = 0"))));
}

BOOST_AUTO_TEST_CASE(damping_ratio_above_one) {
  {
    const std::string t = replace(kBase, "damping_ratio = 0.1", "damping_ratio = 1.5");
    expect_refusal("zeta_big.toml", t, line_of(t, "damping_ratio"), "material.damping_ratio", "outside the allowed range [0, 1]");
  }
  {
    const std::string t = kBase + "tangential_damping_ratio = 1.01\n";
    expect_refusal("zeta_t_wall_big.toml", t, line_of(t, "1.01"), "wall[0].tangential_damping_ratio", "outside the allowed range [0, 1]");
  }
  BOOST_CHECK_NO_THROW(load_scene(write("zeta_one.toml", replace(kBase, "damping_ratio = 0.1", "damping_ratio = 1.0"))));
}

BOOST_AUTO_TEST_CASE(both_dt_s_and_dt_fraction) {
  const std::string t = replace(kBase, "dt_fraction = 0.1\n", "dt_fraction = 0.1\ndt_s = 1e-8\n");
  expect_refusal("dt_both.toml", t, line_of(t, "dt_s"), "time.dt_s", "give exactly one");
  const std::string none = replace(kBase, "dt_fraction = 0.1\n", "");
  expect_refusal("dt_none.toml", none, line_of(none, "[time]"), "time.dt_fraction", "give exactly one");
}

BOOST_AUTO_TEST_CASE(dt_s_above_the_critical_step) {
  const Scene ok = load_scene(write("crit.toml", kBase));
  const double crit = ok.dt_crit;
  std::ostringstream above, below;
  above.precision(17);
  below.precision(17);
  above << "dt_s = " << 1.01 * crit << "\n";
  below << "dt_s = " << 0.99 * crit << "\n";
  const std::string t = replace(kBase, "dt_fraction = 0.1\n", above.str());
  // the refusal names the dt_s line and the key time.dt_s
  expect_refusal("dt_above.toml", t, line_of(t, "dt_s"), "time.dt_s", "above the critical step");
  // accepted with allow_unstable_dt = true, and used as given
  const std::string allowed = replace(t, above.str(), above.str() + "allow_unstable_dt = true\n");
  const Scene s = load_scene(write("dt_above_allowed.toml", allowed));
  BOOST_TEST(s.allow_unstable_dt);
  BOOST_TEST(s.settings.dt == 1.01 * crit, tt::tolerance(1e-15));
  BOOST_TEST(s.dt_crit == crit, tt::tolerance(1e-15));
  // below the critical step: fine without the flag
  const Scene b = load_scene(write("dt_below.toml", replace(kBase, "dt_fraction = 0.1\n", below.str())));
  BOOST_TEST(b.settings.dt == 0.99 * crit, tt::tolerance(1e-15));
  BOOST_TEST(b.dt_fraction == 0.0);
}

BOOST_AUTO_TEST_CASE(sawtooth_period_must_divide_the_width) {
  const std::string saw =
      "[domain]\n"
      "periodic_width_m = 15.0e-3\n"
      "\n"
      "[[wall]]\n"
      "name = \"saw\"\n"
      "shape = \"sawtooth\"\n"
      "base_y_m = -1.0e-3\n"
      "tooth_period_m = 0.9e-3\n"
      "face_angle_deg = 45.0\n";
  const std::string t = kBase + "\n" + saw;
  expect_refusal("saw_bad.toml", t, line_of(t, "tooth_period_m"), "wall[1].tooth_period_m", "not a whole number");
  // the message suggests the two nearest whole-number periods
  try {
    load_scene(write("saw_bad2.toml", t));
  } catch (const InputError& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("0.0009375 (16 teeth)") != std::string::npos, what);
    BOOST_TEST(what.find("0.000882353 (17 teeth)") != std::string::npos, what);
  }
  // a period that divides the width is accepted: P = W / teeth exactly
  const Scene s = load_scene(write("saw_ok.toml", replace(t, "tooth_period_m = 0.9e-3", "tooth_period_m = 0.9375e-3")));
  BOOST_REQUIRE_EQUAL(s.walls.size(), 2u);
  const Wall& w = s.walls[1];
  BOOST_TEST((w.shape == WallShape::sawtooth));
  BOOST_TEST(w.teeth == 16);
  BOOST_TEST(w.period == 15.0e-3 / 16);
  BOOST_TEST(w.height == 0.5 * w.period * std::tan(M_PI / 4), tt::tolerance(1e-14));
  BOOST_TEST(w.oy == -1.0e-3);
  BOOST_TEST(w.ny == 1.0);
  // without a periodic domain: refused
  const std::string np = kBase + "\n" + replace(saw, "[domain]\nperiodic_width_m = 15.0e-3\n", "");
  expect_refusal("saw_not_periodic.toml", np, line_of(np, "shape = \"sawtooth\""), "wall[1].shape", "needs a periodic domain");
}

BOOST_AUTO_TEST_CASE(overlapping_initial_discs) {
  // disc 1 moved onto disc 0: overlap 0.2 mm, more than half the smaller radius (0.1 mm)
  const std::string t = replace(kBase, "x_m = 5.0e-4", "x_m = 0.5e-4");
  // the geometry checks name the file, the line of the disc's [[disc]] table and the disc
  expect_refusal("overlap.toml", t, line_of(t, "[[disc]]"), "disc 0", "overlap by");
  // a small overlap (within max_overlap_fraction) is accepted
  BOOST_CHECK_NO_THROW(load_scene(write("overlap_small.toml", replace(kBase, "x_m = 5.0e-4", "x_m = 2.45e-4"))));
  // coincident centres
  const std::string c = replace(kBase, "x_m = 5.0e-4\ny_m = 2.0e-4", "x_m = 0.0\ny_m = 2.0e-4");
  expect_refusal("coincident.toml", c, line_of(c, "[[disc]]"), "disc 0", "coincident centres");
  // overlapping discs from a [discs_file]: the CSV and the row are named (its rows are discs 2, 3)
  const std::string csv = write("overlap.csv",
                                "# dem2d disc state\n"
                                "id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image\n"
                                "0,0.002,0.0003,0,0,0,0,0.0001,-1,0,0\n"
                                "1,0.00205,0.0003,0,0,0,0,0.0001,-1,0,0\n");
  const std::string path = write("overlap_file.toml", replace(kBase, "[[wall]]", "[discs_file]\npath = \"overlap.csv\"\n\n[[wall]]"));
  try {
    load_scene(path);
    BOOST_FAIL("not refused");
  } catch (const InputError& e) {
    BOOST_TEST(e.file() == csv);
    BOOST_TEST(e.line() == 3);
    BOOST_TEST(e.key() == "disc 2");
    BOOST_TEST(std::string(e.what()).find("overlap by") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(disc_state_round_trip)

BOOST_AUTO_TEST_CASE(state_csv_reads_back_bit_for_bit) {
  // A run: discs thrown onto a floor, long enough for every coordinate to be an arbitrary double.
  std::string t = kBase + "\n[domain]\ngravity_m_s2 = [0.0, -9.81]\n";
  for (int k = 0; k < 8; ++k) {
    std::ostringstream d;
    d.precision(17);
    d << "\n[[disc]]\nx_m = " << 1.0e-3 + k * 3.1e-4 << "\ny_m = " << 4e-4 + 1e-5 * k << "\nradius_m = "
      << 1.0e-4 + 1e-6 * k << "\nvx_m_s = " << 0.01 * (k - 4) << "\nomega_rad_s = " << 3.0 * k << "\n";
    t = replace(t, "\n[[wall]]", d.str() + "\n[[wall]]");
  }
  const Scene scene = load_scene(write("run.toml", t));
  Simulation sim = build_simulation(scene);
  BOOST_REQUIRE(sim.advance(1234));
  sim.observe();
  const std::string csv = disc_state_csv(disc_rows(sim), sim.ledger.sliding_work, {{"time_s", "0.0123"}, {"step", "1234"}});
  write("state.csv", csv);
  const std::string t2 = replace(kBase, "[[disc]]\nx_m = 0.0\ny_m = 2.0e-4\nradius_m = 1.5e-4\n\n"
                                        "[[disc]]\nx_m = 5.0e-4\ny_m = 2.0e-4\nradius_m = 1.0e-4\nvx_m_s = -0.1\n",
                                 "[discs_file]\npath = \"state.csv\"\n");
  const Scene back = load_scene(write("from_state.toml", t2));
  BOOST_REQUIRE_EQUAL(back.discs.size(), sim.discs.size());
  std::size_t differ = 0;
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (std::size_t id = 0; id < back.discs.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(sim.index_of_id()[id]);
    const DiscSpec& d = back.discs[id];
    differ += !(same(d.x, sim.discs.x[i]) && same(d.y, sim.discs.y[i]) && same(d.theta, sim.discs.theta[i]) &&
                same(d.radius, sim.discs.radius[i]) && same(d.vx, sim.vx_now(i)) && same(d.vy, sim.vy_now(i)) &&
                same(d.omega, sim.omega_now(i)) && same(d.sliding_work, sim.discs.sliding_work[i]) &&
                d.cluster == sim.discs.cluster[i] && d.x_image == sim.discs.x_image[i]);
  }
  BOOST_TEST(differ == 0u);
  // the run moved the discs (the test compares non-trivial values)
  BOOST_TEST(back.discs[2].y != 4e-4);
}

BOOST_AUTO_TEST_CASE(discs_file_after_disc_tables_and_errors_name_the_csv) {
  write("two.csv",
        "# dem2d disc state\n"
        "id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image\n"
        "0,0.002,0.0003,0,0,0,0,0.0001,-1,0,0\n"
        "1,0.0025,0.0003,0,0.01,0,0,0.0001,-1,0,0\n");
  const std::string t = replace(kBase, "[[wall]]", "[discs_file]\npath = \"two.csv\"\n\n[[wall]]");
  const Scene s = load_scene(write("mixed.toml", t));
  BOOST_REQUIRE_EQUAL(s.discs.size(), 4u);  // [[disc]] tables first, then the file's rows
  BOOST_TEST(s.discs[2].x == 0.002);
  BOOST_TEST(s.discs[3].vx == 0.01);
  // a bad row: the InputError names the CSV, its line and the column
  const std::string bad = write("bad.csv",
                                "id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image\n"
                                "0,0.002,abc,0,0,0,0,0.0001,-1,0,0\n");
  try {
    load_scene(write("bad_state.toml", replace(t, "two.csv", "bad.csv")));
    BOOST_FAIL("not refused");
  } catch (const InputError& e) {
    BOOST_TEST(e.file() == bad);
    BOOST_TEST(e.line() == 2);
    BOOST_TEST(e.key() == "y");
  }
}

BOOST_AUTO_TEST_SUITE_END()
