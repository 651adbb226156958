#pragma once
// summary.json: what ran, how it ended, the final (or last good) energies and wall forces, CPU time,
// the files written and the requested state times the run did not reach.
#include <string>
#include <vector>

#include "observe/rest_criterion.hpp"
#include "run/run_end.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

struct RunReport {
  RunEnd end;
  std::string blow_up_reason;
  long long blow_up_step = 0;
  const Simulation* last = nullptr;  // the state the outputs describe: final, or last good (null: none)
  bool at_rest = false;
  RestMeasure rest;
  double cpu_s = 0, wall_s = 0;
  std::vector<std::string> files;
  std::vector<double> states_not_reached;  // s
};

std::string summary_json(const Scene& s, const RunReport& r);

}  // namespace dem2d
