#include <cstdio>

#include "app/commands.hpp"
#include "clusters/reference_tables.hpp"
#include "io/reference_data.hpp"
#include "scene/scene.hpp"
#include "run/run_to_folder.hpp"

namespace dem2d {

int command_run(const std::vector<std::string>& args) {
  std::string scene_path, out;
  bool quiet = false, resume = false, overwrite = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--out" && k + 1 < args.size()) out = args[++k];
    else if (args[k] == "--quiet") quiet = true;
    else if (args[k] == "--resume") resume = true;
    else if (args[k] == "--overwrite") overwrite = true;
    else if (!args[k].empty() && args[k][0] != '-' && scene_path.empty()) scene_path = args[k];
    else throw UsageError("run: unexpected argument '" + args[k] + "'");
  }
  if (scene_path.empty() || out.empty()) throw UsageError("run needs SCENE.toml and --out DIR");
  if (resume && overwrite) throw UsageError("run: give --resume or --overwrite, not both");
  const Scene scene = load_scene(scene_path);  // refuses bad input before anything is written
  RunOptions opt;
  opt.out_dir = out;
  opt.progress = !quiet;
  opt.mode = resume ? FolderMode::resume : overwrite ? FolderMode::overwrite : FolderMode::fresh;
  return run_to_folder(scene, opt);  // its last line on stderr: the steps done
}

// The installation: the reference data folder and the tables in it (a missing or unreadable one
// throws, exit code 1, saying where it looked).
void check_reference_data() {
  const std::string dir = reference_data_dir();
  const std::size_t table1 = clusters::load_table1(clusters::default_table1_path()).rows.size();
  const std::size_t lees = clusters::load_angularity_lees(clusters::default_angularity_lees_path()).size();
  std::printf("reference data: %s (%s): Table 1 %zu rows, Lees angularity %zu types\n", dir.c_str(), reference_data_origin().c_str(), table1, lees);
}

int command_check(const std::vector<std::string>& args) {
  if (args.size() > 1) throw UsageError("check takes at most one SCENE.toml");
  check_reference_data();
  if (args.empty()) return 0;
  const Scene s = load_scene(args[0]);
  std::printf("%s: ok: %zu discs, %zu walls, dt = %.6g s = %.4g x dt_crit (%.6g s), %ld steps\n", args[0].c_str(),
              s.discs.size(), s.walls.size(), s.settings.dt, s.settings.dt / s.dt_crit, s.dt_crit, s.steps);
  return 0;
}

}  // namespace dem2d
