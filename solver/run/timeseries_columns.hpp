#pragma once
// timeseries.csv: the ONE list of its columns (timeseries_columns), each group declared next to the
// observer it reads. A new column is a new group (or a name and a value) in that list.
#include <string>

#include "observe/rest_criterion.hpp"
#include "run/timeseries.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

// The breakage factors are relative to the grains at the start of the run.
struct InitialSizes {
  double paper_d50 = 0, median = 0;
};
InitialSizes initial_sizes(const Simulation& sim);

// The comment lines above the header: the scene, the units and, with the audit, the residual's definition.
std::string timeseries_preamble(const Scene& s);

// The columns for `sim` (observed before each row); `rest` (null without a [stop] criterion) is
// measured before each row too; `layers` ([output] layers, 0: none) adds the per-layer
// micromechanical columns. The groups keep references to their arguments.
Columns timeseries_columns(const Simulation& sim, const InitialSizes& initial, const RestMeasure* rest, int layers);

}  // namespace dem2d
