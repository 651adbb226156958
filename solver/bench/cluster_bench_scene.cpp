#include "bench/cluster_bench_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "io/text_file.hpp"
#include "scene/scene.hpp"
#include "sim/build_simulation.hpp"
#include "run/run_to_folder.hpp"

namespace dem2d::bench {

namespace {
// validation/shear/make_scenes.py, profile paper (reference_data/paper_parameters.csv)
constexpr double kWidth = 0.015;              // m
constexpr double kLoad = 33.3;                // N on the 15 mm width
constexpr double kSingleRadius = 0.15e-3 * 2; // m: Single disc radius 0.15 mm x size scale 2
constexpr double kDensity = 2650, kThickness = 1e-3;
constexpr int kTeeth = 8;                     // round(15 mm / 3D), D = 0.6 mm
constexpr double kRegionTop500 = 0.022;       // m: the region of 500 grains (make_scenes.py: 0.028)

double tooth_height() { return 0.5 * kWidth / kTeeth * std::tan(45.0 * M_PI / 180.0); }

// The region's top for `grains` grains: the area per grain of 500 grains below kRegionTop500, plus up
// to 1 mm of room for fewer grains (random placement fills a shallow region less densely).
double region_top(int grains) {
  const double y0 = tooth_height() + 1e-5, f = grains / 500.0;
  return y0 + (kRegionTop500 - y0) * f + 1e-3 * std::max(0.0, 1.0 - f);
}

// The shortest of 15 or 17 significant digits that reads back as v.
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", v);
  if (std::strtod(b, nullptr) != v) std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string common(const char* name, double dt_fraction, double duration, double friction) {
  return "[scene]\nname = \"" + std::string(name) + "\"\n\n[time]\ndt_fraction = " + num(dt_fraction) + "\nduration_s = " + num(duration) +
         "\n\n[domain]\nperiodic_width_m = " + num(kWidth) + "\ngravity_m_s2 = [0.0, -9.81]\n\n[material]\ndensity_kg_m3 = " + num(kDensity) +
         "\nthickness_m = " + num(kThickness) + "\nkn_N_m = 1.2e6\nkt_N_m = 1.2e6\nfriction = " + num(friction) + "\ndamping_ratio = 0.1\n";
}

std::string floor_wall(double velocity) {
  return "\n[[wall]]\nname = \"floor\"\nshape = \"sawtooth\"\nbase_y_m = 0.0\ntooth_period_m = " + num(kWidth / kTeeth) +
         "\nface_angle_deg = 45.0\nvelocity_m_s = [" + num(velocity) + ", 0.0]\n";
}
}  // namespace

std::string cluster_bench_prep_toml(const ClusterBenchSpec& spec) {
  const double top = region_top(spec.grains);
  return common("bench_clusters-C5A_prep", 0.2, 5e-3, 0.0) + "\n[[sample]]\ngrains = \"C5A\"\ncount = " + std::to_string(spec.grains) +
         "\nregion_m = [0.0, " + num(tooth_height() + 1e-5) + ", " + num(kWidth) + ", " + num(top) + "]\nseed = 19\nsize_scale = 2.0\n" +
         floor_wall(0.0) + "\n[[wall]]\nname = \"top\"\npoint_m = [0.0, " + num(top + 1e-5) +
         "]\nnormal = [0.0, -1.0]\nmotion = \"servo\"\nload_N = [0.0, " + num(-kLoad) + "]\nservo_max_speed_m_s = 3.0\n";
}

std::string cluster_bench_shear_toml(const ClusterBenchSpec& spec, const std::string& prep_dir) {
  const double mass = spec.grains * kDensity * M_PI * kSingleRadius * kSingleRadius * kThickness;  // the sample's
  return common("bench_clusters-C5A", 0.1, 0.063, 0.4) + "\n[discs_file]\npath = \"" + prep_dir + "/state_final.csv\"\nclusters_path = \"" +
         prep_dir + "/clusters_final.toml\"\n" + floor_wall(0.1) +
         "\n[[wall]]\nname = \"top\"\npoint_from_discs_file = true\nnormal = [0.0, -1.0]\nglue = \"touching\"\nmotion = \"load\"\nload_N = [0.0, " +
         num(-kLoad) + "]\nmass_kg = " + num(mass) +
         "\n\n[damage]\nW0_J_m3 = 1e7\ndeclustering = \"table\"\n\n[checks]\nenergy_check_interval_steps = 0\n";
}

Simulation prepare_cluster_bench(const ClusterBenchSpec& spec, const std::string& work_dir, bool verbose) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(work_dir);
  fs::create_directories(dir);
  const std::string prep_scene = (dir / "prep.toml").string(), shear_scene = (dir / "shear.toml").string();
  write_file_atomic(prep_scene, cluster_bench_prep_toml(spec));
  RunOptions options;
  options.out_dir = (dir / "prep").string();
  options.progress = false;
  options.mode = FolderMode::overwrite;  // the bench's own work folder: a rerun replaces its preparation
  if (run_to_folder(load_scene(prep_scene), options) != 0) throw std::runtime_error("bench: the clusters-C5A preparation blew up (" + options.out_dir + ")");
  write_file_atomic(shear_scene, cluster_bench_shear_toml(spec, options.out_dir));
  Simulation sim = build_simulation(load_scene(shear_scene));
  if (verbose) std::fprintf(stderr, "bench: clusters-C5A: %d grains consolidated (%s), platen at y = %.4g mm\n", spec.grains, options.out_dir.c_str(), sim.walls[1].oy * 1e3);
  sim.advance(spec.shear_warmup);
  if (sim.blow_up().detected) throw std::runtime_error("bench: the clusters-C5A shear blew up: " + sim.blow_up().what);
  if (verbose) std::fprintf(stderr, "bench: clusters-C5A: sheared %ld steps untimed\n", spec.shear_warmup);
  return sim;
}

}  // namespace dem2d::bench
