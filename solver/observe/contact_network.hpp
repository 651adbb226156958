#pragma once
// The contact network of a granular sample (docs/micromechanics.md, section 2): coordination,
// rattlers, bonds, sliding contacts and the fabric tensor of the contact normals, for the whole
// sample and per band (observe/layer_bands.hpp).
//
// The discs counted are the free ones: a disc glued to a wall is part of that wall (it moves with
// it), so its contacts count for the free disc on the other side only. A free disc's links n_i are
// its disc-disc contacts (with free or glued discs), its bonds and its disc-wall contacts: every
// row of the contacts file that touches it.
//   coordination            Z = sum n_i / N
//   mechanical coordination Z_m = sum_{n_i >= 2} n_i / N_{n_i >= 2}, i.e. (2C - N_1) / (N - N_0 - N_1)
//                           (Thornton 2000, Geotechnique 50(1); YADE's avgNumInteractions(skipFree)):
//                           the discs with fewer than two links (rattlers) left out
//   rattler fraction        (N_0 + N_1) / N
//   sliding fraction        the disc-disc contacts at the Coulomb limit (the contacts file's
//                           `sliding`) over all disc-disc contacts (bonds and wall contacts excluded)
//   fabric tensor           F = (1/N_c) sum n (x) n over the disc-disc contacts (not bonds: they are
//                           a cluster's inside; not walls), trace 1 (Satake 1982; Oda 1982). With
//                           the contact-normal density E(theta) = (1 + a cos 2(theta - theta_a)) / (2 pi)
//                           (Rothenburg & Bathurst 1989, Geotechnique 39(4)): anisotropy
//                           a = 2 (F_1 - F_2) (its principal values), direction theta_a of the major
//                           principal axis, degrees from +x in (-90, 90].
// Contacts between two glued discs belong to their wall and are not counted. Per band: the free
// discs whose centre the band holds, the contacts and bonds whose contact point it holds. A measure
// of an empty set is 0.
#include <cstddef>
#include <vector>

#include "observe/granular_sample.hpp"
#include "observe/layer_bands.hpp"

namespace dem2d {

struct Fabric {
  double xx = 0, xy = 0, yy = 0;  // trace 1 (all 0 without contacts)
  double anisotropy() const;
  double direction_deg() const;
};

struct ContactNetwork {
  std::size_t discs = 0;        // free discs counted
  std::size_t link_ends = 0;    // sum n_i
  std::size_t rattlers = 0;     // free discs with n_i < 2
  std::size_t mechanical_ends = 0;  // sum n_i over the others
  std::size_t contacts = 0;     // disc-disc contacts
  std::size_t sliding = 0;      // of them at the Coulomb limit
  std::size_t bonds = 0;
  Fabric fabric;
  double coordination() const;
  double coordination_mechanical() const;
  double rattler_fraction() const;
  double sliding_fraction() const;
};

ContactNetwork contact_network(const GranularSample& s);
std::vector<ContactNetwork> band_networks(const GranularSample& s, const std::vector<Band>& bands);

}  // namespace dem2d
