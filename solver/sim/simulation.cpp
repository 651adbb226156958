#include "boundaries/wall_motion_law.hpp"
#include "sim/simulation.hpp"
#include "sim/blow_up_rule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dem2d {

namespace {
template <class T>
void permute_blocks(std::vector<T>& v, const std::vector<std::int32_t>& order, int block) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int s = 0; s < block; ++s) out[k * block + s] = v[static_cast<std::size_t>(order[k]) * block + s];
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
  wall_vx_drift_.assign(walls.size(), 0.0);
  wall_vy_drift_.assign(walls.size(), 0.0);
  force_.assign(n, PackedForce{});
  forces_ready_ = false;
  rebuild();
  for (const Wall& w : walls)
    for (const std::int32_t id : w.glued_ids) discs.glued[static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)])] = 1;
  place_glued_discs();
  sync_discs();
  // F_0 from x_0 and v_0, with no history increment: nothing has moved yet.
  force_dt_ = 0.0;
  compute_forces();
  forces_ready_ = true;
  ledger = EnergyLedger{};
  ledger.elastic = elastic_energy();
  // v_{-1/2} = v_0 - a_0 dt / 2, so that the first kick gives v_{1/2}.
  const double h = 0.5 * settings.dt;
  for (std::size_t i = 0; i < n; ++i) {
    discs.vx[i] -= h * (force_[i].fx * discs.inv_mass[i] + settings.gx);
    discs.vy[i] -= h * (force_[i].fy * discs.inv_mass[i] + settings.gy);
    discs.omega[i] -= h * force_[i].tq * discs.inv_inertia[i];
  }
  for (Wall& w : walls) {
    if (!motion_law(w.motion).force_driven) continue;
    const double fnorm = ((w.load_fx + w.fx) * w.nx + (w.load_fy + w.fy) * w.ny) / (w.mass + glued_mass(w));
    w.vx -= h * fnorm * w.nx;
    w.vy -= h * fnorm * w.ny;
  }
  pack_state();
  ledger.kinetic = kinetic_energy();  // the leapfrog form, from v_{-1/2} and a_0
  ledger.initial = ledger.kinetic + ledger.elastic;
}

void Simulation::pack_state() {
  const std::size_t n = discs.size();
  packed_.resize(n);
  force_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    packed_[i] = {discs.x[i], discs.y[i], discs.vx[i], discs.vy[i], discs.omega[i], discs.radius[i], discs.inv_mass[i], discs.theta[i]};
    force_[i].ii = 2.0 * discs.inv_mass[i] / (discs.radius[i] * discs.radius[i]);
    // A sliding work of -0 (a state file may give one) becomes +0, as the first force pass made it
    // when the pair pass added every disc's sum (+0 without a slip); it adds only to discs with a
    // contact now, and x + 0 = x for every other x (sim/disc_forces.cpp).
    discs.sliding_work[i] += 0.0;
  }
  soa_stale_ = false;
}

void Simulation::sync_discs() {
  if (!soa_stale_) return;
  const std::size_t n = discs.size();
  for (std::size_t i = 0; i < n; ++i) {
    discs.x[i] = packed_[i].x;
    discs.y[i] = packed_[i].y;
    discs.vx[i] = packed_[i].vx;
    discs.vy[i] = packed_[i].vy;
    discs.omega[i] = packed_[i].om;
    discs.theta[i] = packed_[i].theta;
  }
  soa_stale_ = false;
}

void Simulation::rebuild() {
  if (forces_ready_) throw std::logic_error("Simulation::rebuild with pending forces");
  sync_discs();
  bond_id_a_.resize(bonds.size());
  bond_id_b_.resize(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    bond_id_a_[k] = discs.id[static_cast<std::size_t>(bonds.i[k])];
    bond_id_b_[k] = discs.id[static_cast<std::size_t>(bonds.j[k])];
  }
  bonded_.build(discs.size(), bond_id_a_, bond_id_b_);
  const bool resorted = nlist_.rebuild(discs, bonded_);
  if (nlist_.lost_pairs() > 0) {
    std::ostringstream m;
    m << nlist_.lost_pairs() << " touching disc pair(s) moved apart by more than the Verlet skin (" << settings.skin
      << " m) in one step: the motion is not resolved by the time step";
    flag(m.str());
  }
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
  find_wall_candidates();
  count_glued_partners();
  pack_state();
  index_pair_masses();
  disp_bound_ = 0;
}

void Simulation::find_wall_candidates() {
  for (std::size_t w = 0; w < walls.size(); ++w) {
    auto& cand = wall_candidates_[w];
    cand.clear();
    for (std::size_t i = 0; i < discs.size(); ++i)
      if (wall_envelope_distance(walls[w], discs.x[i], discs.y[i]) < discs.radius[i] + settings.skin)
        cand.push_back(static_cast<std::int32_t>(i));
  }
}

// sqrt(m_eff) of every listed pair and every bond, m_eff = 1 / (1/m_i + 1/m_j): the dashpots'
// c = 2 zeta sqrt(k m_eff) without a square root and a division per contact and step; and the bonds'
// slots of the bond pass. Called after every rebuild (bonds change only with a rebuild: damage sets
// topology_changed_) and restore.
void Simulation::index_pair_masses() {
  bond_slots_.build(discs.size(), bonds, discs.inv_mass, discs.radius, settings.max_overlap_fraction);
  const auto& start = nlist_.start();
  const auto& partner = nlist_.partner();
  pair_meff_sqrt_.resize(partner.size());
  pair_owner_.resize(partner.size());
  for (std::size_t i = 0; i + 1 < start.size(); ++i)
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[static_cast<std::size_t>(k)]);
      pair_meff_sqrt_[static_cast<std::size_t>(k)] = 1.0 / std::sqrt(discs.inv_mass[i] + discs.inv_mass[j]);
      pair_owner_[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(i);
    }
}

