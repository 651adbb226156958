// motion = "servo": the normal speed follows the error between a target force (load_N) and the
// discs' force, a proportional controller (boundaries/servo.hpp: gain servo_gain, speed bound
// servo_max_speed_m_s); the work it does is booked from the discs' force, like a prescribed wall's.
#include "boundaries/servo.hpp"
#include "boundaries/wall_motion_law.hpp"

namespace dem2d {

namespace {
void read_servo(TomlTable& t, Wall& w) {
  read_load_force(t, w);
  if (!(w.load_fx * w.nx + w.load_fy * w.ny > 0))
    t.refuse("load_N", "the servo's target force must press towards the discs (along the wall's normal)");
  w.servo_gain = t.number("servo_gain", 0.1, Range{0, 1, true, true});
  w.servo_max_speed = t.number("servo_max_speed_m_s", Range::positive());
}

double servo_speed(const Wall& w, double dt, double) { return servo_normal_speed(w, dt); }
}  // namespace

WallMotionLaw servo_motion() { return {WallMotion::servo, "servo", true, false, true, read_servo, servo_speed}; }

}  // namespace dem2d
