#pragma once
// breakage_events.csv: one row per disc leaving a cluster (Simulation::break_events).
#include <string>

#include "sim/simulation.hpp"

namespace dem2d {

std::string break_events_csv(const Simulation& sim);

}  // namespace dem2d
