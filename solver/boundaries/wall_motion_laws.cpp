#include "boundaries/wall_motion_law.hpp"

#include <stdexcept>

namespace dem2d {

const std::vector<WallMotionLaw>& wall_motion_laws() {
  static const std::vector<WallMotionLaw> table = [] {
    std::vector<WallMotionLaw> t{
        prescribed_motion(),  // motion = "velocity": the scene's velocity, constant
        load_motion(),        // motion = "load": a dead load on a platen of given mass
        servo_motion(),       // motion = "servo": a controller holds a target force
    };
    for (std::size_t k = 0; k < t.size(); ++k)
      if (static_cast<std::size_t>(t[k].id) != k) throw std::logic_error("wall_motion_laws: the table is not in WallMotion order");
    return t;
  }();
  return table;
}

}  // namespace dem2d
