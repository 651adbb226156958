#pragma once
// The [stop] thresholds of "at rest" (docs/scene_reference.md [stop]; the measures and their
// equations: observe/rest_criterion.hpp).

namespace dem2d {

struct RestCriterion {
  bool enabled = false;
  double max_unbalanced_force_ratio = 1e-3;
  double max_kinetic_energy_ratio = 1e-5;
  double max_servo_force_error = 0.01;
  double min_time = 0;  // s: not before this time
};

}  // namespace dem2d
