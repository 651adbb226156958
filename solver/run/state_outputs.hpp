#pragma once
// A written state and its companions: the ONE place that decides which files are written beside a
// disc state (state_<suffix>.csv; clusters_<suffix>.toml with clusters; layers_<suffix>.csv with
// [output] layers). Used for the requested state times, the final and the last good state.
#include <string>

#include "observe/layer_profile.hpp"
#include "run/run_folder.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

enum class WriteMode { now, staged };  // now: written at once; staged: committed with the final outputs

void write_state(RunFolder& folder, WriteMode mode, const Scene& s, const LayerReference& layer_ref, const Simulation& at,
                 const std::string& suffix);

}  // namespace dem2d
