#pragma once
// A damage criterion decides WHICH discs of a cluster break (paper section II); declustering decides
// what remains. Every criterion is one file that defines its entry (name, [damage] keys, the discs it
// marks) and one line of the table in damage/damage_criteria.cpp; a scene switches a criterion on by
// giving one of its keys, and may combine criteria.
#include <cstdint>
#include <vector>

#include "contact/bonds.hpp"
#include "core/discs.hpp"
#include "damage/damage_settings.hpp"

namespace dem2d {

// What a criterion may read: the discs, the bonds and how many clusters exist.
struct CriterionInput {
  const Discs& discs;
  const Bonds& bonds;
  std::size_t clusters;
};

// A [damage] key of a criterion: a positive number stored in one DamageSettings field.
struct CriterionKey {
  const char* key;
  double DamageSettings::*field;
};

struct DamageCriterion {
  const char* name;                  // the break event's criterion (breakage_events.csv)
  std::vector<CriterionKey> keys;    // the criterion is on when the [damage] table gives one of them
  bool DamageSettings::*enabled;
  // Appends the indices of the discs that break now (a disc may be named twice; clusters only).
  void (*mark)(const CriterionInput& in, const DamageSettings& s, std::vector<std::int32_t>& out);
};

// The criteria in the order they are tried: a disc that two criteria mark is recorded under the first.
const std::vector<DamageCriterion>& damage_criteria();

DamageCriterion sliding_work_criterion();
// Eq. 1: W_i^max = W0 V_i of a cluster disc of this radius (m) in a domain of this thickness (m), J.
double sliding_work_threshold(const DamageSettings& s, double radius, double thickness);
DamageCriterion overstress_criterion();

}  // namespace dem2d
