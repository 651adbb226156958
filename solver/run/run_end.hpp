#pragma once
// How a run ended, and the exit policy: the status written to run.json and summary.json and the
// process exit code (docs/scene_reference.md, "Exit codes").
#include <string>

namespace dem2d {

struct RunEnd {
  enum Kind { completed, blow_up, not_at_rest, stopped } kind = completed;
  int signal = 0;  // for stopped

  std::string status() const {
    switch (kind) {
      case completed: return "completed";
      case blow_up: return "blow-up";
      case not_at_rest: return "not at rest";
      case stopped: return "stopped by signal " + std::to_string(signal);
    }
    return "";
  }
  // 0 completed, 3 blow-up, 4 not at rest, 128 + signal stopped (a checkpoint to --resume from)
  int exit_code() const { return kind == completed ? 0 : kind == blow_up ? 3 : kind == not_at_rest ? 4 : 128 + signal; }
};

}  // namespace dem2d
