#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem2d {

namespace {
template <class T>
void permute_blocks(std::vector<T>& v, const std::vector<std::int32_t>& order, int block) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int s = 0; s < block; ++s)
      out[k * block + s] = v[static_cast<std::size_t>(order[k]) * block + s];
  v.swap(out);
}
}  // namespace

void Simulation::initialise() {
  nlist_.configure(settings.periodic_width, settings.skin, settings.sort_discs);
  const std::size_t n = discs.size();
  wall_candidates_.assign(walls.size(), {});
  if (!walls.empty()) {
    slot_key_.assign(n * kSlots, -1);
    slot_stamp_.assign(n * kSlots, -2);
    slot_xi_.assign(n * kSlots, 0.0);
  }
  wall_fx_prev_.assign(walls.size(), 0.0);
  wall_fy_prev_.assign(walls.size(), 0.0);
  rebuild();
  // F_0 from x_0, v_0; no history increment (nothing has moved yet).
  force_dt_ = 0.0;
  force_stamp_ = 0;
  overlap_limit_ratio_ = settings.max_overlap_fraction;
  compute_forces();
  for (std::size_t w = 0; w < walls.size(); ++w) {
    wall_fx_prev_[w] = walls[w].fx;
    wall_fy_prev_[w] = walls[w].fy;
  }
  // Kinetic energy from v_0, then shift to v_{-1/2}.
  double ke = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ke += 0.5 * discs.mass[i] * (discs.vx[i] * discs.vx[i] + discs.vy[i] * discs.vy[i]) +
          0.5 * discs.omega[i] * discs.omega[i] / discs.inv_inertia[i];
  }
  for (const Wall& w : walls)
    if (w.motion == WallMotion::load) ke += 0.5 * w.mass * (w.vx * w.vx + w.vy * w.vy);
  const double h = 0.5 * settings.dt;
  for (std::size_t i = 0; i < n; ++i) {
    discs.vx[i] -= h * (discs.fx[i] * discs.inv_mass[i] + settings.gx);
    discs.vy[i] -= h * (discs.fy[i] * discs.inv_mass[i] + settings.gy);
    discs.omega[i] -= h * discs.torque[i] * discs.inv_inertia[i];
  }
  for (Wall& w : walls) {
    if (w.motion != WallMotion::load) continue;
    const double fnorm = ((w.load_fx + w.fx) * w.nx + (w.load_fy + w.fy) * w.ny) / w.mass;
    w.vx -= h * fnorm * w.nx;
    w.vy -= h * fnorm * w.ny;
  }
  ledger = EnergyLedger{};
  ledger.kinetic = ke;
  ledger.elastic = elastic_energy();
  ledger.initial = ledger.kinetic + ledger.elastic;
}

void Simulation::rebuild() {
  const bool resorted = nlist_.rebuild(discs);
  const std::size_t n = discs.size();
  if (resorted) {
    const auto& order = nlist_.order();
    const auto& inv = nlist_.inverse_order();
    if (!walls.empty()) {
      permute_blocks(slot_key_, order, kSlots);
      permute_blocks(slot_stamp_, order, kSlots);
      permute_blocks(slot_xi_, order, kSlots);
    }
    for (std::size_t k = 0; k < bonds.size(); ++k) {
      bonds.i[k] = inv[static_cast<std::size_t>(bonds.i[k])];
      bonds.j[k] = inv[static_cast<std::size_t>(bonds.j[k])];
    }
  }
  index_of_id_.resize(n);
  for (std::size_t i = 0; i < n; ++i) index_of_id_[static_cast<std::size_t>(discs.id[i])] = static_cast<std::int32_t>(i);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    auto& cand = wall_candidates_[w];
    cand.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (wall_envelope_distance(walls[w], discs.x[i], discs.y[i]) < discs.radius[i] + settings.skin)
        cand.push_back(static_cast<std::int32_t>(i));
  }
  disp_bound_ = 0;
}

