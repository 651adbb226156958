#pragma once
// The coarse-graining kernels (docs/micromechanics.md, section 4; Weinhart, Thornton, Luding &
// Bokhove 2012, Granular Matter 14:289): separable, phi(x, y) = g(x) g(y), with g a 1D kernel of
// unit integral and standard deviation `width` w:
//   gauss: g(u) = exp(-u^2 / (2 w^2)) / (sqrt(2 pi) w erf(3 / sqrt 2)) for |u| <= 3 w, else 0
//          (the Gaussian cut at 3 widths along each axis and renormalised; uncut, g(x) g(y) is the
//          radial 2D Gaussian)
//   lucy:  g(u) = 5 / (4 c) (1 + 3 |u| / c) (1 - |u| / c)^3 for |u| < c, else 0, with the cutoff
//          c = sqrt(21 / 2) w (= 3.24 w) that gives it the standard deviation w (Lucy 1977,
//          Astron. J. 82; its second moment is 2 c^2 / 21)
// Separable kernels integrate exactly over a grid cell (products of the 1D integral G), so cell
// averages of the fields hold the particles' mass to round-off.
#include <string>

namespace dem2d {

struct CgKernel {
  enum Type { gauss, lucy };
  Type type = gauss;
  double width = 0;  // m, the standard deviation per axis
  double cutoff() const;                  // the half-width of the support, m
  double density(double u) const;         // g(u), 1/m
  double integral(double u) const;        // G(u) = integral of g from -infinity to u, in [0, 1]
  const char* name() const { return type == gauss ? "gauss" : "lucy"; }
};

}  // namespace dem2d
