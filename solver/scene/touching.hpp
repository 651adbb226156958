#pragma once
// "Touching" in a scene: [[bond]] (bonds are made between touching discs) and glue = "touching" (the
// discs touching a wall at the start are glued to it) take two bodies as touching when their gap,
// centre distance minus the distance at contact D (r_a + r_b for two discs, r for a disc and a wall),
// is at most kTouchingTolerance D: a bond needs |gap| within it, glue any overlap or a gap within it.
#include <cmath>

namespace dem2d {

constexpr double kTouchingTolerance = 1e-6;  // relative to the distance at contact (docs/scene_reference.md)

// The largest gap (m) at which bodies whose centres are contact_distance apart at contact touch.
inline double touching_gap(double contact_distance) { return kTouchingTolerance * contact_distance; }

}  // namespace dem2d
