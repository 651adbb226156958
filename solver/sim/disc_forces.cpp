// The hot loops: disc-disc contact forces over the half neighbour list, and the central-difference
// kick and drift of every disc (see simulation.hpp).
#include <algorithm>
#include <cmath>
#include <variant>

#include "contact/lanes.hpp"
#include "contact/pair_kinematics.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

namespace {

// What the pair pass reads and writes (the simulation's packed arrays; S, Fo: its private record types).
template <class S, class Fo, class Touching>
struct PairPass {
  std::size_t pairs;
  const S* P;
  Fo* F;
  double* sw;
  const std::int32_t *owner, *partner;
  double* hist;
  const double* msq;
  double dt, w, half_w, olim;
  Touching& t;
  // results: the blow-up rule's last pair, the sums of the ledger
  std::int32_t bad_i = -1, bad_j = -1;
  double friction = 0, sliding = 0, viscous = 0;
};

// The pass in blocks of listed pairs: (1) the pairs of the block whose discs touch, in list order,
// with their centre vector and squared distance (a pair that does not touch loses its history);
// (2) their forces, V::lanes contacts per register (contact/lanes.hpp: each lane has the bits of the
// scalar form). The forces are added contact by contact in list order, as one loop over the list
// adds them: onto the partner j at once, onto the pair's first disc i through running sums added to
// its record when the next contact belongs to another disc. So every force record receives the same
// additions in the same order (a disc without contacts would add +0, which changes no value: a force
// or sliding-work record is never -0, see Simulation::pack_state()).
template <class V, bool Periodic, bool Audit, class Law, class S, class Fo, class Touching>
[[gnu::always_inline]] inline void pair_pass(PairPass<S, Fo, Touching>& q, const Law& law) {
  constexpr int W = lane_count<V>;
  const S* P = q.P;
  Fo* F = q.F;
  double* sw = q.sw;
  double* hist = q.hist;
  const double* msq = q.msq;
  Touching& t = q.t;
  const typename Law::Pass pass = law.pass();
  const double dt = q.dt, w = q.w, half_w = q.half_w;
  double friction = 0, sliding = 0, viscous = 0;
  std::size_t cur = 0;  // the disc whose running sums are open
  double fxi = 0, fyi = 0, tqi = 0, swi = 0;
  for (std::size_t b = 0; b < q.pairs; b += Touching::kBlock) {
    const std::size_t e = std::min(q.pairs, b + Touching::kBlock);
    // (1) the touching pairs of the block
    std::size_t m = 0;
    for (std::size_t k = b; k < e; ++k) {
      const std::int32_t i = q.owner[k], j = q.partner[k];
      const S& pi = P[i];
      const S& pj = P[j];
      double dx = pj.x - pi.x;
      if (Periodic) {
        if (dx > half_w) dx -= w;
        else if (dx < -half_w) dx += w;
      }
      const double dy = pj.y - pi.y;
      const double rs = pi.r + pj.r;
      const double d2 = dx * dx + dy * dy;
      const bool apart = d2 >= rs * rs;
      t.i[m] = i;
      t.j[m] = j;
      t.k[m] = static_cast<std::int32_t>(k);
      t.dx[m] = dx;
      t.dy[m] = dy;
      t.d2[m] = d2;
      m += !apart;
      if (apart && hist[k] != 0.0) hist[k] = 0.0;  // the contact has ended
    }
    for (std::size_t c = m; c % W; ++c) t.repeat(c, m - 1);  // the last register's spare lanes repeat the last contact
    // (2) their forces, W at a time
    for (std::size_t c = 0; c < m; c += W) {
      const S* a[W];
      const S* bj[W];
      std::size_t kk[W];
      for (int l = 0; l < W; ++l) {
        a[l] = &P[t.i[c + l]];
        bj[l] = &P[t.j[c + l]];
        kk[l] = static_cast<std::size_t>(t.k[c + l]);
      }
      const V dx = load<V>(t.dx + c), dy = load<V>(t.dy + c);
      const V ri = gather<V>([&](int l) { return a[l]->r; }), rj = gather<V>([&](int l) { return bj[l]->r; });
      const V d = root(load<V>(t.d2 + c));
      const V inv_d = 1.0 / d;
      const V nx = dx * inv_d, ny = dy * inv_d;  // from i to j
      const V delta = (ri + rj) - d;
      const auto bad = delta > q.olim * choose(rj < ri, rj, ri);  // the blow-up rule: olim * std::min(r_i, r_j)
      // relative motion of j w.r.t. i at the contact point, the middle of the overlap; t = (-ny, nx)
      const V rvx = gather<V>([&](int l) { return bj[l]->vx; }) - gather<V>([&](int l) { return a[l]->vx; });
      const V rvy = gather<V>([&](int l) { return bj[l]->vy; }) - gather<V>([&](int l) { return a[l]->vy; });
      const PairRates<V> pr = pair_rates(nx, ny, d, inv_d, rvx, rvy, ri, rj, gather<V>([&](int l) { return a[l]->om; }),
                                         gather<V>([&](int l) { return bj[l]->om; }), dt);
      V xi = gather<V>([&](int l) { return hist[kk[l]]; });
      const ContactForce<V> f = law.force(pass, delta, pr.delta_dot, pr.vt, dt, gather<V>([&](int l) { return msq[kk[l]]; }), xi);
      // force on j: fn n + ft t; on i the opposite; torque -a ft on each (a_i + a_j = d: no net moment)
      const V fx = f.fn * nx - f.ft * ny, fy = f.fn * ny + f.ft * nx;
      const V tq_i = pr.ai * f.ft, tq_j = pr.aj * f.ft;
      for (int l = 0; l < W && c + l < m; ++l) {
        const std::size_t i = static_cast<std::size_t>(t.i[c + l]), j = static_cast<std::size_t>(t.j[c + l]);
        hist[kk[l]] = xi[l];
        if (bad[l]) {
          q.bad_i = t.i[c + l];
          q.bad_j = t.j[c + l];
        }
        if (i != cur) {
          sw[cur] += swi;
          F[cur].fx += fxi;
          F[cur].fy += fyi;
          F[cur].tq += tqi;
          cur = i;
          fxi = fyi = tqi = swi = 0;
        }
        fxi -= fx[l];
        fyi -= fy[l];
        tqi -= tq_i[l];
        Fo& fj = F[j];
        fj.fx += fx[l];
        fj.fy += fy[l];
        fj.tq -= tq_j[l];
        const double work = f.friction_work[l];
        if (work > 0) {  // Eq. 2: both discs of the contact receive the increment
          swi += work;
          sw[j] += work;
          sliding += work;
        }
        if (Audit) {
          friction += f.friction_dissipation[l];
          viscous += f.viscous_work[l];
        }
      }
    }
  }
  sw[cur] += swi;
  F[cur].fx += fxi;
  F[cur].fy += fyi;
  F[cur].tq += tqi;
  q.friction = friction;
  q.sliding = sliding;
  q.viscous = viscous;
}

// The pass four contacts at a time, compiled for AVX2 (chosen at run time where the CPU has it), and
// two at a time with SSE2 everywhere else: the same bits either way.
template <bool Periodic, bool Audit, class Law, class Q>
__attribute__((target("avx2"))) void pair_pass_avx2(Q& q, const Law& law) {
  pair_pass<Lanes4, Periodic, Audit>(q, law);
}
template <bool Periodic, bool Audit, class Law, class Q>
void pair_pass_sse2(Q& q, const Law& law) {
  pair_pass<Lanes, Periodic, Audit>(q, law);
}

}  // namespace

