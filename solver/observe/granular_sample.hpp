#pragma once
// The sample the micromechanical measures read (observe/love_weber_stress.hpp,
// observe/contact_network.hpp, observe/solid_fraction.hpp, the coarse-graining of the cg command):
// the discs with their whole-step velocities, and every force-carrying link as the contacts file
// lists it (io/contacts_csv.hpp: kinds contact, bond, wall; the solver's own rows "disc" and "near"
// are left out). Built from a running simulation through the rows its contacts-file writer makes
// (Simulation::contacts()), or from a written disc state and its contacts file, so both give the
// same numbers for one state.
//
// Force convention of every link (the contacts file's): n points from body i to body j (a wall
// row: from the wall to the disc), t = (-n_y, n_x), and the force on body j (the disc of a wall row)
// is F = fn n + ft t; body i (the wall) receives -F. Both bodies share the contact point.
#include <cstdint>
#include <string>
#include <vector>

#include "io/contacts_csv.hpp"
#include "io/disc_state_csv.hpp"

namespace dem2d {

class Simulation;

struct SampleDisc {
  double x = 0, y = 0, r = 0, m = 0;  // m, m, m, kg (x wrapped into [0, W) when periodic)
  double vx = 0, vy = 0;              // whole-step velocity, m/s
  int glued_to = -1;                  // index of the wall it is glued to, -1 for a free disc
};

struct SampleLink {
  enum Kind : std::uint8_t { contact, bond, wall };
  Kind kind = contact;
  int i = -1;         // contact, bond: the first disc; wall: -1 (the wall is body i)
  int j = -1;         // the second disc (the disc of a wall row)
  int wall_index = -1;  // wall rows: the wall's index in GranularSample::walls
  double px = 0, py = 0, nx = 0, ny = 0, fn = 0, ft = 0;
  bool sliding = false;
  double fx() const { return fn * nx - ft * ny; }  // the force on body j, N
  double fy() const { return fn * ny + ft * nx; }
};

struct GranularSample {
  std::vector<SampleDisc> discs;   // by persistent id (disc k is id k)
  std::vector<SampleLink> links;
  std::vector<std::string> walls;  // wall names, in the scene's order
  double periodic_width = 0;       // m; <= 0: not periodic
  double thickness = 0;            // m, out of plane
  double gx = 0, gy = 0;           // gravity, m/s^2

  // Branch vector from disc a to disc b (the nearest periodic image of b), m.
  double branch_x(int a, int b) const;
  double branch_y(int a, int b) const { return discs[static_cast<std::size_t>(b)].y - discs[static_cast<std::size_t>(a)].y; }
};

// The current state of `sim` (after observe()).
GranularSample granular_sample(const Simulation& sim);

// A written state and its contacts file (the discs' masses from the material's density and the
// thickness: m = rho pi r^2 t). The files do not say which discs were glued: every disc is free.
GranularSample granular_sample(const DiscStateFile& state, const ContactsFile& contacts, double density, double thickness,
                               double periodic_width);

// A sample from a contacts file's rows: its contact, bond and wall rows (any other row is skipped);
// `discs` hold the discs by id; walls are named in the order first met unless `walls` is given.
// Throws InputError naming the file and line of a row whose disc id is not a disc of `discs` or
// whose wall is not in a given `walls`.
void add_links(GranularSample& s, const ContactsFile& f);

}  // namespace dem2d
