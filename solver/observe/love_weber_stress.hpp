#pragma once
// The Love-Weber stress tensor of a granular sample (docs/micromechanics.md, section 1), in Pa,
// COMPRESSION POSITIVE (the soil-mechanics sign: a compressed sample has positive normal stresses):
//
//   sigma_ab = sigma^c_ab + sigma^k_ab
//   sigma^c_ab = (1/V) sum_links F_a l_b     (Love 1927; Weber 1966; Christoffersen, Mehrabadi,
//                                             Nemat-Nasser 1981, J. Appl. Mech. 48)
//   sigma^k_ab = (1/V) sum_discs m v'_a v'_b (the kinetic part; v' = v - the mass-weighted mean
//                                             velocity of the discs counted)
//
// F is the force on body j of a link (observe/granular_sample.hpp) and l its branch vector from
// body i to body j: for a disc-disc contact or a bond the vector between the centres (periodic
// image taken into account), for a disc-wall contact the vector from the contact point to the disc's
// centre. a is the force component, b the branch one: sigma_xy is the x force per area on planes of
// normal y (the shear stress of the shear cell), sigma_yx the y force on planes of normal x; the two
// differ by the discs' couple stresses and rotational inertia, and agree in equilibrium.
// V = width x height x thickness:
//   width: the periodic width, or the discs' extent in x without a periodic seam;
//   height: the distance between the lines of action of the boundary's vertical forces when the
//     sample is loaded from below and from above: the walls are grouped by the sign of the vertical
//     force they exert on the discs (up: below the sample, down: above it), each group's force acts
//     at the force-weighted mean height of its points of action (the contact points of its wall
//     rows, and the centres of the discs glued to a wall, where the glue holds them), and the height
//     is the top group's minus the bottom group's. In static equilibrium without gravity this makes
//     sigma_yy exactly the boundary's normal force over width x thickness (the boundary-average form
//     of the Love-Weber stress). Otherwise (no load from one side) the discs' extent in y.
// The glued discs are discs of the sample for the stress: their links are counted like any other,
// and the glue acts at their centres (no branch vector).
//
// Per band (observe/layer_bands.hpp): each link's term counts with the fraction of its branch
// segment inside the band (from the centre of i to the centre of j; wall rows: from the contact point
// to the disc's centre), the kinetic part over the discs whose centre the band holds (v' about their
// own mean), and V is the band's area times the thickness: the box-kernel form of the coarse-grained
// stress (Weinhart, Thornton, Luding, Bokhove 2012, Granular Matter 14), which balances momentum
// band by band.
//
// The 2D invariants (compression positive):  p = (sigma_xx + sigma_yy) / 2,
//   q = sqrt(((sigma_xx - sigma_yy) / 2)^2 + ((sigma_xy + sigma_yx) / 2)^2)
// (the centre and radius of Mohr's circle of the symmetric part: p = (s1 + s2)/2, q = (s1 - s2)/2 of
// its principal stresses; q/p is the sine of the mobilised friction angle).
#include <vector>

#include "observe/granular_sample.hpp"
#include "observe/layer_bands.hpp"

namespace dem2d {

struct StressTensor {
  double xx = 0, xy = 0, yx = 0, yy = 0;  // Pa
  double p() const { return 0.5 * (xx + yy); }
  double q() const;
};

struct SampleStress {
  StressTensor contact, kinetic;  // Pa
  double width = 0, height = 0;   // m, of V
  StressTensor total() const { return {contact.xx + kinetic.xx, contact.xy + kinetic.xy, contact.yx + kinetic.yx, contact.yy + kinetic.yy}; }
};

// The sample's width (periodic width, or the discs' extent in x), m.
double sample_width(const GranularSample& s);
// The height of V (above), m.
double sample_height(const GranularSample& s);

SampleStress sample_stress(const GranularSample& s);
std::vector<SampleStress> band_stress(const GranularSample& s, const std::vector<Band>& bands);

}  // namespace dem2d
