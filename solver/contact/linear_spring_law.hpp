#pragma once
// The linear contact law, "linear" in the registry (contact/contact_laws.hpp): the paper's
// extra-cluster contact law (paper section I.A; docs/design.md section 2.2).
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
#include <string_view>

#include "contact/contact_force.hpp"
#include "contact/lanes.hpp"
#include "core/time_step.hpp"
#include "io/toml_reader.hpp"

namespace dem2d {

struct LinearSpringLaw {
  static constexpr std::string_view name = "linear";
  double kn = 0, kt = 0, mu = 0;  // N/m, N/m, -
  double zeta_n = 0, zeta_t = 0;  // damping ratios: cn = 2 zeta_n sqrt(kn m_eff), ct likewise with kt

  // The keys of a [material], [[wall]] or [bond_material] table (docs/scene_reference.md). Without a
  // fallback every key but tangential_damping_ratio (default: damping_ratio) is required; with one,
  // a key not given keeps the fallback's value.
  static LinearSpringLaw read(TomlTable& t, const LinearSpringLaw* fallback) {
    LinearSpringLaw law;
    auto num = [&](const char* key, double LinearSpringLaw::*field, Range range) {
      law.*field = fallback ? t.number(key, (*fallback).*field, range) : t.number(key, range);
    };
    num("kn_N_m", &LinearSpringLaw::kn, Range::positive());
    num("kt_N_m", &LinearSpringLaw::kt, Range::positive());
    num("friction", &LinearSpringLaw::mu, Range::non_negative());
    num("damping_ratio", &LinearSpringLaw::zeta_n, Range::closed(0, 1));
    const double zeta_t = fallback && !t.has("damping_ratio") ? fallback->zeta_t : law.zeta_n;
    law.zeta_t = t.number("tangential_damping_ratio", zeta_t, Range::closed(0, 1));
    return law;
  }

  // A force pass's constants: both dashpots per unit sqrt(m_eff).
  struct Pass {
    double cn0, ct0;
  };
  Pass pass() const { return {dashpot_per_root_mass(zeta_n, kn), dashpot_per_root_mass(zeta_t, kt)}; }

  // The hot form: one contact of sqrt(m_eff) = meff_sqrt over the step dt (T: double, or Lanes for
  // two contacts at once, contact/lanes.hpp).
  template <class T>
  ContactForce<T> force(const Pass& p, T delta, T delta_dot, T vt, double dt, T meff_sqrt, T& xi) const {
    return force_with_dashpots(delta, delta_dot, vt, dt, p.cn0 * meff_sqrt, p.ct0 * meff_sqrt, xi);
  }
  // The force at this instant (dt = 0: the history is not advanced), for output files.
  ContactForce<> force_now(double delta, double delta_dot, double vt, double m_eff, double xi) const {
    return force_with_dashpots(delta, delta_dot, vt, 0.0, dashpot(zeta_n, kn, m_eff), dashpot(zeta_t, kt, m_eff), xi);
  }
  // At Coulomb's limit (sliding), as the contacts file reports it.
  bool sliding(const ContactForce<>& c) const { return c.fn > 0 && mu > 0 && std::fabs(c.ft) >= (1 - 1e-12) * mu * c.fn; }

  // delta: overlap (m, > 0 in contact); delta_dot: closing rate (m/s); vt: tangential relative
  // velocity of j w.r.t. i at the contact point along t (m/s); cn, ct: the dashpots (N s/m);
  // xi: tangential history (updated). Both branches (sliding, sticking) are computed and one is
  // chosen, so that two lanes can take different ones; each value is the branch's own IEEE result.
  template <class T>
  ContactForce<T> force_with_dashpots(T delta, T delta_dot, T vt, double dt, T cn, T ct, T& xi) const {
    const T zero = splat<T>(0.0);
    ContactForce<T> f;
    const T spring_n = kn * delta;
    const T fn = spring_n + cn * delta_dot;
    f.fn = choose(fn < zero, zero, fn);  // no tension: the dashpot never pulls
    const T viscous_n = (f.fn - spring_n) * delta_dot * dt;

    const T spring_prev = -kt * xi;
    const T xi_trial = xi + vt * dt;
    const T limit = mu * f.fn;
    const T spring_t = -kt * xi_trial;
    const auto slide = magnitude(spring_t) > limit;
    // sliding: at the limit, the spring reset to it
    const auto positive = spring_t > zero;
    const T ft_slide = choose(positive, limit, -limit);
    const T xi_reset = -ft_slide / kt;
    const T prev_along = choose(positive, spring_prev, -spring_prev);
    const T slip = magnitude(xi_trial - xi_reset);
    const T d = 0.5 * (limit + prev_along) * slip;
    // sticking: spring and dashpot, clipped to the limit
    T ft = spring_t - ct * vt;
    ft = choose(ft > limit, limit, ft);
    ft = choose(ft < -limit, -limit, ft);
    f.ft = choose(slide, ft_slide, ft);
    f.friction_work = choose(slide, limit * slip, zero);
    f.friction_dissipation = choose(slide, choose(d > zero, d, zero), zero);
    f.viscous_work = choose(slide, viscous_n, viscous_n - (ft - spring_t) * vt * dt);
    xi = choose(slide, xi_reset, xi_trial);
    return f;
  }

  // Elastic energy stored in a contact: kn delta^2 / 2 + kt xi^2 / 2.
  double elastic_energy(double delta, double xi) const { return 0.5 * kn * delta * delta + 0.5 * kt * xi * xi; }
  // The normal spring's energy alone, kn delta^2 / 2 (what a contact keeps when its history is lost).
  double normal_energy(double delta) const { return 0.5 * kn * delta * delta; }
  // The springs' forces (N): kn delta and kt |xi|.
  double normal_spring_force(double delta) const { return kn * delta; }
  double tangential_spring_force(double xi) const { return kt * std::fabs(xi); }
  // The stiffness a servo platen's gain is bounded by (boundaries/servo.hpp), N/m.
  double normal_stiffness() const { return kn; }
  // The critical step of one contact between bodies of inverse masses inv_m_i, inv_m_j (core/time_step.hpp).
  double critical_step(double inv_m_i, double inv_m_j) const { return contact_critical_step(kn, kt, zeta_n, zeta_t, inv_m_i, inv_m_j); }
};

}  // namespace dem2d
