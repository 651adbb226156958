#pragma once
// Relative motion of two discs i, j at their shared contact point, as the dashpots and the tangential
// spring of contacts (linear_spring_law.hpp) and bonds (bonds.hpp) see it over the step n-1 -> n.
//
// Contact point: on the line of centres, midway between the two surfaces, so the lever arms are
//   a_i = (d + r_i - r_j) / 2,   a_j = (d + r_j - r_i) / 2,   a_i + a_j = d = |x_j - x_i|
// (for an overlap delta: a = r - delta/2, the middle of the overlap; for a stretched bond the middle of
// the gap). One rule for contacts and bonds (a bond that breaks becomes a contact with the same
// arms), no division. Because the arms add up to d, the pair's forces (+F on j, -F on i, torque
// -a ft on each) have zero net moment: with the central difference, L = sum m x_n x v_{n-1/2} +
// I omega_{n-1/2} is then conserved to round-off (L_{n+1} - L_n = dt sum (x_n x F_n + tau_n)).
//
// Rates, from the whole-step centre vector d_n and the half-step relative velocity
// dv = v_j - v_i at n-1/2 (so d_{n-1} = d_n - dv dt exactly):
//   closing rate   delta_dot = -(|d_n|^2 - |d_{n-1}|^2) / (2 dt |d_n|) = -dv.n + dt |dv|^2 / (2 |d_n|)
//   slip rate      vt = |d_n| phi / dt - (a_i omega_i + a_j omega_j),  phi = angle from d_{n-1} to d_n
//                    (|d_n| phi / dt = dv.t in the limit; dv.t = |d_n| tan(phi) / ((1 - w) dt))
// The closing rate vanishes exactly (to round-off) whenever the distance is unchanged (rigid-body
// translation or rotation of the pair in the scheme: |d_{n-1}| = |d_n|). The slip rate uses
// phi = u (1 + w - u^2/3) + O(phi^5) (tan(phi) = (d_{n-1} x d_n) / (d_{n-1} . d_n) = u / (1 - w),
// u = dt (dv.t) / |d_n|, w = dt (dv.n) / |d_n|; three flops: the exact arctangent with its division
// measured up to ~30 % slower on the benchmark on this shared, noisy machine): in a rigid
// rotation in which the discs and the line of centres turn by phi per step it reads |d| Omega
// O(phi^4), so a damped pair settles into a rotation in which the law sees no slip at all, with the
// discs' spin and the orbit rate equal to O(phi^4) (the radius arms made them differ by the bond
// strain). The usual dv.n (half-step velocity on the whole-step normal) reads a rigid rotation at
// rate Omega as closing at |d| Omega^2 dt / 2: a dashpot force and a booked dissipation that do not
// exist, first order in dt. As dt -> 0 both rates tend to the usual ones. The slip correction is not
// optional: with plain dv.t (error phi^2/6) the undamped dimer of tests/unit/test_momentum_balance.cpp
// (1 % stretch, discs at 0.5 and 2 times the orbit rate, phi ~ 0.01 per step) blows up.
// Cost (dem2d bench --state, N = 2700, best of 3, nice'd, this shared machine): 28.6 -> 24.3 M
// particle-steps/s (with the energy audit 26.4 -> 22.4 M) against the radius-arm code; 32.7 M
// without the slip correction.
// The power of the pair force stays fn delta_dot + ft vt, with the same arms as its torques.
#include <cmath>

namespace dem2d {

// |d_n| phi / dt divided by dv.t, to second order: atan(T) / T / (1 - w) = 1 + w - u^2/3 + O(phi^4)
// (T = u / (1 - w); in a rigid rotation u = sin phi, w = 1 - cos phi). The exact form (a division
// and an arctangent per contact) cost about 30 % of the benchmark's step.
// T: double, or a SIMD pack of doubles (the bond pass computes two bonds at once, sim/bond_pass.cpp:
// element-wise IEEE operations in the same order, so each lane has the bits of the scalar form).
template <class T>
inline T line_rotation_factor(T u, T w) { return 1.0 + w - u * u * (1.0 / 3); }

template <class T = double>
struct PairRates {
  T delta_dot;  // closing rate, m/s
  T vt;         // slip of j relative to i at the contact point along t = (-ny, nx), m/s
  T ai, aj;     // lever arms, m
};

// nx, ny: unit vector from i to j; inv_d = 1/|d_n|; rvx, rvy: v_j - v_i at n-1/2; dt: 0 for F_0.
template <class T>
inline PairRates<T> pair_rates(T nx, T ny, T d, T inv_d, T rvx, T rvy, T ri, T rj, T omi, T omj, double dt) {
  const T vn = rvx * nx + rvy * ny, vtl = -rvx * ny + rvy * nx;
  const T h = dt * inv_d;
  PairRates<T> p;
  p.delta_dot = -vn + 0.5 * h * (rvx * rvx + rvy * rvy);
  p.ai = 0.5 * (d + ri - rj);
  p.aj = d - p.ai;
  p.vt = vtl * line_rotation_factor(h * vtl, h * vn) - (omi * p.ai + omj * p.aj);
  return p;
}

}  // namespace dem2d
