#include "scene/glue.hpp"

#include "scene/touching.hpp"

namespace dem2d {

std::vector<int> discs_touching_wall(const Wall& w, const Scene& s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.discs.size(); ++i) {
    const DiscSpec& d = s.discs[i];
    WallTouch touch[4];
    if (wall_touches(w, s.settings.periodic_width, d.x, d.y, d.radius + touching_gap(d.radius), touch, 4) > 0) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace dem2d
