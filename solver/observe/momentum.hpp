#pragma once
// Linear and angular momentum of the discs in the central-difference scheme's own measure:
//   p_n = sum m v_{n-1/2},   L_n = sum (m x_n x v_{n-1/2} + I omega_{n-1/2})   (about the origin)
// With x_{n+1} = x_n + v_{n+1/2} dt and v_{n+1/2} = v_{n-1/2} + F_n dt / m,
//   L_{n+1} - L_n = dt sum (x_n x F_n + tau_n)      (x_{n+1} x v_{n+1/2} = x_n x v_{n+1/2}),
// so L_n is conserved to round-off exactly when the forces at x_n have zero net moment, and p_n when
// they sum to zero. (The whole-step velocities v_n = v_{n-1/2} + a_n dt / 2 do not give such an
// invariant.) Read after advance() or observe(): Discs holds x_n and v_{n-1/2}. Periodic x unwrapped.
#include "core/discs.hpp"

namespace dem2d {

struct Momentum {
  double px = 0, py = 0;  // kg m/s
  double L = 0;           // kg m^2/s
  double p_scale = 0;     // sum m |v| (what the round-off of p is relative to), kg m/s
  double L_scale = 0;     // sum |m x x v| + |I omega| (likewise for L), kg m^2/s
};

Momentum leapfrog_momentum(const Discs& d, double periodic_width);

}  // namespace dem2d
