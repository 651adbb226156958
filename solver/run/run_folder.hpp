#pragma once
// The output folder a run owns.
//   run.lock   the PID of the run writing the folder: a second run on it at once is refused (exit 2)
//              naming that PID; a lock left by a dead process is taken over
//   run.json   written first: the scene, the hashes of every input, the start time, the PID and the
//              status ("running", then "completed", "blow-up", "not at rest" or "stopped by signal N")
// A folder holding dem2d outputs (run.json, summary.json, timeseries.csv, checkpoint.bin, state_*,
// clusters_*, layers_*, contacts_*, breakage_events.csv, vtk/, *.pvd) is refused (exit 2) unless
//   --overwrite: the old outputs are removed first (other files are left alone), or
//   --resume:    its run.json names the same inputs (its run is continued or, without a checkpoint,
//                started again).
// The folder may not hold any of the run's inputs. The final outputs are staged under temporary names
// and renamed together at commit(), summary.json last, so a folder never mixes two runs.
#include <string>
#include <vector>

#include "run/run_inputs.hpp"

namespace dem2d {

enum class FolderMode { fresh, resume, overwrite };

class RunFolder {
 public:
  // Creates and claims `dir`; throws InputError (exit code 2) for a folder that cannot be created or
  // written, is in use, holds another run's outputs or holds an input.
  RunFolder(const std::string& dir, const std::string& scene_file, const std::vector<InputHash>& inputs, FolderMode mode);
  ~RunFolder();  // releases the lock
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // Writes run.json with status "running" (after a checkpoint to resume from was accepted).
  void start();
  std::string path(const std::string& name) const;
  // An output written now (atomically) and listed in summary.json.
  void write(const std::string& name, const std::string& content);
  // A final output: written under a temporary name, renamed at commit().
  void stage(const std::string& name, const std::string& content);
  // Renames the staged outputs, sets run.json's status, then writes summary.json.
  void commit(const std::string& status, const std::string& summary_json);
  void set_status(const std::string& status);  // run.json's status only (a stop by a signal)
  void note_written(const std::string& name);  // a file written by another writer (timeseries.csv)
  const std::vector<std::string>& written() const { return written_; }
  void restore_written(const std::vector<std::string>& names) { written_ = names; }

 private:
  void write_manifest(const std::string& status);
  std::string dir_, scene_, lock_, started_;
  std::vector<InputHash> inputs_;
  std::vector<std::string> written_, staged_;
};

}  // namespace dem2d