void Simulation::kick_drift() {
  const double dt = settings.dt, gx = settings.gx, gy = settings.gy;
  const double width = settings.periodic_width;
  const std::size_t n = discs.size();
  double* x = discs.x.data();
  double* y = discs.y.data();
  double* th = discs.theta.data();
  double* vx = discs.vx.data();
  double* vy = discs.vy.data();
  double* om = discs.omega.data();
  const double* fx = discs.fx.data();
  const double* fy = discs.fy.data();
  const double* tq = discs.torque.data();
  const double* im = discs.inv_mass.data();
  const double* ii = discs.inv_inertia.data();
  double vmax2 = 0, finite_probe = 0, gravity_power = 0;
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += (fx[i] * im[i] + gx) * dt;
    vy[i] += (fy[i] * im[i] + gy) * dt;
    om[i] += tq[i] * ii[i] * dt;
    x[i] += vx[i] * dt;
    y[i] += vy[i] * dt;
    th[i] += om[i] * dt;
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i];
    vmax2 = v2 > vmax2 ? v2 : vmax2;
    finite_probe += v2 + om[i] * om[i];
  }
  if (gx != 0 || gy != 0)
    for (std::size_t i = 0; i < n; ++i) gravity_power += discs.mass[i] * (gx * vx[i] + gy * vy[i]);
  ledger.external += gravity_power * dt;
  if (width > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      if (x[i] >= width) { x[i] -= width; ++discs.x_image[i]; }
      else if (x[i] < 0) { x[i] += width; --discs.x_image[i]; }
    }
  }
  if (!std::isfinite(finite_probe)) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(vx[i] + vy[i] + om[i] + x[i] + y[i])) {
        std::ostringstream m;
        m << "non-finite state of disc id " << discs.id[i];
        flag(m.str());
        break;
      }
  }
  double wall_speed = 0;
  for (Wall& wl : walls) {
    if (wl.motion == WallMotion::load) {
      // Free along the normal under load + disc forces; tangential velocity prescribed.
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
    wall_speed = std::max(wall_speed, std::fabs(wl.vx * wl.nx + wl.vy * wl.ny));
  }
  disp_bound_ += (std::sqrt(vmax2) + wall_speed) * dt;
}

void Simulation::step() {
  kick_drift();
  if (disp_bound_ > 0.5 * settings.skin) rebuild();
  force_dt_ = settings.dt;
  force_stamp_ = step_ + 1;
  compute_forces();
  if (!walls.empty()) account_wall_work();
  ++step_;
  time_ += settings.dt;
  if (settings.energy_check_interval > 0 && step_ % settings.energy_check_interval == 0) check_energy();
}

bool Simulation::advance(std::int64_t n) {
  for (std::int64_t k = 0; k < n && !blow_up_.detected; ++k) step();
  return !blow_up_.detected;
}

void Simulation::flag(const std::string& what) {
  if (blow_up_.detected) return;
  blow_up_.detected = true;
  blow_up_.step = step_ + 1;
  blow_up_.what = what;
}

void Simulation::compute_forces() {
  std::fill(discs.fx.begin(), discs.fx.end(), 0.0);
  std::fill(discs.fy.begin(), discs.fy.end(), 0.0);
  std::fill(discs.torque.begin(), discs.torque.end(), 0.0);
  bad_i_ = -1;
  settings.periodic_width > 0 ? disc_disc_forces<true>() : disc_disc_forces<false>();
  if (!walls.empty()) wall_forces();
  if (bonds.size()) bond_forces();
  if (bad_i_ >= 0) {
    std::ostringstream m;
    m << "overlap above " << settings.max_overlap_fraction << " of the smaller radius between disc id "
      << discs.id[static_cast<std::size_t>(bad_i_)];
    if (bad_j_ >= 0) m << " and disc id " << discs.id[static_cast<std::size_t>(bad_j_)];
    else m << " and a wall";
    flag(m.str());
  }
}

