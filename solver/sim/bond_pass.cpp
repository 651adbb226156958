// Intra-cluster bond forces (contact/bonds.hpp): linear elastic, tension allowed, no slider; rates
// and lever arms at the shared contact point of contact/pair_kinematics.hpp. One flat pass over the
// bonds in the order of contact/bond_slots.hpp, two bonds at a time in the SSE2 lanes every x86-64
// CPU has: each lane performs the scalar form's IEEE operations in the same order (no fused
// multiply-add: the build has no -march flag), so a lane's result has the bits of the scalar form,
// which computes the odd last bond. The forces are added to both discs at once, bond by bond in slot
// order. Measured (dem2d bench --n 2700 --repeats 3, five runs of each build, each scene's best;
// clusters-C5A: 2500 discs, 3500 bonds): 24.4 M particle-steps/s with the former pass (one bond at a
// time, forces stored per bond and scattered in a second loop) -> 31.6 M; plain discs 34.2 M.
#include <emmintrin.h>

#include <cmath>

#include "contact/pair_kinematics.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

namespace {

// two doubles (the SSE2 register __m128d without its may_alias attribute, so that it can be a template
// argument); GCC and Clang give it +, -, *, / element-wise and with scalar operands
typedef double Lanes __attribute__((vector_size(16)));

inline double root(double x) { return std::sqrt(x); }
inline Lanes root(Lanes x) { return _mm_sqrt_pd(x); }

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

inline double wrap(double dx, double w, double half_w) {
  if (dx > half_w) return dx - w;
  if (dx < -half_w) return dx + w;
  return dx;
}
inline Lanes wrap(Lanes dx, double w, double half_w) {
  const Lanes W = _mm_set1_pd(w), H = _mm_set1_pd(half_w);
  return dx - _mm_and_pd(_mm_cmpgt_pd(dx, H), W) + _mm_and_pd(_mm_cmplt_pd(dx, -H), W);
}

}  // namespace

template <bool Periodic, bool Audit>
void Simulation::bond_forces() {
  if (!bond_slots_.fits(bonds)) index_pair_masses();  // bonds edited without a rebuild
  const std::size_t nb = bond_slots_.size();
  const double dt = force_dt_, w = settings.periodic_width, half_w = 0.5 * w;
  const double kn = bonds.kn, kt = bonds.kt;
  const double cn0 = dashpot_per_root_mass(bonds.zeta_n, kn), ct0 = dashpot_per_root_mass(bonds.zeta_t, kt);
  const std::int32_t* bond = bond_slots_.bond();
  const std::int32_t* near = bond_slots_.near();
  const std::int32_t* far = bond_slots_.far();
  const double* rest = bond_slots_.rest_length();
  const double* msq = bond_slots_.meff_sqrt();
  const double* limit = bond_slots_.deformation_limit();
  double* xi = bonds.xi.data();
  double* fn_out = bonds.fn.data();
  double* ft_out = bonds.ft.data();
  const PackedState* P = packed_.data();
  PackedForce* F = force_.data();
  double viscous = 0;
  // one bond's results into the bond and onto its discs
  auto apply = [&](std::size_t s, double delta, double fn, double ft, double fx, double fy, double tq_near, double tq_far,
                   double visc) {
    const std::size_t i = static_cast<std::size_t>(near[s]), j = static_cast<std::size_t>(far[s]);
    const std::size_t k = static_cast<std::size_t>(bond[s]);
    // blow-up: a bond stretched or compressed by more than the overlap limit (contacts' rule)
    if (std::fabs(delta) > limit[s]) {
      bad_i_ = static_cast<std::int32_t>(i);
      bad_j_ = static_cast<std::int32_t>(j);
      bad_bond_ = true;
    }
    fn_out[k] = fn;
    ft_out[k] = ft;
    F[i].fx -= fx;
    F[i].fy -= fy;
    F[i].tq += tq_near;
    F[j].fx += fx;
    F[j].fy += fy;
    F[j].tq += tq_far;
    if (Audit) viscous += visc;
  };
  std::size_t s = 0;
  for (; s + 1 < nb; s += 2) {
    const PackedState& a0 = P[near[s]];
    const PackedState& b0 = P[far[s]];
    const PackedState& a1 = P[near[s + 1]];
    const PackedState& b1 = P[far[s + 1]];
    Lanes dx = Lanes{b0.x, b1.x} - Lanes{a0.x, a1.x};
    if (Periodic) dx = wrap(dx, w, half_w);
    const Lanes dy = Lanes{b0.y, b1.y} - Lanes{a0.y, a1.y};
    const std::size_t k0 = static_cast<std::size_t>(bond[s]), k1 = static_cast<std::size_t>(bond[s + 1]);
    Lanes x = Lanes{xi[k0], xi[k1]};
    const BondOutcome<Lanes> o = bond_outcome(dx, dy, Lanes{b0.vx, b1.vx} - Lanes{a0.vx, a1.vx}, Lanes{b0.vy, b1.vy} - Lanes{a0.vy, a1.vy},
                                              Lanes{a0.r, a1.r}, Lanes{b0.r, b1.r}, Lanes{a0.om, a1.om}, Lanes{b0.om, b1.om},
                                              _mm_loadu_pd(rest + s), _mm_loadu_pd(msq + s), x, dt, kn, kt, cn0, ct0);
    xi[k0] = x[0];
    xi[k1] = x[1];
    apply(s, o.delta[0], o.fn[0], o.ft[0], o.fx[0], o.fy[0], o.tq_near[0], o.tq_far[0], o.viscous[0]);
    apply(s + 1, o.delta[1], o.fn[1], o.ft[1], o.fx[1], o.fy[1], o.tq_near[1], o.tq_far[1], o.viscous[1]);
  }
  if (s < nb) {
    const PackedState& a = P[near[s]];
    const PackedState& b = P[far[s]];
    double dx = b.x - a.x;
    if (Periodic) dx = wrap(dx, w, half_w);
    const std::size_t k = static_cast<std::size_t>(bond[s]);
    const BondOutcome<double> o = bond_outcome(dx, b.y - a.y, b.vx - a.vx, b.vy - a.vy, a.r, b.r, a.om, b.om, rest[s], msq[s], xi[k], dt,
                                               kn, kt, cn0, ct0);
    apply(s, o.delta, o.fn, o.ft, o.fx, o.fy, o.tq_near, o.tq_far, o.viscous);
  }
  ledger.viscous += viscous;
}

template void Simulation::bond_forces<true, true>();
template void Simulation::bond_forces<true, false>();
template void Simulation::bond_forces<false, true>();
template void Simulation::bond_forces<false, false>();

}  // namespace dem2d
