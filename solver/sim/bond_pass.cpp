// Intra-cluster bond forces (contact/bonds.hpp): linear elastic, tension allowed, no slider; rates
// and lever arms at the shared contact point of contact/pair_kinematics.hpp. One flat pass over the
// bonds in the order of contact/bond_slots.hpp, several bonds per SIMD register (contact/lanes.hpp:
// four with AVX2 where the CPU has it, else two with SSE2; each lane performs the scalar form's IEEE
// operations in the same order, so a lane's result has the bits of the scalar form). The forces are
// added to both discs at once, bond by bond in slot order. Measured (dem2d bench --n 2700 --repeats
// 3, five runs of each build, each scene's best; clusters-C5A: 2500 discs, 3500 bonds): 24.4 M
// particle-steps/s with the former pass (one bond at a time, forces stored per bond and scattered
// in a second loop) -> 31.6 M with two lanes; plain discs 34.2 M.
#include <cmath>

#include "contact/lanes.hpp"
#include "contact/pair_kinematics.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

namespace {

template <class T>
struct BondOutcome {
  T delta;           // L0 - d, m
  T fn, ft;          // the bond's forces (contact/bonds.hpp), N
  T fx, fy;          // force on the far disc (on the near one the opposite), N
  T tq_near, tq_far; // torques, N m
  T viscous;         // dashpot work this step, J
};

// dx, dy: from the near disc to the far one (minimum image); rvx, rvy: v_far - v_near; xi updated.
template <class T>
inline BondOutcome<T> bond_outcome(T dx, T dy, T rvx, T rvy, T r_near, T r_far, T om_near, T om_far, T rest, T meff_sqrt,
                                   T& xi, double dt, double kn, double kt, double cn0, double ct0) {
  BondOutcome<T> o;
  const T d = root(dx * dx + dy * dy);
  const T inv_d = 1.0 / d;
  const T nx = dx * inv_d, ny = dy * inv_d;
  o.delta = rest - d;  // compression positive, tension negative
  const PairRates<T> pr = pair_rates(nx, ny, d, inv_d, rvx, rvy, r_near, r_far, om_near, om_far, dt);
  const BondForce<T> b = bond_force(o.delta, pr.delta_dot, pr.vt, dt, kn, kt, cn0 * meff_sqrt, ct0 * meff_sqrt, xi);
  o.fn = b.fn;
  o.ft = b.ft;
  o.viscous = b.viscous_work;
  o.fx = b.fn * nx - b.ft * ny;
  o.fy = b.fn * ny + b.ft * nx;
  o.tq_near = -pr.ai * b.ft;
  o.tq_far = -pr.aj * b.ft;
  return o;
}

// the minimum image of dx across the periodic seam
template <class T>
inline T wrap(T dx, double w, double half_w) {
  return choose(dx > splat<T>(half_w), dx - w, choose(dx < splat<T>(-half_w), dx + w, dx));
}

// What the bond pass reads and writes (S, Fo: the simulation's private record types).
template <class S, class Fo>
struct BondPass {
  std::size_t bonds;
  const std::int32_t *bond, *near, *far;
  const double *rest, *msq, *limit;
  double *xi, *fn_out, *ft_out;
  const S* P;
  Fo* F;
  double dt, w, half_w, kn, kt, cn0, ct0;
  std::int32_t bad_i = -1, bad_j = -1;  // the blow-up rule's last bond
  double viscous = 0;
};

template <class V, bool Periodic, bool Audit, class S, class Fo>
[[gnu::always_inline]] inline void bond_pass(BondPass<S, Fo>& q) {
  constexpr int W = lane_count<V>;
  const S* P = q.P;
  Fo* F = q.F;
  double viscous = 0;
  // one bond's results into the bond and onto its discs
  auto apply = [&](std::size_t s, double delta, double fn, double ft, double fx, double fy, double tq_near, double tq_far, double visc) {
    const std::size_t i = static_cast<std::size_t>(q.near[s]), j = static_cast<std::size_t>(q.far[s]);
    const std::size_t k = static_cast<std::size_t>(q.bond[s]);
    // blow-up: a bond stretched or compressed by more than the overlap limit (contacts' rule)
    if (std::fabs(delta) > q.limit[s]) {
      q.bad_i = q.near[s];
      q.bad_j = q.far[s];
    }
    q.fn_out[k] = fn;
    q.ft_out[k] = ft;
    F[i].fx -= fx;
    F[i].fy -= fy;
    F[i].tq += tq_near;
    F[j].fx += fx;
    F[j].fy += fy;
    F[j].tq += tq_far;
    if (Audit) viscous += visc;
  };
  auto outcome = [&](auto dx, auto dy, auto rvx, auto rvy, auto r_near, auto r_far, auto om_near, auto om_far, auto rest, auto meff_sqrt,
                     auto& xi) {
    if (Periodic) dx = wrap(dx, q.w, q.half_w);
    return bond_outcome(dx, dy, rvx, rvy, r_near, r_far, om_near, om_far, rest, meff_sqrt, xi, q.dt, q.kn, q.kt, q.cn0, q.ct0);
  };
  std::size_t s = 0;
  for (; s + W <= q.bonds; s += W) {
    const S* a[W];
    const S* b[W];
    std::size_t k[W];
    for (int l = 0; l < W; ++l) {
      a[l] = &P[q.near[s + l]];
      b[l] = &P[q.far[s + l]];
      k[l] = static_cast<std::size_t>(q.bond[s + l]);
    }
    auto of = [&](const S* const* d, double S::*field) { return gather<V>([&](int l) { return d[l]->*field; }); };
    V x = gather<V>([&](int l) { return q.xi[k[l]]; });
    const BondOutcome<V> o = outcome(of(b, &S::x) - of(a, &S::x), of(b, &S::y) - of(a, &S::y), of(b, &S::vx) - of(a, &S::vx),
                                     of(b, &S::vy) - of(a, &S::vy), of(a, &S::r), of(b, &S::r), of(a, &S::om), of(b, &S::om),
                                     load<V>(q.rest + s), load<V>(q.msq + s), x);
    for (int l = 0; l < W; ++l) {
      q.xi[k[l]] = x[l];
      apply(s + l, o.delta[l], o.fn[l], o.ft[l], o.fx[l], o.fy[l], o.tq_near[l], o.tq_far[l], o.viscous[l]);
    }
  }
  for (; s < q.bonds; ++s) {  // the last bonds, one at a time
    const S& a = P[q.near[s]];
    const S& b = P[q.far[s]];
    const std::size_t k = static_cast<std::size_t>(q.bond[s]);
    const BondOutcome<double> o = outcome(b.x - a.x, b.y - a.y, b.vx - a.vx, b.vy - a.vy, a.r, b.r, a.om, b.om, q.rest[s], q.msq[s], q.xi[k]);
    apply(s, o.delta, o.fn, o.ft, o.fx, o.fy, o.tq_near, o.tq_far, o.viscous);
  }
  q.viscous = viscous;
}

template <bool Periodic, bool Audit, class Q>
__attribute__((target("avx2"))) void bond_pass_avx2(Q& q) {
  bond_pass<Lanes4, Periodic, Audit>(q);
}
template <bool Periodic, bool Audit, class Q>
void bond_pass_sse2(Q& q) {
  bond_pass<Lanes, Periodic, Audit>(q);
}

}  // namespace

