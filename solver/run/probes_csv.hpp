#pragma once
// probes.csv: the kinematics and forces of the discs a scene's [probes] table names, every
// interval_steps steps from step 0 (docs/scene_reference.md, "[probes]"): what the acceptance harness
// (validation/acceptance/) measures a solver by. One row per probed disc and probe step:
//   step, time_s, disc (index = persistent id), x_m, y_m, x_image, theta_rad, vx_m_s, vy_m_s,
//   omega_rad_s (whole-step velocities, those of the state files), fx_N, fy_N, torque_N_m (F_n of the
//   contacts, bonds and walls on the disc, without gravity), sliding_work_J (W_i, Eq. 2)
// printed with 17 significant digits (a double read back is the same double). Probing observes the
// step, which never changes a trajectory (sim/simulation.hpp); a scene without [probes] pays nothing.
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace dem2d {

std::string probes_header();
// The rows of the discs with persistent ids `ids` at the current step; call after sim.observe().
std::string probe_rows(const Simulation& sim, const std::vector<int>& ids);

}  // namespace dem2d
