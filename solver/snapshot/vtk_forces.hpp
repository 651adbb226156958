#pragma once
// The force chains of a VTK frame (vtk/forces_<step>.vtp; docs/scene_reference.md "VTK output"): one
// line cell per row of the contacts file (sim/contact_state.cpp, Simulation::contacts(): the same
// contacts, forces and signs as contacts_<suffix>.csv): a disc-disc contact and a bond from centre to
// centre (across the periodic seam to the partner's image), a disc-wall contact from the centre to
// the contact point. Cell data:
//   kind          Int32: 0 contact, 1 bond, 2 wall contact
//   id_i, id_j    Int32: persistent disc ids (id_j = -1 for a wall contact); wall: Int32 wall index or -1
//   normal        3 components: the unit normal n from id_i to id_j (from the wall to the disc)
//   point         3 components: the contact point, m
//   fn, ft        N: the contacts file's fn and ft: the contact law's forces at this step, spring and
//                 dashpot (fn compression positive; a bond's normal force, tension negative), ft the
//                 tangential force on id_j (on the disc for a wall contact) along t = (-ny, nx), signed
//   force         N: sqrt(fn^2 + ft^2) (colour and tube radius)
//   overlap       m (a bond: rest length - centre distance); sliding Int32: 1 at the Coulomb limit
// Call sim.observe() first.
#include <string>

#include "io/vtk_polydata.hpp"

namespace dem2d {
class Simulation;
std::string vtk_force_chains(const Simulation& sim, double time_s, VtkEncoding encoding);
}  // namespace dem2d
