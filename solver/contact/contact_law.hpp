#pragma once
// The extra-cluster contact law (paper section I.A; docs/design.md section 2.2).
//
// Normal: linear spring + dashpot with NO TENSION:
//   fn = max(0, kn * delta + cn * delta_dot)          (compression positive)
// The clamp acts on the TOTAL normal force, so the dashpot never pulls the discs together; the
// contact therefore ends when the force (not the overlap) returns to zero (Schwager & Poschel 2007).
//
// Tangential: linear spring kt on the accumulated tangential displacement xi (a scalar along the
// current tangent t = (-n_y, n_x): in 2D this keeps the stored displacement in the current tangent
// direction), plus a dashpot ct, capped by Coulomb's limit |ft| <= mu fn:
//   trial xi' = xi + vt dt
//   if |kt xi'| > mu fn : sliding. ft = -mu fn sign(xi'), the spring is reset to the Coulomb limit
//                         (xi = -ft / kt), the dashpot is off; the plastic (sliding) displacement
//                         increment is d_delta_s = |xi' - xi|, and the sliding work of Eq. 2 is
//                         dW = |ft| d_delta_s (exact for a slip at the limit after the trial
//                         spring passed it). The energy audit books the same slip with the
//                         trapezoid rule in the force, dD = (|ft| + f_prev) / 2 * d_delta_s
//                         (f_prev: the spring force at the start of the step along the sliding
//                         direction; dD >= 0 kept): for that form spring energy + dD balances the
//                         trapezoidal work of the contact force exactly, as the leapfrog's kinetic
//                         energy does, where dW leaves a first-order residual wherever fn varies
//                         during sliding. The two differ by (|ft| - f_prev) / 2 * d_delta_s.
//   else                : sticking. ft = -kt xi' - ct vt, clipped to [-mu fn, mu fn] (the clip only
//                         shortens the dashpot part, so it stays dissipative).
// ft is the tangential force on the second body j (along t); body i receives the opposite.
#include <cmath>

namespace dem2d {

struct ContactLaw {
  double kn = 0, kt = 0, mu = 0;  // N/m, N/m, -
  double zeta_n = 0, zeta_t = 0;  // damping ratios: cn = 2 zeta_n sqrt(kn m_eff), ct likewise with kt
};

struct ContactForce {
  double fn = 0;             // normal force magnitude, N (>= 0)
  double ft = 0;             // tangential force on body j along t, N
  double friction_work = 0;  // sliding work of Eq. 2, |ft| d_delta_s this step, J (>= 0)
  double friction_dissipation = 0;  // the same slip, trapezoidal in the force (energy audit), J (>= 0)
  double viscous_work = 0;   // energy taken by both dashpots this step, J (>= 0)
};

// delta: overlap (m, > 0 in contact); delta_dot: closing rate (m/s); vt: tangential relative
// velocity of j w.r.t. i at the contact point along t (m/s); xi: tangential history (updated).
inline ContactForce contact_force(double delta, double delta_dot, double vt, double dt, double cn,
                                  double ct, const ContactLaw& law, double& xi) {
  ContactForce f;
  const double spring_n = law.kn * delta;
  f.fn = spring_n + cn * delta_dot;
  if (f.fn < 0.0) f.fn = 0.0;  // no tension: the dashpot never pulls
  f.viscous_work = (f.fn - spring_n) * delta_dot * dt;

  const double spring_prev = -law.kt * xi;
  xi += vt * dt;
  const double limit = law.mu * f.fn;
  const double spring_t = -law.kt * xi;
  if (std::fabs(spring_t) > limit) {
    f.ft = spring_t > 0 ? limit : -limit;
    const double xi_reset = -f.ft / law.kt;
    const double prev_along = spring_t > 0 ? spring_prev : -spring_prev;
    const double slip = std::fabs(xi - xi_reset);
    f.friction_work = limit * slip;
    const double d = 0.5 * (limit + prev_along) * slip;
    f.friction_dissipation = d > 0 ? d : 0.0;
    xi = xi_reset;
  } else {
    double ft = spring_t - ct * vt;
    if (ft > limit) ft = limit;
    if (ft < -limit) ft = -limit;
    f.ft = ft;
    f.viscous_work -= (ft - spring_t) * vt * dt;
  }
  return f;
}

// Elastic energy stored in a contact: kn delta^2 / 2 + kt xi^2 / 2.
inline double contact_elastic_energy(double delta, double xi, const ContactLaw& law) {
  return 0.5 * law.kn * delta * delta + 0.5 * law.kt * xi * xi;
}

// Dashpot coefficient for a damping ratio: c = 2 zeta sqrt(k m_eff).
inline double dashpot(double zeta, double k, double m_eff) { return 2.0 * zeta * std::sqrt(k * m_eff); }
// The same per unit sqrt(m_eff), c / sqrt(m_eff) = 2 zeta sqrt(k): the force passes keep sqrt(m_eff)
// per pair and multiply (a pass's constant, so the pair loop takes no square root).
inline double dashpot_per_root_mass(double zeta, double k) { return 2.0 * zeta * std::sqrt(k); }

}  // namespace dem2d
