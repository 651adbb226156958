// Disc-wall contacts, wall motion and the work the walls do.
#include <cmath>
#include <variant>

#include "boundaries/wall_motion_law.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

void Simulation::wall_forces() {
  double friction = 0, sliding = 0, viscous = 0;
  for (std::size_t w = 0; w < walls.size(); ++w)
    std::visit([&](const auto& law) { wall_contacts(w, law, friction, sliding, viscous); }, walls[w].law);
  ledger.friction += friction;
  ledger.sliding_work += sliding;
  ledger.viscous += viscous;
}

template <class Law>
void Simulation::wall_contacts(std::size_t w, const Law law, double& friction_sum, double& sliding_sum, double& viscous_sum) {
  // the sums continue in registers (stores to the force records could alias references) and are
  // written back at the end: the same additions in the same order as one running sum over the walls
  double friction = friction_sum, sliding = sliding_sum, viscous = viscous_sum;
  const double dt = force_dt_;
  const std::int64_t stamp = step_;  // the step whose forces these are
  WallTouch touch[kSlots];
  Wall& wl = walls[w];
  const typename Law::Pass pass = law.pass();
  double wfx = 0, wfy = 0;
  int contacts = 0;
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
        // A contact sliding over a tooth tip passes face -> tip -> face: it is one contact, so it
        // keeps its tangential spring (the normal turns continuously at the hand-over, and a
        // face and its tip never touch at once). Any other new feature starts unloaded.
        for (int s = 0; s < kSlots; ++s) {
          const std::size_t idx = i * kSlots + static_cast<std::size_t>(s);
          if (slot_stamp_[idx] == stamp - 1 && slot_key_[idx] >> 24 == static_cast<std::int32_t>(w) &&
              tip_and_its_face(slot_key_[idx] & 0xFFFFFF, tc.feature)) {
            slot = s;
            slot_key_[idx] = key;
            break;
          }
        }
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
      if (delta > settings.max_overlap_fraction * p.r) { bad_i_ = ii; bad_j_ = -1; bad_bond_ = false; }
      // The contact point is the middle of the overlap, at the arm a = r - delta/2 from the centre
      // (the rule of disc pairs, contact/pair_kinematics.hpp); the slip velocity and the torque use
      // the same arm, so the contact's power is fn delta_dot + ft vt. The wall translates without
      // rotating, so any of its points moves at its velocity. Closing rate: along a face the
      // distance changes at exactly -dv.n; at a tip (feature odd) the normal turns with the disc's
      // motion about the tip, and the rate is the chord form of pair_kinematics.hpp, exact for
      // d_{n-1} = d_n - dv dt (the tip moves with the wall).
      const double rvx = p.vx - wl.vx, rvy = p.vy - wl.vy;
      const double arm = p.r - 0.5 * delta;
      double delta_dot = -(rvx * nx + rvy * ny);
      if (tc.feature & 1) delta_dot += 0.5 * dt * inv_d * (rvx * rvx + rvy * rvy);
      const double vt = -rvx * ny + rvy * nx - p.om * arm;
      const double msq = 1.0 / std::sqrt(p.im);  // m_eff = m: the wall is rigid
      const ContactForce c = law.force(pass, delta, delta_dot, vt, dt, msq, slot_xi_[idx]);
      const double Fx = c.fn * nx - c.ft * ny, Fy = c.fn * ny + c.ft * nx;
      force_[i].fx += Fx;
      force_[i].fy += Fy;
      force_[i].tq -= arm * c.ft;
      wfx -= Fx;
      wfy -= Fy;
      contacts += c.fn > 0 && !discs.glued[i];
      if (c.friction_work > 0) {
        discs.sliding_work[i] += c.friction_work;
        sliding += c.friction_work;
      }
      friction += c.friction_dissipation;
      viscous += c.viscous_work;
    }
  }
  wl.fx = wfx;
  wl.fy = wfy;
  wl.contacts = contacts + wl.glued_partners;
  friction_sum = friction;
  sliding_sum = sliding;
  viscous_sum = viscous;
}

