// Disc-wall contacts, wall motion and the work the walls do.
#include <cmath>

#include "sim/simulation.hpp"

namespace dem2d {

void Simulation::wall_forces() {
  const double dt = force_dt_;
  const std::int64_t stamp = step_;  // the step whose forces these are
  double friction = 0, viscous = 0;
  WallTouch touch[kSlots];
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    const ContactLaw& law = wl.law;
    const double cn0 = 2.0 * law.zeta_n * std::sqrt(law.kn), ct0 = 2.0 * law.zeta_t * std::sqrt(law.kt);
    double wfx = 0, wfy = 0;
    for (const std::int32_t ii : wall_candidates_[w]) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const PackedState& p = packed_[i];
      const int nt = wall_touches(wl, settings.periodic_width, p.x, p.y, p.r, touch, kSlots);
      for (int q = 0; q < nt; ++q) {
        const WallTouch& tc = touch[q];
        const std::int32_t key = static_cast<std::int32_t>(w) * (1 << 24) + tc.feature;
        // this feature's history if it was touched at the previous step, else a free slot
        int slot = -1, free_slot = -1;
        for (int s = 0; s < kSlots; ++s) {
          const std::size_t idx = i * kSlots + static_cast<std::size_t>(s);
          if (slot_key_[idx] == key && slot_stamp_[idx] == stamp - 1) { slot = s; break; }
          if (free_slot < 0 && slot_stamp_[idx] < stamp - 1) free_slot = s;
        }
        if (slot < 0) {
          if (free_slot < 0) continue;  // more than kSlots features at once: impossible for r < period
          slot = free_slot;
          slot_key_[i * kSlots + static_cast<std::size_t>(slot)] = key;
          slot_xi_[i * kSlots + static_cast<std::size_t>(slot)] = 0.0;
        }
        const std::size_t idx = i * kSlots + static_cast<std::size_t>(slot);
        slot_stamp_[idx] = stamp;
        // normal from the wall point to the disc centre: the wall is body i, the disc body j
        const double inv_d = 1.0 / tc.dist;
        const double nx = (p.x - tc.px) * inv_d, ny = (p.y - tc.py) * inv_d;
        const double delta = p.r - tc.dist;
        if (delta > settings.max_overlap_fraction * p.r) { bad_i_ = ii; bad_j_ = -1; }
        const double rvx = p.vx - wl.vx, rvy = p.vy - wl.vy;
        const double delta_dot = -(rvx * nx + rvy * ny);
        const double vt = -rvx * ny + rvy * nx - p.om * p.r;
        const double msq = 1.0 / std::sqrt(p.im);  // m_eff = m: the wall is rigid
        const ContactForce c = contact_force(delta, delta_dot, vt, dt, cn0 * msq, ct0 * msq, law, slot_xi_[idx]);
        const double Fx = c.fn * nx - c.ft * ny, Fy = c.fn * ny + c.ft * nx;
        force_[i].fx += Fx;
        force_[i].fy += Fy;
        force_[i].tq -= p.r * c.ft;
        wfx -= Fx;
        wfy -= Fy;
        if (c.friction_work > 0) {
          discs.sliding_work[i] += c.friction_work;
          friction += c.friction_work;
        }
        viscous += c.viscous_work;
      }
    }
    wl.fx = wfx;
    wl.fy = wfy;
    // Work of the prescribed wall motion on the discs over the last step, trapezoidal in the force:
    //   dW = -(F_{n-1} + F_n) / 2 . v dt   (F: force of the discs on the wall). A load-controlled
    // wall is free along its normal (its load's work is counted in move_walls): only the prescribed
    // tangential part counts.
    const double fx = 0.5 * (wall_fx_prev_[w] + wfx), fy = 0.5 * (wall_fy_prev_[w] + wfy);
    const double vx = wall_vx_drift_[w], vy = wall_vy_drift_[w];
    if (wl.motion == WallMotion::load) {
      const double vt = -vx * wl.ny + vy * wl.nx;
      ledger.external -= (-fx * wl.ny + fy * wl.nx) * vt * dt;
    } else {
      ledger.external -= (fx * vx + fy * vy) * dt;
    }
    wall_fx_prev_[w] = wfx;
    wall_fy_prev_[w] = wfy;
  }
  ledger.friction += friction;
  ledger.viscous += viscous;
}

void Simulation::move_walls() {
  const double dt = settings.dt;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    if (wl.motion == WallMotion::load) {
      // Free along the normal under its load and the discs' force; tangential velocity prescribed.
      const double fnorm = (wl.load_fx + wl.fx) * wl.nx + (wl.load_fy + wl.fy) * wl.ny;
      const double vn = wl.vx * wl.nx + wl.vy * wl.ny + fnorm / wl.mass * dt;
      const double vt = -wl.vx * wl.ny + wl.vy * wl.nx;
      wl.vx = vn * wl.nx - vt * wl.ny;
      wl.vy = vn * wl.ny + vt * wl.nx;
      ledger.external += (wl.load_fx * wl.vx + wl.load_fy * wl.vy) * dt;  // exact for a constant load
    }
    wl.ox += wl.vx * dt;
    wl.oy += wl.vy * dt;
    wl.dx_total += wl.vx * dt;
    wl.dy_total += wl.vy * dt;
    wall_vx_drift_[w] = wl.vx;
    wall_vy_drift_[w] = wl.vy;
  }
}

}  // namespace dem2d