void Simulation::account_wall_work() {
  // Work of prescribed wall motion on the discs over the last step, trapezoidal in the wall force:
  //   dW = -(F_n + F_{n+1}) / 2 . v dt   (F: force of the discs on the wall)
  // Load-controlled walls are free along their normal: only the prescribed tangential part counts.
  const double dt = force_dt_;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wl = walls[w];
    const double fx = 0.5 * (wall_fx_prev_[w] + wl.fx), fy = 0.5 * (wall_fy_prev_[w] + wl.fy);
    if (wl.motion == WallMotion::load) {
      const double vt = -wl.vx * wl.ny + wl.vy * wl.nx;
      ledger.external -= (-fx * wl.ny + fy * wl.nx) * vt * dt;
    } else {
      ledger.external -= (fx * wl.vx + fy * wl.vy) * dt;
    }
    wall_fx_prev_[w] = wl.fx;
    wall_fy_prev_[w] = wl.fy;
  }
}

template <bool Periodic>
void Simulation::disc_disc_forces() {
  const std::size_t n = discs.size();
  const double* x = discs.x.data();
  const double* y = discs.y.data();
  const double* vx = discs.vx.data();
  const double* vy = discs.vy.data();
  const double* om = discs.omega.data();
  const double* r = discs.radius.data();
  const double* m = discs.mass.data();
  double* fx = discs.fx.data();
  double* fy = discs.fy.data();
  double* tq = discs.torque.data();
  double* sw = discs.sliding_work.data();
  const std::int32_t* start = nlist_.start().data();
  const std::int32_t* partner = nlist_.partner().data();
  double* hist = nlist_.history().data();
  const ContactLaw law = settings.disc_law;
  const double dt = force_dt_, w = settings.periodic_width, half_w = 0.5 * w;
  const double cn0 = 2.0 * law.zeta_n * std::sqrt(law.kn), ct0 = 2.0 * law.zeta_t * std::sqrt(law.kt);
  const double olim = overlap_limit_ratio_;
  double friction = 0, viscous = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi_ = x[i], yi = y[i], ri = r[i], vxi = vx[i], vyi = vy[i], omi = om[i], mi = m[i];
    double fxi = 0, fyi = 0, tqi = 0;
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[k]);
      double dx = x[j] - xi_;
      if (Periodic) {
        if (dx > half_w) dx -= w;
        else if (dx < -half_w) dx += w;
      }
      const double dy = y[j] - yi;
      const double rs = ri + r[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 >= rs * rs) {
        hist[k] = 0.0;
        continue;
      }
      const double d = std::sqrt(d2);
      const double inv_d = 1.0 / d;
      const double nx = dx * inv_d, ny = dy * inv_d;  // from i to j
      const double delta = rs - d;
      if (delta > olim * std::min(ri, r[j])) { bad_i_ = static_cast<std::int32_t>(i); bad_j_ = static_cast<std::int32_t>(j); }
      // relative velocity of j w.r.t. i at the contact point; t = (-ny, nx)
      const double rvx = vx[j] - vxi, rvy = vy[j] - vyi;
      const double delta_dot = -(rvx * nx + rvy * ny);
      const double vt = -rvx * ny + rvy * nx - (omi * ri + om[j] * r[j]);
      const double meff_sqrt = std::sqrt(mi * m[j] / (mi + m[j]));
      const ContactForce c = contact_force(delta, delta_dot, vt, dt, cn0 * meff_sqrt, ct0 * meff_sqrt, law, hist[k]);
      // force on j: fn n + ft t ; on i: the opposite; torques -r ft on both
      const double Fx = c.fn * nx - c.ft * ny, Fy = c.fn * ny + c.ft * nx;
      fxi -= Fx;
      fyi -= Fy;
      fx[j] += Fx;
      fy[j] += Fy;
      tqi -= ri * c.ft;
      tq[j] -= r[j] * c.ft;
      if (c.friction_work > 0) {
        sw[i] += c.friction_work;
        sw[j] += c.friction_work;
        friction += c.friction_work;
      }
      viscous += c.viscous_work;
    }
    fx[i] += fxi;
    fy[i] += fyi;
    tq[i] += tqi;
  }
  ledger.friction += friction;
  ledger.viscous += viscous;
}