void Simulation::count_glued_partners() {
  for (Wall& w : walls) w.glued_partners = 0;
  // only a servo's stiffness bound uses the count: a scene without a glued servo wall pays nothing
  if (std::none_of(walls.begin(), walls.end(), [](const Wall& w) { return motion_law(w.motion).holds_target && !w.glued_ids.empty(); }))
    return;
  const std::size_t n = discs.size();
  std::vector<std::int32_t> wall_of(n, -1);  // the wall a disc is glued to
  for (std::size_t w = 0; w < walls.size(); ++w)
    for (const std::int32_t id : walls[w].glued_ids) wall_of[static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)])] = static_cast<std::int32_t>(w);
  auto count = [&](std::size_t i, std::size_t j) {
    if (wall_of[i] == wall_of[j]) return;
    if (wall_of[i] >= 0) ++walls[static_cast<std::size_t>(wall_of[i])].glued_partners;
    if (wall_of[j] >= 0) ++walls[static_cast<std::size_t>(wall_of[j])].glued_partners;
  };
  const auto& start = nlist_.start();
  const auto& partner = nlist_.partner();
  for (std::size_t i = 0; i < n; ++i)
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) count(i, static_cast<std::size_t>(partner[static_cast<std::size_t>(k)]));
  for (std::size_t k = 0; k < bonds.size(); ++k) count(static_cast<std::size_t>(bonds.i[k]), static_cast<std::size_t>(bonds.j[k]));
}

void Simulation::compute_forces() {
  bad_i_ = -1;
  bad_bond_ = false;
  if (!walls.empty()) wall_forces();
  const bool periodic = settings.periodic_width > 0, audit = settings.energy_audit;
  if (bonds.size()) {
    if (periodic) audit ? bond_forces<true, true>() : bond_forces<true, false>();
    else audit ? bond_forces<false, true>() : bond_forces<false, false>();
  }
  disc_forces();
  if (!walls.empty()) add_glued_forces_and_wall_work();
  if (bad_i_ >= 0) {
    std::ostringstream m;
    m << (bad_bond_ ? "bond deformation" : "overlap") << " above " << settings.max_overlap_fraction << " of the smaller radius between disc id "
      << discs.id[static_cast<std::size_t>(bad_i_)];
    if (bad_j_ >= 0) m << " and disc id " << discs.id[static_cast<std::size_t>(bad_j_)];
    else m << " and a wall";
    flag(m.str());
  }
}

void Simulation::step() {
  force_dt_ = settings.dt;
  const bool periodic = settings.periodic_width > 0, gravity = settings.gx != 0 || settings.gy != 0;
  if (!forces_ready_) compute_forces();  // F_n (unless observe() computed it already)
  if (periodic) gravity ? kick_drift<true, true>() : kick_drift<true, false>();
  else gravity ? kick_drift<false, true>() : kick_drift<false, false>();
  forces_ready_ = false;
  soa_stale_ = true;
  if (gravity && !walls.empty()) remove_glued_gravity_power();
  move_walls();
  if (!walls.empty()) place_glued_discs();
  after_kick();
  ++step_;
  time_ += settings.dt;
  if (damage.enabled()) apply_damage();
  if (disp_bound_ > 0.5 * settings.skin || topology_changed_) {
    rebuild();
    topology_changed_ = false;
  }
  if (settings.energy_check_interval > 0 && step_ % settings.energy_check_interval == 0) check_energy();
}

void Simulation::after_kick() {
  ledger.external += gravity_power_ * settings.dt;
  if (!std::isfinite(finite_probe_)) {
    for (std::size_t i = 0; i < packed_.size(); ++i) {
      const PackedState& p = packed_[i];
      if (!std::isfinite(p.vx + p.vy + p.om + p.x + p.y)) {
        std::ostringstream m;
        m << "non-finite position or velocity of disc id " << discs.id[i];
        flag(m.str());
        break;
      }
    }
  }
  double wall_speed = 0;
  // A wall's tangential motion does not move its envelope (candidates are a band along the normal);
  // it matters only through the discs glued to it.
  for (const Wall& w : walls)
    wall_speed = std::max(wall_speed, w.glued_ids.empty() ? std::fabs(w.vx * w.nx + w.vy * w.ny) : std::hypot(w.vx, w.vy));
  disp_bound_ += (std::sqrt(vmax2_) + wall_speed) * settings.dt;
}

bool Simulation::advance(std::int64_t n) {
  for (std::int64_t k = 0; k < n && !blow_up_.detected; ++k) step();
  sync_discs();
  return !blow_up_.detected;
}

void Simulation::observe() {
  if (!forces_ready_) {
    force_dt_ = settings.dt;
    compute_forces();
    forces_ready_ = true;
  }
  sync_discs();
  ledger.kinetic = kinetic_energy();
  ledger.elastic = elastic_energy();
}

void Simulation::flag(const std::string& what) {
  if (blow_up_.detected) return;
  blow_up_.detected = true;
  blow_up_.step = step_;
  blow_up_.what = what;
}

void Simulation::check_energy() {
  observe();
  const std::string why = blow_up_reason(ledger, walls, settings.max_energy_growth);
  if (!why.empty()) flag(why);
}

}  // namespace dem2d
