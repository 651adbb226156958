#pragma once
// `dem2d run`: a scene run to completion with its outputs in a folder it owns (run/run_folder.hpp):
//   run.json         written first: scene, input hashes, start, PID, status
//   timeseries.csv   one row per output interval (units in the header), streamed as the run goes
//   state_t<time>.csv (and companions, run/state_outputs.hpp) at requested times
//   vtk/discs_<step>.vtp when output.vtk_interval_steps > 0
//   checkpoint.bin   every [output] checkpoint_interval_steps, and on SIGINT / SIGTERM
//   state_final.csv (and companions), breakage_events.csv, then summary.json last, committed together
// On a blow-up (sim/blow_up_rule.hpp) the run stops, writes state_last_good.csv (the last state that
// passed the rule), the time series up to it and summary.json with status "blow-up".
#include <string>

#include "run/run_folder.hpp"
#include "scene/scene.hpp"

namespace dem2d {

struct RunOptions {
  std::string out_dir;
  bool progress = true;                // a progress line on stderr for runs longer than a few seconds
  FolderMode mode = FolderMode::fresh;  // resume: continue from out_dir/checkpoint.bin (bit-identical)
};

// Returns the process exit code (run/run_end.hpp): 0 completed, 3 blow-up, 4 not at rest, 128 + signal.
// Throws InputError (exit code 2) for a folder or checkpoint it refuses, std::runtime_error on I/O failure.
int run_to_folder(const Scene& scene, const RunOptions& options);

}  // namespace dem2d