template <bool Periodic, bool Audit>
void Simulation::bond_forces() {
  if (!bond_slots_.fits(bonds)) index_pair_masses();  // bonds edited without a rebuild
  const double kn = bonds.kn, kt = bonds.kt;
  BondPass<PackedState, PackedForce> q{bond_slots_.size(), bond_slots_.bond(), bond_slots_.near(), bond_slots_.far(), bond_slots_.rest_length(),
                                       bond_slots_.meff_sqrt(), bond_slots_.deformation_limit(), bonds.xi.data(), bonds.fn.data(), bonds.ft.data(),
                                       packed_.data(), force_.data(), force_dt_, settings.periodic_width, 0.5 * settings.periodic_width, kn, kt,
                                       dashpot_per_root_mass(bonds.zeta_n, kn), dashpot_per_root_mass(bonds.zeta_t, kt)};
  if (four_lanes()) bond_pass_avx2<Periodic, Audit>(q);
  else bond_pass_sse2<Periodic, Audit>(q);
  if (q.bad_i >= 0) {
    bad_i_ = q.bad_i;
    bad_j_ = q.bad_j;
    bad_bond_ = true;
  }
  ledger.viscous += q.viscous;
}

template void Simulation::bond_forces<true, true>();
template void Simulation::bond_forces<true, false>();
template void Simulation::bond_forces<false, true>();
template void Simulation::bond_forces<false, false>();

}  // namespace dem2d
