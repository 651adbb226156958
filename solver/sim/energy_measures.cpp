// Energies and contact counts of the current (observed) step; see sim/energy_ledger.hpp.
#include <cmath>
#include <variant>

#include "boundaries/wall_motion_law.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

// The leapfrog's kinetic energy K_n = m v_{n-1/2} . v_{n+1/2} / 2 (= m (v_n^2 - (a_n dt / 2)^2) / 2):
// with it, kinetic + elastic is an exact invariant of the scheme for linear undamped springs
// (analytic_benchmarks.md sec. 2.3), so the energy audit does not oscillate near the stability limit.
double Simulation::kinetic_energy() const {
  const double h = 0.5 * settings.dt;
  double ke = 0;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    if (discs.glued[i]) continue;  // counted with their wall
    const double ax = (force_[i].fx * discs.inv_mass[i] + settings.gx) * h, ay = (force_[i].fy * discs.inv_mass[i] + settings.gy) * h;
    const double aw = force_[i].tq * discs.inv_inertia[i] * h;
    const double vx = vx_now(i), vy = vy_now(i), om = omega_now(i);
    ke += 0.5 * discs.mass[i] * (vx * vx - ax * ax + vy * vy - ay * ay) + 0.5 * (om * om - aw * aw) / discs.inv_inertia[i];
  }
  for (const Wall& w : walls) {
    if (!motion_law(w.motion).force_driven) {
      // a prescribed wall's glued discs move at its velocity
      ke += 0.5 * glued_mass(w) * (w.vx * w.vx + w.vy * w.vy);
      continue;
    }
    const double mass = w.mass + glued_mass(w);
    const double an = ((w.load_fx + w.fx) * w.nx + (w.load_fy + w.fy) * w.ny) / mass * h;
    const double vn = w.vx * w.nx + w.vy * w.ny + an;
    const double vt = -w.vx * w.ny + w.vy * w.nx;
    ke += 0.5 * mass * (vn * vn - an * an + vt * vt);
  }
  return ke;
}

// The kinetic energy of the whole-step velocities v_n = v_{n-1/2} + a_n dt / 2 (those of the state
// files): K_n + sum m (a_n dt / 2)^2 / 2 in terms of the leapfrog's K_n. Not an invariant of the
// scheme (it oscillates at O(dt^2) about the leapfrog form); for comparison with the written states.
double Simulation::kinetic_energy_whole_step() const {
  const double h = 0.5 * settings.dt;
  double ke = 0;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    if (discs.glued[i]) continue;  // counted with their wall
    const double vx = vx_now(i), vy = vy_now(i), om = omega_now(i);
    ke += 0.5 * discs.mass[i] * (vx * vx + vy * vy) + 0.5 * om * om / discs.inv_inertia[i];
  }
  for (const Wall& w : walls) {
    const bool driven = motion_law(w.motion).force_driven;
    const double mass = (driven ? w.mass : 0.0) + glued_mass(w);
    double vn = w.vx * w.nx + w.vy * w.ny;
    if (driven) vn += ((w.load_fx + w.fx) * w.nx + (w.load_fy + w.fy) * w.ny) / mass * h;
    const double vt = -w.vx * w.ny + w.vy * w.nx;
    ke += 0.5 * mass * (vn * vn + vt * vt);
  }
  return ke;
}

double Simulation::elastic_energy() const {
  double el = 0;
  const double width = settings.periodic_width;
  const auto& start = nlist_.start();
  const auto& partner = nlist_.partner();
  const auto& hist = nlist_.history();
  for (std::size_t i = 0; i < discs.size(); ++i) {
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[static_cast<std::size_t>(k)]);
      double dx = discs.x[j] - discs.x[i];
      if (width > 0) dx -= width * std::round(dx / width);
      const double dy = discs.y[j] - discs.y[i];
      const double delta = discs.radius[i] + discs.radius[j] - std::sqrt(dx * dx + dy * dy);
      const double xi = hist[static_cast<std::size_t>(k)];
      if (delta > 0) el += std::visit([&](const auto& l) { return l.elastic_energy(delta, xi); }, settings.disc_law);
    }
  }
  WallTouch touch[kSlots];
  for (std::size_t w = 0; w < walls.size(); ++w) {
    for (const std::int32_t ii : wall_candidates_[w]) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const int nt = wall_touches(walls[w], width, discs.x[i], discs.y[i], discs.radius[i], touch, kSlots);
      for (int q = 0; q < nt; ++q) {
        const std::int32_t key = static_cast<std::int32_t>(w) * (1 << 24) + touch[q].feature;
        double xi = 0;
        for (int s = 0; s < kSlots; ++s) {
          const std::size_t idx = i * kSlots + static_cast<std::size_t>(s);
          if (slot_key_[idx] == key && slot_stamp_[idx] == step_) xi = slot_xi_[idx];
        }
        el += std::visit([&](const auto& l) { return l.elastic_energy(discs.radius[i] - touch[q].dist, xi); }, walls[w].law);
      }
    }
  }
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(bonds.i[k]), j = static_cast<std::size_t>(bonds.j[k]);
    double dx = discs.x[j] - discs.x[i];
    if (width > 0) dx -= width * std::round(dx / width);
    const double dy = discs.y[j] - discs.y[i];
    const double delta = bonds.rest_length[k] - std::sqrt(dx * dx + dy * dy);
    el += 0.5 * bonds.kn * delta * delta + 0.5 * bonds.kt * bonds.xi[k] * bonds.xi[k];
  }
  return el;
}

Simulation::ContactStats Simulation::contact_stats() const {
  ContactStats c;
  const double width = settings.periodic_width;
  const auto& start = nlist_.start();
  const auto& partner = nlist_.partner();
  for (std::size_t i = 0; i < discs.size(); ++i)
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[static_cast<std::size_t>(k)]);
      double dx = discs.x[j] - discs.x[i];
      if (width > 0) dx -= width * std::round(dx / width);
      const double dy = discs.y[j] - discs.y[i];
      const double rs = discs.radius[i] + discs.radius[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 < rs * rs) {
        ++c.count;
        c.normal_force_sum += std::visit([&](const auto& l) { return l.normal_spring_force(rs - std::sqrt(d2)); }, settings.disc_law);
      }
    }
  WallTouch touch[kSlots];
  for (std::size_t w = 0; w < walls.size(); ++w)
    for (const std::int32_t ii : wall_candidates_[w]) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const int nt = wall_touches(walls[w], width, discs.x[i], discs.y[i], discs.radius[i], touch, kSlots);
      for (int q = 0; q < nt; ++q) {
        ++c.count;
        c.normal_force_sum += std::visit([&](const auto& l) { return l.normal_spring_force(discs.radius[i] - touch[q].dist); }, walls[w].law);
      }
    }
  return c;
}

}  // namespace dem2d
