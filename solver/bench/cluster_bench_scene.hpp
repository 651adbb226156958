#pragma once
// The benchmark's cluster scene "clusters-C5A" (issue 15): the paper's C5A dense constant-stress
// damage case (Jensen et al. 2001, section IV; the scenes of validation/shear/make_scenes.py, profile
// paper): 500 C5A grains at size scale 2 (2500 discs) in the 15 mm periodic width, kn = kt = 1.2e6 N/m,
// mu = 0.4, damping ratio 0.1, quartz; the +-45 degree sawtooth floor (8 teeth of 1.875 mm) moving at
// 0.1 m/s under a glued load platen of 33.3 N and the sample's mass; damage W0 = 1e7 J/m^3, declustering
// "table"; dt = 0.1 dt_crit. Preparation, shorter than the campaign's: the grains placed at random
// (seed 19) below 22 mm instead of 28 mm, consolidated with friction 0 (the dense state) for 5 ms by the
// servo platen approaching at 3 m/s instead of 0.5 m/s, not until at rest.
// Both scenes are generated TOML read by the normal loader (scene/scene.hpp); the preparation runs
// through run_to_folder, whose state_final.csv and clusters_final.toml the shear scene reads.
#include <string>

#include "sim/simulation.hpp"

namespace dem2d::bench {

struct ClusterBenchSpec {
  int grains = 500;           // the paper's; fewer for a quick run (the bed is lower, the width the same)
  long shear_warmup = 20000;  // untimed steps of shear before the timing
};

// The scenes' text: the preparation, and the shear case reading the preparation's run folder prep_dir.
std::string cluster_bench_prep_toml(const ClusterBenchSpec& spec);
std::string cluster_bench_shear_toml(const ClusterBenchSpec& spec, const std::string& prep_dir);

// Writes and runs the preparation in work_dir/prep, loads the shear scene and shears it for
// spec.shear_warmup steps (untimed). Prints the phases to stderr when verbose.
Simulation prepare_cluster_bench(const ClusterBenchSpec& spec, const std::string& work_dir, bool verbose);

}  // namespace dem2d::bench
