#pragma once
// `dem2d run`: a scene run to completion with its outputs in a folder:
//   timeseries.csv   one row per output interval (units in the header)
//   summary.json     what ran, how it ended, final energies and wall forces, CPU time
//   state_final.csv  disc state at the end (disc_state_csv.hpp); state_t<time>.csv at requested times
//   vtk/{discs,forces,walls}_<step>.vtp and run.pvd when output.vtk_interval_steps > 0
// Every file is written atomically. On a blow-up the run stops, writes state_last_good.csv (the last
// state that passed the checks), the time series up to it and summary.json with status "blow-up",
// and returns exit code 3.
#include <string>

#include "scene/scene.hpp"

namespace dem2d {

struct RunOptions {
  std::string out_dir;
  bool progress = true;  // a progress line on stderr for runs longer than a few seconds
  bool resume = false;   // continue from out_dir/checkpoint.bin (bit-identical to an uninterrupted run)
};

// A checkpoint (checkpoint.bin) is written atomically every time.checkpoint_interval_steps (at output
// rows); SIGINT and SIGTERM write one and stop (exit code 128 + signal).
// Returns the process exit code: 0 completed, 3 blow-up. Throws std::runtime_error on I/O failure.
int run_to_folder(const Scene& scene, const RunOptions& options);

// Refuses (std::runtime_error) an output folder that cannot be created or written, before a run.
void prepare_output_folder(const std::string& dir);

}  // namespace dem2d
