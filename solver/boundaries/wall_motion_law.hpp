#pragma once
// How a wall moves along its normal; its tangential velocity is always the prescribed one. Each law
// is one file (boundaries/*_motion.cpp: its [[wall]] keys and its normal speed) and one line of the
// table in boundaries/wall_motion_laws.cpp, in the order of the WallMotion enum (the checkpoint
// stores the enum).
#include <vector>

#include "boundaries/wall.hpp"
#include "io/toml_reader.hpp"

namespace dem2d {

struct WallMotionLaw {
  WallMotion id;
  const char* name;  // the scene's [[wall]] motion = "<name>"
  // the normal velocity is not prescribed: the scene's normal component is dropped and each step's
  // comes from next_normal_speed
  bool free_normal;
  // moved by forces (Newton along the normal with the wall's mass): its load does the external work,
  // its mass enters dt_crit and the kinetic energy
  bool force_driven;
  // holds a target force: the rest criterion's servo error, and a stiffness bound that counts the
  // glued discs' partners
  bool holds_target;
  // reads the law's own [[wall]] keys into w
  void (*read)(TomlTable& t, Wall& w);
  // the normal speed for the next step (free_normal only), m/s; moving_mass: the wall's mass plus its
  // glued discs' (force_driven only, else 0), kg
  double (*next_normal_speed)(const Wall& w, double dt, double moving_mass);
};

// load_N: the external force of a load law, or the target of a servo, N
inline void read_load_force(TomlTable& t, Wall& w) {
  const auto f = t.pair("load_N");
  w.load_fx = f[0];
  w.load_fy = f[1];
}

const std::vector<WallMotionLaw>& wall_motion_laws();
inline const WallMotionLaw& motion_law(WallMotion m) { return wall_motion_laws()[static_cast<std::size_t>(m)]; }

WallMotionLaw prescribed_motion();
WallMotionLaw load_motion();
WallMotionLaw servo_motion();

}  // namespace dem2d
