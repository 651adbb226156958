#pragma once
// "At rest" (the end of consolidation, paper section IV: the sample is consolidated by a compressive
// force on the top boundary; a DEM sample counts as consolidated when it is quasi-static):
//
//   unbalanced force ratio  R_f = mean_i |F_i + m_i g| / mean_c f_n,c  <= max_unbalanced_force_ratio
//   kinetic energy ratio    R_k = translational kinetic / elastic      <= max_kinetic_energy_ratio
//   servo force error       R_s = |F_err| / |F_target| per servo wall    <= max_servo_force_error
//
// i runs over the discs that are not glued, c over the disc-disc and disc-wall contacts that carry
// force (f_n,c = kn delta, the elastic part). The kinetic energy is the free discs' translational
// energy (sum m v^2 / 2 at whole steps): a disc spinning in place does not move the packing, and with
// friction 0 (the dense preparation) nothing can stop its spin. The unbalanced force ratio is the usual quasi-static
// measure of DEM codes (e.g. Itasca's mean-force ratio); thresholds are scene keys ([stop]).
#include <string>

#include "scene/rest_thresholds.hpp"

namespace dem2d {

class Simulation;

struct RestMeasure {
  double unbalanced_force_ratio = 0, kinetic_energy_ratio = 0, servo_force_error = 0;
  bool at_rest(const RestCriterion& c) const {
    return unbalanced_force_ratio <= c.max_unbalanced_force_ratio && kinetic_energy_ratio <= c.max_kinetic_energy_ratio &&
           servo_force_error <= c.max_servo_force_error;
  }
  std::string describe() const;
};

// Measures the current step of an observed simulation (call sim.observe() first).
RestMeasure measure_rest(const Simulation& sim);

}  // namespace dem2d
