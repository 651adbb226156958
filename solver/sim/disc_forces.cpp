// The hot loops: disc-disc contact forces over the half neighbour list, and the central-difference
// kick and drift of every disc (see simulation.hpp).
#include <cmath>
#include <variant>

#include "contact/pair_kinematics.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

// The pair pass for the scene's contact law (contact/contact_laws.hpp), chosen once per step: the
// pair loop below is compiled for each registered law.
void Simulation::disc_forces() {
  const bool periodic = settings.periodic_width > 0, audit = settings.energy_audit;
  std::visit(
      [&](const auto& law) {
        if (periodic) audit ? disc_forces<true, true>(law) : disc_forces<true, false>(law);
        else audit ? disc_forces<false, true>(law) : disc_forces<false, false>(law);
      },
      settings.disc_law);
}

template <bool Periodic, bool Audit, class Law>
void Simulation::disc_forces(const Law law) {  // a copy: the loop's stores cannot alias it
  const std::size_t n = discs.size();
  PackedState* P = packed_.data();
  PackedForce* F = force_.data();
  double* sw = discs.sliding_work.data();
  const std::int32_t* start = nlist_.start().data();
  const std::int32_t* partner = nlist_.partner().data();
  double* hist = nlist_.history().data();
  const double* msq = pair_meff_sqrt_.data();
  const typename Law::Pass pass = law.pass();
  const double dt = force_dt_, w = settings.periodic_width, half_w = 0.5 * w;
  const double olim = settings.max_overlap_fraction;
  double friction = 0, sliding = 0, viscous = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const PackedState pi = P[i];
    double fxi = 0, fyi = 0, tqi = 0, swi = 0;
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[k]);
      const PackedState& pj = P[j];
      double dx = pj.x - pi.x;
      if (Periodic) {
        if (dx > half_w) dx -= w;
        else if (dx < -half_w) dx += w;
      }
      const double dy = pj.y - pi.y;
      const double rs = pi.r + pj.r;
      const double d2 = dx * dx + dy * dy;
      if (d2 >= rs * rs) {
        if (hist[k] != 0.0) hist[k] = 0.0;  // the contact has ended
        continue;
      }
      const double d = std::sqrt(d2);
      const double inv_d = 1.0 / d;
      const double nx = dx * inv_d, ny = dy * inv_d;  // from i to j
      const double delta = rs - d;
      if (delta > olim * std::min(pi.r, pj.r)) {
        bad_i_ = static_cast<std::int32_t>(i);
        bad_j_ = static_cast<std::int32_t>(j);
        bad_bond_ = false;
      }
      // relative motion of j w.r.t. i at the contact point, the middle of the overlap; t = (-ny, nx)
      const PairRates pr = pair_rates(nx, ny, d, inv_d, pj.vx - pi.vx, pj.vy - pi.vy, pi.r, pj.r, pi.om, pj.om, dt);
      const double meff_sqrt = msq[k];  // sqrt(m_eff), m_eff = 1 / (1/m_i + 1/m_j)
      const ContactForce c = law.force(pass, delta, pr.delta_dot, pr.vt, dt, meff_sqrt, hist[k]);
      // force on j: fn n + ft t; on i the opposite; torque -a ft on each (a_i + a_j = d: no net moment)
      const double Fx = c.fn * nx - c.ft * ny, Fy = c.fn * ny + c.ft * nx;
      fxi -= Fx;
      fyi -= Fy;
      tqi -= pr.ai * c.ft;
      PackedForce& fj = F[j];
      fj.fx += Fx;
      fj.fy += Fy;
      fj.tq -= pr.aj * c.ft;
      if (c.friction_work > 0) {  // Eq. 2: both discs of the contact receive the increment
        swi += c.friction_work;
        sw[j] += c.friction_work;
        sliding += c.friction_work;
      }
      if (Audit) {
        friction += c.friction_dissipation;
        viscous += c.viscous_work;
      }
    }
    sw[i] += swi;
    F[i].fx += fxi;
    F[i].fy += fyi;
    F[i].tq += tqi;
  }
  ledger.friction += friction;
  ledger.sliding_work += sliding;
  ledger.viscous += viscous;
}

// Central-difference kick and drift of every disc from F_n.
template <bool Periodic, bool Gravity>
void Simulation::kick_drift() {
  const std::size_t n = discs.size();
  PackedState* P = packed_.data();
  PackedForce* F = force_.data();
  std::int32_t* image = discs.x_image.data();
  const double dt = settings.dt, gx = settings.gx, gy = settings.gy, w = settings.periodic_width;
  double v2max = 0, probe = 0, gp = 0;
  for (std::size_t i = 0; i < n; ++i) {
    PackedState& p = P[i];
    const PackedForce fi = F[i];
    F[i].fx = F[i].fy = F[i].tq = 0;
    const double ii = fi.ii;
    p.vx += (fi.fx * p.im + gx) * dt;
    p.vy += (fi.fy * p.im + gy) * dt;
    p.om += fi.tq * ii * dt;
    p.x += p.vx * dt;
    p.y += p.vy * dt;
    if (Periodic) {
      if (p.x >= w) { p.x -= w; ++image[i]; }
      else if (p.x < 0) { p.x += w; --image[i]; }
    }
    p.theta += p.om * dt;
    const double v2 = p.vx * p.vx + p.vy * p.vy;
    v2max = v2 > v2max ? v2 : v2max;
    probe += v2 + p.om * p.om;
    if (Gravity) gp += (gx * p.vx + gy * p.vy) / p.im;
  }
  vmax2_ = v2max;
  finite_probe_ = probe;
  gravity_power_ = gp;
}

template void Simulation::kick_drift<true, true>();
template void Simulation::kick_drift<true, false>();
template void Simulation::kick_drift<false, true>();
template void Simulation::kick_drift<false, false>();

}  // namespace dem2d
