#pragma once
// glue = "touching": the discs a wall glues at the start (paper section IV: the discs touching the
// top boundary move with it), touching as scene/touching.hpp defines it.
#include <vector>

#include "scene/scene.hpp"

namespace dem2d {

// Indices into s.discs of the discs that touch wall w (overlap, or a gap within the touching tolerance).
std::vector<int> discs_touching_wall(const Wall& w, const Scene& s);

}  // namespace dem2d
