#pragma once
// Free (no wall, no gravity) spinning systems of bonded and contacting discs, built in code: the
// momentum-balance and objective-dashpot checks (validation/analytic/momentum_balance.cpp and
// tests/unit/test_momentum_balance.cpp) run them. Discs of 0.15 mm, kn = kt = 1.2e6 N/m (the
// bonded_pair scene's material), dt = 0.1 dt_crit of the pair.
#include <cmath>

#include "contact/pair_kinematics.hpp"
#include "core/time_step.hpp"
#include "observe/momentum.hpp"
#include "sim/simulation.hpp"

namespace dem2d::systems {

constexpr double kRho = 2650, kThick = 1e-3, kR = 1.5e-4, kK = 1.2e6;

inline void set_material(Simulation& s, double zeta, double mu) {
  s.settings.disc_law = LinearSpringLaw{kK, kK, mu, zeta, zeta};
  s.bonds.kn = s.bonds.kt = kK;
  s.bonds.zeta_n = s.bonds.zeta_t = zeta;
  s.settings.skin = 0.3 * kR;
  s.settings.energy_check_interval = 0;
}

inline double disc_mass() { return kRho * M_PI * kR * kR * kThick; }

inline void set_step(Simulation& s, double zeta) {
  const double im = 1.0 / disc_mass();
  s.settings.dt = 0.1 * contact_critical_step(kK, kK, zeta, zeta, im, im);
}

// Adds a disc moving with the rigid-body field v = (vx, vy) + Omega x p, spinning at spin.
inline void add_disc(Simulation& s, double x, double y, double Omega, double spin, double vx, double vy, int cluster) {
  const std::size_t i = s.discs.add(x, y, kR, kRho, kThick);
  s.discs.vx[i] = vx - Omega * y;
  s.discs.vy[i] = vy + Omega * x;
  s.discs.omega[i] = spin;
  s.discs.cluster[i] = cluster;
}

// A bonded dimer whose bond is stretched by the strain `stretch`, orbiting at the rate Omega whose
// centripetal force m Omega^2 d/2 is the bond tension kn (d - 2r): Omega^2 = 2 kn stretch / (m (1 + stretch)).
// The discs spin at spin_i = spin_ratio_i Omega; translation (vx, vy).
inline Simulation spinning_dimer(double stretch, double zeta, double spin_ratio_i, double spin_ratio_j, double vx, double vy) {
  Simulation s;
  set_material(s, zeta, 0.4);
  const double Omega = std::sqrt(2 * kK * stretch / (disc_mass() * (1 + stretch)));
  const double h = kR * (1 + stretch);
  add_disc(s, -h, 0, Omega, spin_ratio_i * Omega, vx, vy, 0);
  add_disc(s, h, 0, Omega, spin_ratio_j * Omega, vx, vy, 0);
  s.bonds.add(0, 1, 2 * kR, 0);
  set_step(s, zeta);
  s.initialise();
  return s;
}

// Two contacting pairs held in contact by a pretensioned bonded frame: discs A(-s/2,-s/2),
// B(s/2,-s/2), C(s/2,s/2), D(-s/2,s/2) with s = 2r (1 - e); A-B and D-C touch through ordinary
// contacts (A, D in cluster 0 and B, C in cluster 1), A-D and B-C are bonds of rest length 2r,
// the diagonals A-C and B-D bonds of rest length 2 sqrt(2) r (1 - 2 e). At rest this is an
// equilibrium: each side is compressed by kn 2 r e (overlap 2 r e), each diagonal pulls with
// sqrt(2) times that. Spun at Omega (whose centrifugal load is a fraction `load` of what the
// prestress can carry, Omega^2 = load 2 e kn / m), the contacts stay closed: the contact lasts.
inline Simulation pressed_square(double e, double load, double zeta, double mu, double spin_ratio, double vx, double vy) {
  Simulation s;
  set_material(s, zeta, mu);
  const double Omega = std::sqrt(load * 2 * e * kK / disc_mass());
  const double a = kR * (1 - e);
  add_disc(s, -a, -a, Omega, spin_ratio * Omega, vx, vy, 0);  // A
  add_disc(s, a, -a, Omega, spin_ratio * Omega, vx, vy, 1);   // B
  add_disc(s, a, a, Omega, spin_ratio * Omega, vx, vy, 1);    // C
  add_disc(s, -a, a, Omega, spin_ratio * Omega, vx, vy, 0);   // D
  s.bonds.add(0, 3, 2 * kR, 0);
  s.bonds.add(1, 2, 2 * kR, 1);
  const double diag = 2 * std::sqrt(2.0) * kR * (1 - 2 * e);
  s.bonds.add(0, 2, diag, 0);
  s.bonds.add(1, 3, diag, 1);
  set_step(s, zeta);
  s.initialise();
  return s;
}

// Largest closing rate and slip rate, over the bonds and the touching disc pairs, relative to
// |d| Omega_max (the largest rigid-rotation speed of a pair): zero in a rigid-body motion. Computed
// with the solver's own formula (contact/pair_kinematics.hpp) from x_n and v_{n-1/2} (after advance()).
// `usual` gets the same maxima for the usual rates -dv.n and dv.t - (r_i omega_i + r_j omega_j).
inline double largest_relative_rate(const Simulation& s, double* usual = nullptr) {
  const Discs& D = s.discs;
  double spin = 0;
  for (std::size_t i = 0; i < D.size(); ++i) spin = std::max(spin, std::fabs(D.omega[i]));
  double worst = 0, worst_usual = 0;
  auto pair = [&](std::size_t i, std::size_t j) {
    const double dx = D.x[j] - D.x[i], dy = D.y[j] - D.y[i], d = std::hypot(dx, dy), inv_d = 1 / d;
    const double nx = dx * inv_d, ny = dy * inv_d, rvx = D.vx[j] - D.vx[i], rvy = D.vy[j] - D.vy[i];
    const PairRates p = pair_rates(nx, ny, d, inv_d, rvx, rvy, D.radius[i], D.radius[j], D.omega[i], D.omega[j], s.settings.dt);
    const double scale = d * spin;
    worst = std::max({worst, std::fabs(p.delta_dot) / scale, std::fabs(p.vt) / scale});
    const double un = rvx * nx + rvy * ny, ut = -rvx * ny + rvy * nx - (D.radius[i] * D.omega[i] + D.radius[j] * D.omega[j]);
    worst_usual = std::max({worst_usual, std::fabs(un) / scale, std::fabs(ut) / scale});
  };
  for (std::size_t k = 0; k < s.bonds.size(); ++k) pair(static_cast<std::size_t>(s.bonds.i[k]), static_cast<std::size_t>(s.bonds.j[k]));
  for (std::size_t i = 0; i < D.size(); ++i)
    for (std::size_t j = i + 1; j < D.size(); ++j)
      if (D.cluster[i] != D.cluster[j] && std::hypot(D.x[j] - D.x[i], D.y[j] - D.y[i]) < D.radius[i] + D.radius[j]) pair(i, j);
  if (usual) *usual = worst_usual;
  return worst;
}

}  // namespace dem2d::systems
