#pragma once
// What a contact law returns for one contact and one step, and the dashpot of a damping ratio: the
// parts every law of the registry (contact/contact_laws.hpp) shares.
#include <cmath>

namespace dem2d {

// T: double, or Lanes (contact/lanes.hpp) for a pass that computes two contacts at once.
template <class T = double>
struct ContactForce {
  T fn{};             // normal force magnitude, N (>= 0)
  T ft{};             // tangential force on body j along t, N
  T friction_work{};  // sliding work of Eq. 2, |ft| d_delta_s this step, J (>= 0)
  T friction_dissipation{};  // the same slip, trapezoidal in the force (energy audit), J (>= 0)
  T viscous_work{};   // energy taken by both dashpots this step, J (>= 0)
};

// Dashpot coefficient for a damping ratio: c = 2 zeta sqrt(k m_eff).
inline double dashpot(double zeta, double k, double m_eff) { return 2.0 * zeta * std::sqrt(k * m_eff); }
// The same per unit sqrt(m_eff), c / sqrt(m_eff) = 2 zeta sqrt(k): the force passes keep sqrt(m_eff)
// per pair and multiply (a pass's constant, so the pair loop takes no square root).
inline double dashpot_per_root_mass(double zeta, double k) { return 2.0 * zeta * std::sqrt(k); }

}  // namespace dem2d
