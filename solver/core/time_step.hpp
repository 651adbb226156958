#pragma once
// Critical time step of the explicit central-difference scheme.
//
// One contact between bodies of inverse masses 1/m_i, 1/m_j is a one-degree-of-freedom oscillator
// in each of its two directions:
//   normal:     omega_n^2 = kn (1/m_i + 1/m_j)
//   tangential: omega_t^2 = kt (1/m_i + r_i^2/I_i + 1/m_j + r_j^2/I_j) = 3 kt (1/m_i + 1/m_j) for discs
//               (the contact point also moves by rotation; I = m r^2 / 2 gives r^2/I = 2/m)
// (a wall has 1/m = 0). Central difference with the dashpot evaluated at the half-step velocity
//   x_{n+1} - 2 x_n + x_{n-1} = -(w h)^2 x_n - 2 zeta (w h) (x_n - x_{n-1})
// has the characteristic polynomial z^2 + (W^2 + 2 zeta W - 2) z + (1 - 2 zeta W), W = w h, whose
// roots stay in the unit circle (Jury test) iff  W < 2 (sqrt(1 + zeta^2) - zeta)  (and zeta W < 1,
// implied). Hence  dt_crit = (2 / omega) (sqrt(1 + zeta^2) - zeta), minimised over the modes present.
// The dashpots use the translational effective mass (c = 2 zeta sqrt(k m_eff)), so the tangential
// mode, whose mass is m_eff / 3, is damped at sqrt(3) zeta_t: that is the ratio its bound uses.
// The bound is exact for an isolated contact; a disc with several contacts is stiffer, so scenes use
// a fraction of dt_crit (see the scene reference, time.dt_fraction).

namespace dem2d {

// dt_crit for one mode of angular frequency omega and damping ratio zeta.
double critical_step(double omega, double zeta);

// Smallest critical step of a contact between two bodies (inv_m = 0 for a wall).
double contact_critical_step(double kn, double kt, double zeta_n, double zeta_t, double inv_m_i,
                             double inv_m_j);

}  // namespace dem2d
