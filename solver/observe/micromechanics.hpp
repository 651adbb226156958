#pragma once
// The micromechanical measures of one state, whole sample and per band, and the ONE list of their
// names (the columns of timeseries.csv and of the layers files; docs/micromechanics.md and
// docs/scene_reference.md give each one's formula):
//   the Love-Weber stress (observe/love_weber_stress.hpp), the contact network and fabric
//   (observe/contact_network.hpp), the solid fraction (observe/solid_fraction.hpp).
// Measured only when a row is written; per band only when the scene asks for layers.
#include <vector>

#include "observe/contact_network.hpp"
#include "observe/granular_sample.hpp"
#include "observe/layer_bands.hpp"
#include "observe/love_weber_stress.hpp"

namespace dem2d {

struct MicroRow {
  Band band;  // per band: its bounds (the whole sample: unused)
  SampleStress stress;
  ContactNetwork network;
  double solid_fraction = 0;
};

struct Micromechanics {
  MicroRow sample;
  std::vector<MicroRow> bands;  // one per layer band
};

// The whole sample and, for layers > 0, `layers` bands over the disc centres' heights now
// (observe/layer_bands.hpp).
Micromechanics micromechanics(const GranularSample& s, int layers);

struct MicroColumn {
  const char* name;
  double (*value)(const MicroRow&);
  bool count;          // an integer (written without decimals)
  bool sample;         // a column of the whole sample (timeseries.csv)
  bool layer_file;     // a column of the layers files
  bool layer_series;   // one of the per-layer columns of timeseries.csv (layer<k>_<name>)
};
const std::vector<MicroColumn>& micro_columns();

}  // namespace dem2d
