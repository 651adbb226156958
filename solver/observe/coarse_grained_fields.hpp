#pragma once
// Coarse-grained continuum fields of a granular sample on a grid (docs/micromechanics.md, section 4;
// Weinhart, Thornton, Luding & Bokhove 2012, "From discrete particles to continuum fields near a
// boundary", Granular Matter 14:289; the kernels: observe/cg_kernel.hpp). Every field is the average
// over a grid cell of the point field, in which each disc is a point mass at its centre:
//   density          rho = (1/t) sum_i m_i phi(r - r_i)                                   kg/m^3
//   velocity         V = j / rho,   j = (1/t) sum_i m_i v_i phi(r - r_i)                   m/s
//   solid fraction   nu = sum_i pi r_i^2 phi(r - r_i)                                     -
//   kinetic stress   sigma^k_ab = (1/t) sum_i m_i v'_ia v'_ib phi(r - r_i),  v' = v_i - V  Pa
//   contact stress   sigma^c_ab = (1/t) sum_links F_a l_b int_0^1 phi(r - r_0 - s l) ds    Pa
//   wall force       b = (1/t) sum_wall rows F phi(r - c)                                 N/m^3
// (t the thickness; a link's force F on body j, its branch vector l from r_0 = the centre of body i,
// or for a wall row from its contact point c, to the centre of body j, as in
// observe/love_weber_stress.hpp; compression positive). The walls enter as boundary tractions:
// their contacts' branch segments, from the contact point to the disc, carry stress, and their
// forces appear as the force density b at the contact points, so that
//   d rho / dt + div(rho V) = 0,    d(rho V)/dt + div(rho V V) = -div(sigma^c + sigma^k) + rho g + b
// away from glued discs (their glue is no link). The cell average of a point term is its exact
// integral over the cell (a product of the 1D kernel's integrals); the line integral of a link is
// Gauss-Legendre in s on the pieces between the kinks of the cell weights (exact for Lucy, to
// round-off for the Gaussian).
#include <vector>

#include "observe/cg_kernel.hpp"
#include "observe/granular_sample.hpp"

namespace dem2d {

struct CgGrid {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0, dx = 0, dy = 0;  // the lower-left corner and the cell size, m
  double periodic_width = 0;              // > 0: periodic in x, the grid spans [x0, x0 + W) = [x0, x0 + nx dx)
  std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  double x(int i) const { return x0 + (i + 0.5) * dx; }  // cell centres
  double y(int j) const { return y0 + (j + 0.5) * dy; }
};

// nx x ny cells over the sample: x over [0, W) when periodic, else over the discs' extent; y over
// the extent of the disc centres and the wall contacts' points; both widened by the kernel's cutoff
// where not periodic, so that every kernel of a disc or a branch segment lies inside the grid.
CgGrid cg_grid(const GranularSample& s, int nx, int ny, const CgKernel& k);

struct CgFields {
  CgGrid grid;
  CgKernel kernel;
  // one value per cell, cell (i, j) at index i + nx j
  std::vector<double> density, velocity_x, velocity_y, solid_fraction;
  std::vector<double> contact_xx, contact_xy, contact_yx, contact_yy;
  std::vector<double> kinetic_xx, kinetic_xy, kinetic_yy;
  std::vector<double> wall_fx, wall_fy;
};

CgFields coarse_grain(const GranularSample& s, const CgGrid& g, const CgKernel& k);

// The mass of each cell, sum_i m_i (integral of phi over the cell), kg (cell (i, j) at i + nx j).
std::vector<double> cell_masses(const GranularSample& s, const CgGrid& g, const CgKernel& k);

// The kernel mass flux through the cell faces, kg/s: x faces (face i of row j at x0 + i dx, index
// i + (nx + 1) j; periodic: face nx is face 0) sum_i m_i v_x,i g(X - x_i) (G(y_j+1 - y_i) - G(y_j - y_i)),
// and y faces alike (face j of column i at y0 + j dy, index i + nx j). Then exactly
//   d/dt (cell mass) = flux in - flux out   (the continuity equation integrated over the cell).
struct CgFaceFluxes {
  std::vector<double> x, y;
};
CgFaceFluxes mass_fluxes(const GranularSample& s, const CgGrid& g, const CgKernel& k);

}  // namespace dem2d
