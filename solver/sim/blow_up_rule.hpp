#pragma once
// The blow-up rule, in one place: what makes an observed state unfit to be written as data.
//   - any non-finite energy of the ledger (kinetic, elastic, initial, dissipated, external work), or
//     non-finite wall force, position, displacement or velocity;
//   - (|kinetic| + elastic) above max_energy_growth x (|initial| + |external work|): dissipation
//     only removes energy, so an unstable integration grows without bound (energy_ledger.hpp).
// Non-finite disc positions and velocities are caught every step (Simulation::after_kick).
#include <string>
#include <vector>

#include "boundaries/wall.hpp"
#include "sim/energy_ledger.hpp"

namespace dem2d {

// Why the observation is a blow-up, or "" when it is not.
std::string blow_up_reason(const EnergyLedger& ledger, const std::vector<Wall>& walls, double max_energy_growth);

}  // namespace dem2d
