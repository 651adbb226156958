#pragma once
// The clusters of a disc state (companion of state_final.csv, read back by [discs_file]
// clusters_path), so that a prepared sample keeps its clusters, their declustering state and their
// bonds exactly. TOML, one table per cluster (dead ones included, so cluster indices stay those of
// the state file's `cluster` column) and one per bond:
//
//   [[cluster]]
//   index = 0                  # = the state file's cluster column
//   type = "C3"
//   alive = true
//   members = [0, 1, 2]        # disc ids (state-file rows); members[k] plays local number k + 1
//   reference_x_m = [...]      # the shape's reference centres and radii, m (declustering geometry)
//   reference_y_m = [...]
//   radius_m = [...]
//   shape_bonds = [0, 1, 0, 2, 1, 2]   # remaining bonds of the shape, pairs of local indices
//
//   [[bond]]
//   discs = [0, 1]             # disc ids
//   rest_length_m = 0.000173   # centre distance at zero bond force
//   tangential_m = 0.0         # stored tangential spring displacement xi
// Numbers have 17 significant digits, so a sample read back continues with the same bond forces.
#include <string>

namespace dem2d {

class Simulation;

std::string clusters_toml(const Simulation& sim);

}  // namespace dem2d
