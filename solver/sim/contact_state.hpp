#pragma once
// The contacts file of a simulation's current step (io/contacts_csv.hpp), as run folders write it
// beside each disc state; reading it back is Simulation::continue_from (sim/contact_state.cpp).
#include <string>

namespace dem2d {

class Simulation;

// After observe(). The text of contacts_<suffix>.csv.
std::string contacts_csv(const Simulation& sim);

}  // namespace dem2d