void Simulation::wall_forces() {
  const double dt = force_dt_;
  const std::int64_t stamp = force_stamp_;  // the step whose forces these are
  double friction = 0, viscous = 0;
  WallTouch touch[kSlots];
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    const ContactLaw& law = wl.law;
    const double cn0 = 2.0 * law.zeta_n * std::sqrt(law.kn), ct0 = 2.0 * law.zeta_t * std::sqrt(law.kt);
    double wfx = 0, wfy = 0;
    for (const std::int32_t ii : wall_candidates_[w]) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const double ri = discs.radius[i];
      const int nt = wall_touches(wl, settings.periodic_width, discs.x[i], discs.y[i], ri, touch, kSlots);
      for (int q = 0; q < nt; ++q) {
        const WallTouch& tc = touch[q];
        const std::int32_t key = static_cast<std::int32_t>(w) * (1 << 24) + tc.feature;
        // find this feature's history (touched at the previous step), else a free slot
        int slot = -1, free_slot = -1;
        for (int s = 0; s < kSlots; ++s) {
          const std::size_t idx = i * kSlots + static_cast<std::size_t>(s);
          if (slot_key_[idx] == key && slot_stamp_[idx] == stamp - 1) { slot = s; break; }
          if (free_slot < 0 && slot_stamp_[idx] < stamp - 1) free_slot = s;
        }
        if (slot < 0) {
          if (free_slot < 0) continue;  // more than kSlots features at once: cannot happen for r < P
          slot = free_slot;
          slot_key_[i * kSlots + static_cast<std::size_t>(slot)] = key;
          slot_xi_[i * kSlots + static_cast<std::size_t>(slot)] = 0.0;
        }
        const std::size_t idx = i * kSlots + static_cast<std::size_t>(slot);
        slot_stamp_[idx] = stamp;
        // normal from the wall point to the disc centre (the wall is body i, the disc body j)
        const double inv_d = 1.0 / tc.dist;
        const double nx = (discs.x[i] - tc.px) * inv_d, ny = (discs.y[i] - tc.py) * inv_d;
        const double delta = ri - tc.dist;
        if (delta > overlap_limit_ratio_ * ri) { bad_i_ = ii; bad_j_ = -1; }
        const double rvx = discs.vx[i] - wl.vx, rvy = discs.vy[i] - wl.vy;
        const double delta_dot = -(rvx * nx + rvy * ny);
        const double vt = -rvx * ny + rvy * nx - discs.omega[i] * ri;
        const double msq = std::sqrt(discs.mass[i]);
        const ContactForce c = contact_force(delta, delta_dot, vt, dt, cn0 * msq, ct0 * msq, law, slot_xi_[idx]);
        const double Fx = c.fn * nx - c.ft * ny, Fy = c.fn * ny + c.ft * nx;
        discs.fx[i] += Fx;
        discs.fy[i] += Fy;
        discs.torque[i] -= ri * c.ft;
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
  }
  ledger.friction += friction;
  ledger.viscous += viscous;
}

