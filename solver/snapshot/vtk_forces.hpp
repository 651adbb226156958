#pragma once
// Force chains for ParaView: one line per disc-disc contact (centre to centre), bond (centre to
// centre) and disc-wall contact (centre to the contact point), with per-line data
//   kind   0 contact, 1 bond, 2 wall contact
//   id_i, id_j   persistent disc ids (id_j = -1 for a wall contact), wall = wall index or -1
//   fn     normal force, N: contacts kn * overlap (the spring; compression positive), bonds their
//          normal force of the last step (tension negative)
//   ft     tangential force magnitude, N: contacts kt |xi| (the spring), bonds |ft| of the last step;
//          0 for a wall contact (its tangential spring is not exposed)
//   force  sqrt(fn^2 + ft^2), N (colour and tube radius)
// A line across the periodic seam is drawn to the partner's image. Call sim.observe() first.
#include <string>

namespace dem2d {
class Simulation;
std::string vtk_force_chains(const Simulation& sim, double time_s);
}  // namespace dem2d
