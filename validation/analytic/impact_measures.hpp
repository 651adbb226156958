#pragma once
// Measuring one two-body collision step by step: contact start and end (interpolated crossings of
// the contact force through zero), peak overlap (parabola through the three samples around it),
// velocities before and after.
#include <functional>

#include "sim/simulation.hpp"

namespace dem2d::validation {

struct ImpactRecord {
  double t_start = 0, t_end = 0, peak_overlap = 0, peak_force = 0;
  bool ended = false;
};

// Steps `sim` until the contact described by overlap(sim) and force(sim) has begun and ended (or
// max_steps). overlap > 0 while the bodies overlap; force >= 0 is the normal force.
ImpactRecord record_impact(Simulation& sim, long max_steps, const std::function<double(Simulation&)>& overlap,
                           const std::function<double(Simulation&)>& force,
                           const std::function<void(Simulation&)>& per_step = nullptr);

}  // namespace dem2d::validation
