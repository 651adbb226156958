#pragma once
// Rigid walls: an infinite flat line, or a horizontal periodic sawtooth (the paper's rough structure
// surface, section IV: faces at +-alpha to the horizontal, period P; tooth height H = (P/2) tan alpha).
// A wall moves with a prescribed velocity; or (motion = load) carries a constant external force and
// is free along its normal with a given mass; or (motion = servo) is driven along its normal by a
// proportional controller that holds the force of the discs on it at a target (boundaries/servo.hpp).
// In the last two the tangential velocity is still prescribed.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/contact_laws.hpp"

namespace dem2d {

enum class WallShape { flat, sawtooth };
enum class WallMotion { velocity, load, servo };

struct Wall {
  std::string name;
  WallShape shape = WallShape::flat;
  // Reference point (moves with the wall), m. Flat: a point on the line. Sawtooth: a valley bottom.
  double ox = 0, oy = 0;
  // Flat: unit normal pointing to the side the discs are on. Sawtooth: (0, +1) teeth up, (0, -1) down.
  double nx = 0, ny = 1;
  // Sawtooth geometry
  double period = 0, height = 0;  // m
  int teeth = 0;                  // whole number of teeth across the periodic width
  // Motion
  WallMotion motion = WallMotion::velocity;
  double vx = 0, vy = 0;          // m/s; for load motion the normal component evolves
  double load_fx = 0, load_fy = 0;  // N, the constant external force (load) or the target (servo)
  double mass = 0;                // kg (load motion)
  double servo_gain = 0;          // servo: fraction of the force error corrected per step (< 1)
  double servo_max_speed = 0;     // servo: bound on the normal speed, m/s
  double servo_kn = 0;            // servo: stiffness of one contact in the gain rule, N/m
  int contacts = 0;               // servo: contacts in its stiffness bound (free discs on the wall + glued_partners)
  int glued_partners = 0;         // neighbour-list pairs and bonds joining a glued disc to a disc not glued here
  ContactLaw law;
  // Discs glued to the wall (paper section IV: no rotation, no motion relative to the wall): their
  // persistent ids and their offsets from the wall's reference point at gluing time.
  std::vector<std::int32_t> glued_ids;
  std::vector<double> glued_dx, glued_dy, glued_theta;
  bool glue_touching = false;  // scene: glue the discs that touch the wall at the start
  // Force exerted by the rest of the system on the wall and its glued discs at the current step, N.
  double fx = 0, fy = 0;
  // Cumulative displacement since the start, m.
  double dx_total = 0, dy_total = 0;
};

// One touching feature of a wall: a face (interior point of a segment) or a convex vertex (tip).
struct WallTouch {
  int feature;      // face g -> 2g, tip vertex v -> 2v + 1 (indices modulo the tooth count)
  double px, py;    // closest point on the wall, m
  double dist;      // distance from the disc centre to that point, m
};

// Sawtooth feature numbers: tooth k has its rising face 4k, its tip 2k + 1 and its falling face
// 4k + 2. True when one of a, b is the tip of a tooth and the other one of that tooth's faces.
inline bool tip_and_its_face(int a, int b) {
  if ((a & 1) == (b & 1)) return false;
  const int tip = (a & 1) ? a : b, face = (a & 1) ? b : a;
  return face / 4 == (tip - 1) / 2;
}

// All features within `reach` of the centre (cx, cy); returns how many (at most `max_out`).
int wall_touches(const Wall& w, double periodic_width, double cx, double cy, double reach,
                 WallTouch* out, int max_out);

// Signed distance of a centre from the wall's envelope along its normal (flat: the line; sawtooth:
// the tooth tips), m. Used to pick the discs that may touch the wall before the next rebuild.
double wall_envelope_distance(const Wall& w, double cx, double cy);

}  // namespace dem2d
