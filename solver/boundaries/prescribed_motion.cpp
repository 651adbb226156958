// motion = "velocity": the wall moves with the scene's velocity_m_s, constant; the work it does is
// booked from the discs' force on it (sim/wall_pass.cpp).
#include "boundaries/wall_motion_law.hpp"

namespace dem2d {

WallMotionLaw prescribed_motion() {
  return {WallMotion::velocity, "velocity", false, false, false, [](TomlTable&, Wall&) {}, nullptr};
}

}  // namespace dem2d