void Simulation::add_glued_forces_and_wall_work() {
  const double dt = force_dt_;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    // The glued discs belong to the wall: the forces on them act on the wall (their contacts with
    // the wall itself cancel).
    for (const std::int32_t id : wl.glued_ids) {
      const std::size_t i = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)]);
      wl.fx += force_[i].fx;
      wl.fy += force_[i].fy;
    }
    // Work of the prescribed wall motion on the rest of the system over the last step, trapezoidal
    // in the force:  dW = -(F_{n-1} + F_n) / 2 . v dt  (F: force of the rest on the wall). A
    // load-controlled wall is free along its normal (its load's work is counted in move_walls):
    // only the prescribed tangential part counts.
    const double fx = 0.5 * (wall_fx_prev_[w] + wl.fx), fy = 0.5 * (wall_fy_prev_[w] + wl.fy);
    const double vx = wall_vx_drift_[w], vy = wall_vy_drift_[w];
    if (motion_law(wl.motion).force_driven) {
      const double vt = -vx * wl.ny + vy * wl.nx;
      ledger.external -= (-fx * wl.ny + fy * wl.nx) * vt * dt;
    } else {
      ledger.external -= (fx * vx + fy * vy) * dt;
    }
    wall_fx_prev_[w] = wl.fx;
    wall_fy_prev_[w] = wl.fy;
  }
}

double Simulation::glued_mass(const Wall& wl) const {
  double m = 0;
  for (const std::int32_t id : wl.glued_ids) m += discs.mass[static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)])];
  return m;
}

void Simulation::glue(std::size_t w, const std::vector<std::int32_t>& ids) {
  sync_discs();
  Wall& wl = walls[w];
  for (const std::int32_t id : ids) {
    const std::size_t i = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)]);
    if (discs.glued[i]) continue;
    discs.glued[i] = 1;
    if (forces_ready_) {  // F_n is already summed on the wall: add this disc's share
      wl.fx += force_[i].fx;
      wl.fy += force_[i].fy;
    }
    const double W = settings.periodic_width;
    wl.glued_ids.push_back(id);
    wl.glued_dx.push_back(discs.x[i] + (W > 0 ? discs.x_image[i] * W : 0.0) - wl.ox);
    wl.glued_dy.push_back(discs.y[i] - wl.oy);
    wl.glued_theta.push_back(discs.theta[i]);
  }
  count_glued_partners();
  place_glued_discs();
}

// Glued discs and walls have no weight: a wall's motion (prescribed, servo, or M a_n = (F_load +
// F_discs) . n for a load wall) never includes gravity, so neither does the work booked. The kick
// adds gravity's power m g . v_{n+1/2} of every disc (cheapest in its loop); this takes the glued
// discs' share out again, before they are put back on their wall.
void Simulation::remove_glued_gravity_power() {
  double gp = 0;
  for (const Wall& wl : walls)
    for (const std::int32_t id : wl.glued_ids) {
      const std::size_t i = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)]);
      gp += (settings.gx * packed_[i].vx + settings.gy * packed_[i].vy) / packed_[i].im;
    }
  gravity_power_ -= gp;
}

// Glued discs follow their wall exactly: x = wall origin + offset, v = wall velocity, no rotation.
void Simulation::place_glued_discs() {
  const double W = settings.periodic_width;
  for (const Wall& wl : walls) {
    for (std::size_t g = 0; g < wl.glued_ids.size(); ++g) {
      const std::size_t i = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(wl.glued_ids[g])]);
      PackedState& p = packed_[i];
      double x = wl.ox + wl.glued_dx[g];
      if (W > 0) {
        const double image = std::floor(x / W);
        x -= image * W;
        discs.x_image[i] = static_cast<std::int32_t>(image);
      }
      p.x = x;
      p.y = wl.oy + wl.glued_dy[g];
      p.vx = wl.vx;
      p.vy = wl.vy;
      p.om = 0.0;
      p.theta = wl.glued_theta[g];
    }
  }
  soa_stale_ = true;
}

void Simulation::move_walls() {
  const double dt = settings.dt;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    const WallMotionLaw& law = motion_law(wl.motion);
    if (law.free_normal) {
      // the law sets the normal speed (boundaries/*_motion.cpp); the tangential one is prescribed. A
      // force-driven wall's load does the external work; any other wall's work is counted from the
      // discs' force (add_glued_forces_and_wall_work)
      const double vn = law.next_normal_speed(wl, dt, law.force_driven ? wl.mass + glued_mass(wl) : 0.0);
      const double vt = -wl.vx * wl.ny + wl.vy * wl.nx;
      wl.vx = vn * wl.nx - vt * wl.ny;
      wl.vy = vn * wl.ny + vt * wl.nx;
      if (law.force_driven) ledger.external += (wl.load_fx * wl.vx + wl.load_fy * wl.vy) * dt;  // exact for a constant load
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
