#pragma once
// Physical checks of a scene that go beyond one key: discs inside the domain, initial overlaps
// within the blow-up limit, discs on the right side of walls; and the derived time step.
#include "scene/scene.hpp"

namespace dem2d {

// Throws InputError (file, key, disc ids) when the initial geometry is not acceptable.
void check_scene_geometry(const Scene& s);

// Sets s.dt_crit, s.settings.dt, s.steps and defaults that depend on them; refuses dt_s above dt_crit unless
// time.allow_unstable_dt = true.
void derive_time_step(Scene& s, long time_line);

// The critical step of the stiffest, lightest contact the scene can form (core/time_step.hpp).
double scene_critical_step(const Scene& s);

}  // namespace dem2d