// The pair pass for the scene's contact law (contact/contact_laws.hpp), chosen once per step: the
// pair loop is compiled for each registered law.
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
  const std::size_t pairs = nlist_.partner().size();
  if (pairs == 0) return;
  PairPass<PackedState, PackedForce, TouchingPairs> q{pairs, packed_.data(), force_.data(), discs.sliding_work.data(), pair_owner_.data(),
                                                      nlist_.partner().data(), nlist_.history().data(), pair_meff_sqrt_.data(), force_dt_,
                                                      settings.periodic_width, 0.5 * settings.periodic_width, settings.max_overlap_fraction,
                                                      touching_};
  if (four_lanes()) pair_pass_avx2<Periodic, Audit>(q, law);
  else pair_pass_sse2<Periodic, Audit>(q, law);
  if (q.bad_i >= 0) {
    bad_i_ = q.bad_i;
    bad_j_ = q.bad_j;
    bad_bond_ = false;
  }
  ledger.friction += q.friction;
  ledger.sliding_work += q.sliding;
  ledger.viscous += q.viscous;
}

// Central-difference kick and drift of every disc from F_n; x and y in the two lanes of an SSE2
// register (each lane the scalar form's operations: v += (F im + g) dt, x += v dt).
template <bool Periodic, bool Gravity>
void Simulation::kick_drift() {
  const std::size_t n = discs.size();
  PackedState* P = packed_.data();
  PackedForce* F = force_.data();
  std::int32_t* image = discs.x_image.data();
  const double dt = settings.dt, gx = settings.gx, gy = settings.gy, w = settings.periodic_width;
  const Lanes g = {gx, gy};
  double v2max = 0, probe = 0, gp = 0;
  for (std::size_t i = 0; i < n; ++i) {
    PackedState& p = P[i];
    PackedForce& f = F[i];
    const Lanes fxy = load<Lanes>(&f.fx);
    const double tq = f.tq;
    store(&f.fx, Lanes{0.0, 0.0});  // the kick clears fx, fy, tq; ii stays
    f.tq = 0;
    const Lanes v = load<Lanes>(&p.vx) + (fxy * p.im + g) * dt;
    store(&p.vx, v);
    p.om += tq * f.ii * dt;
    store(&p.x, load<Lanes>(&p.x) + v * dt);
    if (Periodic) {
      if (p.x >= w) { p.x -= w; ++image[i]; }
      else if (p.x < 0) { p.x += w; --image[i]; }
    }
    p.theta += p.om * dt;
    const double v2 = v[0] * v[0] + v[1] * v[1];
    v2max = v2 > v2max ? v2 : v2max;
    probe += v2 + p.om * p.om;
    if (Gravity) gp += (gx * v[0] + gy * v[1]) / p.im;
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