void Simulation::bond_forces() {
  const double dt = force_dt_, w = settings.periodic_width, half_w = 0.5 * w;
  const double cn0 = 2.0 * bonds.zeta_n * std::sqrt(bonds.kn), ct0 = 2.0 * bonds.zeta_t * std::sqrt(bonds.kt);
  double viscous = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(bonds.i[k]), j = static_cast<std::size_t>(bonds.j[k]);
    double dx = discs.x[j] - discs.x[i];
    if (w > 0) {
      if (dx > half_w) dx -= w;
      else if (dx < -half_w) dx += w;
    }
    const double dy = discs.y[j] - discs.y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d;
    const double delta = bonds.rest_length[k] - d;  // compression positive, tension negative
    const double rvx = discs.vx[j] - discs.vx[i], rvy = discs.vy[j] - discs.vy[i];
    const double delta_dot = -(rvx * nx + rvy * ny);
    const double vt = -rvx * ny + rvy * nx - (discs.omega[i] * discs.radius[i] + discs.omega[j] * discs.radius[j]);
    const double meff_sqrt = std::sqrt(discs.mass[i] * discs.mass[j] / (discs.mass[i] + discs.mass[j]));
    const double cn = cn0 * meff_sqrt, ct = ct0 * meff_sqrt;
    bonds.xi[k] += vt * dt;
    const double fn = bonds.kn * delta + cn * delta_dot;
    const double ft = -bonds.kt * bonds.xi[k] - ct * vt;
    viscous += (cn * delta_dot * delta_dot + ct * vt * vt) * dt;
    const double Fx = fn * nx - ft * ny, Fy = fn * ny + ft * nx;
    discs.fx[i] -= Fx;
    discs.fy[i] -= Fy;
    discs.fx[j] += Fx;
    discs.fy[j] += Fy;
    discs.torque[i] -= discs.radius[i] * ft;
    discs.torque[j] -= discs.radius[j] * ft;
  }
  ledger.viscous += viscous;
}

void Simulation::measure_energy() {
  ledger.kinetic = kinetic_energy();
  ledger.elastic = elastic_energy();
}

double Simulation::kinetic_energy() const {
  double ke = 0;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const double vx = vx_now(i), vy = vy_now(i), om = omega_now(i);
    ke += 0.5 * discs.mass[i] * (vx * vx + vy * vy) + 0.5 * om * om / discs.inv_inertia[i];
  }
  for (const Wall& w : walls) {
    if (w.motion != WallMotion::load) continue;
    const double fnorm = ((w.load_fx + w.fx) * w.nx + (w.load_fy + w.fy) * w.ny) / w.mass;
    const double vn = w.vx * w.nx + w.vy * w.ny + 0.5 * settings.dt * fnorm;
    const double vt = -w.vx * w.ny + w.vy * w.nx;
    ke += 0.5 * w.mass * (vn * vn + vt * vt);
  }
  return ke;
}

// Elastic energy of the current geometry and histories (does not touch forces or the ledger).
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
      if (delta > 0) el += contact_elastic_energy(delta, hist[static_cast<std::size_t>(k)], settings.disc_law);
    }
  }
  WallTouch touch[kSlots];
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::int64_t stamp = force_stamp_;
    for (const std::int32_t ii : wall_candidates_[w]) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const int nt = wall_touches(walls[w], width, discs.x[i], discs.y[i], discs.radius[i], touch, kSlots);
      for (int q = 0; q < nt; ++q) {
        const std::int32_t key = static_cast<std::int32_t>(w) * (1 << 24) + touch[q].feature;
        double xi = 0;
        for (int s = 0; s < kSlots; ++s) {
          const std::size_t idx = i * kSlots + static_cast<std::size_t>(s);
          if (slot_key_[idx] == key && slot_stamp_[idx] == stamp) xi = slot_xi_[idx];
        }
        el += contact_elastic_energy(discs.radius[i] - touch[q].dist, xi, walls[w].law);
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

void Simulation::check_energy() {
  measure_energy();
  if (ledger.residual() > settings.max_energy_residual * ledger.scale() + 1e-300) {
    std::ostringstream m;
    m << "energy grew: kinetic + elastic + dissipated exceeds initial + external work by "
      << ledger.relative_residual() << " of the input";
    flag(m.str());
  }
}

std::size_t Simulation::contact_count() const {
  std::size_t c = 0;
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
      if (dx * dx + dy * dy < rs * rs) ++c;
    }
  WallTouch touch[kSlots];
  for (std::size_t w = 0; w < walls.size(); ++w)
    for (const std::int32_t ii : wall_candidates_[w]) {
      const std::size_t i = static_cast<std::size_t>(ii);
      c += static_cast<std::size_t>(wall_touches(walls[w], width, discs.x[i], discs.y[i], discs.radius[i], touch, kSlots));
    }
  return c;
}

}  // namespace dem2d
