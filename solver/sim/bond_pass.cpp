// Intra-cluster bond forces (contact/bonds.hpp): linear elastic, tension allowed, no slider; rates
// and lever arms at the shared contact point of contact/pair_kinematics.hpp.
#include <algorithm>
#include <cmath>

#include "contact/pair_kinematics.hpp"

#include "sim/simulation.hpp"

namespace dem2d {

void Simulation::bond_forces() {
  const std::size_t nb = bonds.size();
  if (bond_meff_sqrt_.size() != nb) index_pair_masses();  // bonds edited without a rebuild
  const double dt = force_dt_, w = settings.periodic_width, half_w = 0.5 * w;
  const double kn = bonds.kn, kt = bonds.kt, olim = settings.max_overlap_fraction;
  const double cn0 = dashpot_per_root_mass(bonds.zeta_n, kn), ct0 = dashpot_per_root_mass(bonds.zeta_t, kt);
  const std::int32_t* bi = bonds.i.data();
  const std::int32_t* bj = bonds.j.data();
  const double* rest = bonds.rest_length.data();
  const double* msq = bond_meff_sqrt_.data();
  double* xi = bonds.xi.data();
  double* fn_out = bonds.fn.data();
  double* ft_out = bonds.ft.data();
  bond_fx_.resize(nb);
  bond_fy_.resize(nb);
  bond_tqi_.resize(nb);
  bond_tqj_.resize(nb);
  double* tqi_out = bond_tqi_.data();  // torques on i and j, N m
  double* tqj_out = bond_tqj_.data();
  double* fx_out = bond_fx_.data();  // the force on j (on i the opposite), N
  double* fy_out = bond_fy_.data();
  const PackedState* P = packed_.data();
  PackedForce* F = force_.data();
  double viscous = 0;
  for (std::size_t k = 0; k < nb; ++k) {
    const std::size_t i = static_cast<std::size_t>(bi[k]), j = static_cast<std::size_t>(bj[k]);
    const PackedState& pi = P[i];
    const PackedState& pj = P[j];
    double dx = pj.x - pi.x;
    if (w > 0) {
      if (dx > half_w) dx -= w;
      else if (dx < -half_w) dx += w;
    }
    const double dy = pj.y - pi.y;
    const double d = std::sqrt(dx * dx + dy * dy);
    const double inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    const double delta = rest[k] - d;  // compression positive, tension negative
    // blow-up: a bond stretched or compressed by more than the overlap limit (contacts' rule)
    if (std::fabs(delta) > olim * std::min(pi.r, pj.r)) {
      bad_i_ = static_cast<std::int32_t>(i);
      bad_j_ = static_cast<std::int32_t>(j);
      bad_bond_ = true;
    }
    const PairRates pr = pair_rates(nx, ny, d, inv_d, pj.vx - pi.vx, pj.vy - pi.vy, pi.r, pj.r, pi.om, pj.om, dt);
    const double delta_dot = pr.delta_dot, vt = pr.vt;
    const double cn = cn0 * msq[k], ct = ct0 * msq[k];  // c = 2 zeta sqrt(k m_eff)
    const double x = xi[k] + vt * dt;
    xi[k] = x;
    const double fn = kn * delta + cn * delta_dot;
    const double ft = -kt * x - ct * vt;
    viscous += (cn * delta_dot * delta_dot + ct * vt * vt) * dt;
    fn_out[k] = fn;
    ft_out[k] = ft;
    fx_out[k] = fn * nx - ft * ny;
    fy_out[k] = fn * ny + ft * nx;
    tqi_out[k] = -pr.ai * ft;
    tqj_out[k] = -pr.aj * ft;
  }
  ledger.viscous += viscous;
  // Scattered in a second loop: the bonds of one cluster share discs, and adding each bond's force
  // to its discs right away would chain every bond's whole computation through memory to the next.
  for (std::size_t k = 0; k < nb; ++k) {
    const std::size_t i = static_cast<std::size_t>(bi[k]), j = static_cast<std::size_t>(bj[k]);
    const double Fx = fx_out[k], Fy = fy_out[k];
    F[i].fx -= Fx;
    F[i].fy -= Fy;
    F[j].fx += Fx;
    F[j].fy += Fy;
    F[i].tq += tqi_out[k];
    F[j].tq += tqj_out[k];
  }
}

}  // namespace dem2d
