#pragma once
// Damage criteria (paper section II): they only decide WHICH discs break; declustering decides what
// remains. A scene may combine them.
//  - sliding work (Eq. 1): disc i of a cluster breaks when W_i >= W0 V_i, with V_i the disc's
//    volume pi r_i^2 t ("disc", the default) or the volume (4/3) pi r_i^3 of the sphere of its radius
//    ("sphere": the other reading of the paper's "DEM particle's volume", docs/design.md);
//  - overstress (the paper's suggested fracture criterion): a disc breaks when one of its bonds
//    carries a tensile normal force above max_tension_N or a shear force above max_shear_N.
#include <limits>
#include <string>

#include "clusters/declustering.hpp"

namespace dem2d {

// Eq. 1's V_i: which volume the critical energy density W0 multiplies ([damage] volume).
enum class DiscVolume { disc, sphere };
DiscVolume parse_disc_volume(const std::string& name);  // "disc" or "sphere"

struct DamageSettings {
  bool sliding_work = false;
  double W0 = 0;                 // critical energy density, J/m^3
  DiscVolume volume = DiscVolume::disc;
  bool overstress = false;
  double max_tension = std::numeric_limits<double>::infinity();  // N
  double max_shear = std::numeric_limits<double>::infinity();    // N
  clusters::DeclusterMode mode = clusters::DeclusterMode::table;
  bool enabled() const { return sliding_work || overstress; }
};

// One disc breaking off a cluster, with what made it break (docs/design.md sections 2.4 and 7: know which bond failed and why).
struct BreakEvent {
  long long step = 0;
  double time = 0;
  int disc_id = 0, cluster = 0;
  std::string cluster_type, criterion;  // "sliding_work" or "overstress"
  double sliding_work = 0, threshold_work = 0;   // J
  double max_bond_tension = 0, max_bond_shear = 0;  // N, over the disc's bonds at the break
};

}  // namespace dem2d
