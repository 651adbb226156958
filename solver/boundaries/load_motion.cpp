// motion = "load": a platen of mass M (mass_kg) under a constant external force F_load (load_N), free
// along its normal n (the constant-stress shear test, paper section IV):
//   (M + M_glued) dv_n/dt = (F_load + F_discs) . n
// with the central difference of the discs; its load does the external work F_load . v dt.
#include "boundaries/wall_motion_law.hpp"

namespace dem2d {

namespace {
void read_load(TomlTable& t, Wall& w) {
  read_load_force(t, w);
  w.mass = t.number("mass_kg", Range::positive());
}

double load_normal_speed(const Wall& w, double dt, double moving_mass) {
  const double fnorm = (w.load_fx + w.fx) * w.nx + (w.load_fy + w.fy) * w.ny;
  return w.vx * w.nx + w.vy * w.ny + fnorm / moving_mass * dt;
}
}  // namespace

WallMotionLaw load_motion() { return {WallMotion::load, "load", true, true, false, read_load, load_normal_speed}; }

}  // namespace dem2d
