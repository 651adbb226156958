#include <cstdio>

#include "app/commands.hpp"
#include "clusters/reference_tables.hpp"
#include "io/reference_data.hpp"
#include "scene/scene.hpp"
#include "run/run_to_folder.hpp"

namespace dem2d {

int command_run(const std::vector<std::string>& args) {
  std::string scene_path, out;
  std::vector<std::string> sets;
  bool quiet = false, resume = false, overwrite = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--out" && k + 1 < args.size()) out = args[++k];
    else if (args[k] == "--set" && k + 1 < args.size()) sets.push_back(args[++k]);
    else if (args[k] == "--quiet") quiet = true;
    else if (args[k] == "--resume") resume = true;
    else if (args[k] == "--overwrite") overwrite = true;
    else if (!args[k].empty() && args[k][0] != '-' && scene_path.empty()) scene_path = args[k];
    else throw UsageError("run: unexpected argument '" + args[k] + "'");
  }
  if (scene_path.empty() || out.empty()) throw UsageError("run needs SCENE.toml and --out DIR");
  if (resume && overwrite) throw UsageError("run: give --resume or --overwrite, not both");
  const Scene scene = load_scene(scene_path, sets);  // refuses bad input before anything is written
  RunOptions opt;
  opt.out_dir = out;
  opt.progress = !quiet;
  opt.mode = resume ? FolderMode::resume : overwrite ? FolderMode::overwrite : FolderMode::fresh;
  return run_to_folder(scene, opt);  // its last line on stderr: the steps done
}

// The installation: the reference data folder and the tables in it, as one line (a missing or
// unreadable one throws, exit code 1, saying where it looked).
std::string reference_data_line() {
  const std::string dir = reference_data_dir();
  const std::size_t table1 = clusters::load_table1(clusters::default_table1_path()).rows.size();
  const std::size_t lees = clusters::load_angularity_lees(clusters::default_angularity_lees_path()).size();
  return "reference data: " + dir + " (" + reference_data_origin() + "): Table 1 " + std::to_string(table1) + " rows, Lees angularity " +
         std::to_string(lees) + " types\n";
}

int command_check(const std::vector<std::string>& args) {
  std::string scene_path;
  std::vector<std::string> sets;
  bool print_scene = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--set" && k + 1 < args.size()) sets.push_back(args[++k]);
    else if (args[k] == "--print-scene") print_scene = true;
    else if (!args[k].empty() && args[k][0] != '-' && scene_path.empty()) scene_path = args[k];
    else throw UsageError("check: unexpected argument '" + args[k] + "'");
  }
  if (scene_path.empty() && (print_scene || !sets.empty())) throw UsageError("check: --set and --print-scene need a SCENE.toml");
  const std::string installation = reference_data_line();  // checked first, also for --print-scene
  if (!print_scene) std::fputs(installation.c_str(), stdout);
  if (scene_path.empty()) return 0;
  const Scene s = load_scene(scene_path, sets);
  if (print_scene) {  // the scene as read: what a run writes as scene.toml
    std::fputs(s.record.to_toml({"The scene as dem2d read it from " + s.file + " (dem2d check --print-scene)."}).c_str(), stdout);
    return 0;
  }
  std::printf("%s: ok: %zu discs, %zu walls, dt = %.6g s = %.4g x dt_crit (%.6g s), %ld steps\n", scene_path.c_str(),
              s.discs.size(), s.walls.size(), s.settings.dt, s.settings.dt / s.dt_crit, s.dt_crit, s.steps);
  return 0;
}

}  // namespace dem2d
