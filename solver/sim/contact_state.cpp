// The contacts file: collected from a simulation at an observed step, and restored into one built
// from a scene whose discs are that step's disc state. What a bit-identical continuation needs
// beyond the state file (compare sim/checkpoint.cpp, which keeps all of it in binary):
//  - the discs' memory order (the order of force summation) and their half-step velocities
//    v_{n-1/2} (the state file has whole-step ones) and forces F_n (kind disc);
//  - the neighbour list's pairs in their order, touching (contact) or not (near), with the
//    tangential springs, and the displacement bound since its build (when the next rebuild comes);
//  - the wall contacts' springs and history slots (wall), the bonds' rest lengths and springs (bond);
//  - each wall's force, contact count and, for load and servo walls, velocity (metadata).
// The wall candidates are found again from the positions: a disc that was not one cannot touch the
// wall before the next rebuild, so the set found now gives the same forces in the same order.
#include "sim/contact_state.hpp"

#include <cmath>
#include <variant>
#include <map>
#include <set>
#include <sstream>

#include "io/input_error.hpp"
#include "boundaries/wall_motion_law.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

template <class T>
void permute(std::vector<T>& v, const std::vector<std::int32_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[static_cast<std::size_t>(order[k])];
  v.swap(out);
}
}  // namespace

ContactsFile Simulation::contacts() const {
  ContactsFile f;
  f.meta["step"] = std::to_string(step_);
  f.meta["time_s"] = num(time_);
  f.meta["neighbour_displacement_bound_m"] = num(disp_bound_);
  for (const Wall& w : walls)
    f.meta["wall " + w.name] = std::string(motion_law(w.motion).name) + " " + num(w.vx) + " " + num(w.vy) + " " + num(w.fx) + " " + num(w.fy) + " " +
                               std::to_string(w.contacts);
  const std::size_t n = discs.size();
  const double W = settings.periodic_width;
  for (std::size_t i = 0; i < n; ++i) {
    ContactRow r;
    r.kind = "disc";
    r.id_i = discs.id[i];
    r.vx = packed_[i].vx;
    r.vy = packed_[i].vy;
    r.omega = packed_[i].om;
    r.fx = force_[i].fx;
    r.fy = force_[i].fy;
    r.torque = force_[i].tq;
    f.rows.push_back(r);
  }
  // The forces of a contact as the contact law gives them at this step (no history increment).
  auto evaluate = [](ContactRow& r, const ContactLaw& law, double delta, double delta_dot, double vt, double meff, double xi) {
    std::visit(
        [&](const auto& l) {
          const ContactForce c = l.force_now(delta, delta_dot, vt, meff, xi);
          r.fn = c.fn;
          r.ft = c.ft;
          r.sliding = l.sliding(c);
        },
        law);
  };
  const auto& start = nlist_.start();
  const auto& partner = nlist_.partner();
  const auto& hist = nlist_.history();
  for (std::size_t i = 0; i < n; ++i) {
    const PackedState& pi = packed_[i];
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[static_cast<std::size_t>(k)]);
      const PackedState& pj = packed_[j];
      ContactRow r;
      r.id_i = discs.id[i];
      r.id_j = discs.id[j];
      r.xi = hist[static_cast<std::size_t>(k)];
      double dx = pj.x - pi.x;
      if (W > 0) dx -= W * std::round(dx / W);
      const double dy = pj.y - pi.y, d = std::hypot(dx, dy), delta = pi.r + pj.r - d;
      r.kind = delta > 0 ? "contact" : "near";
      if (delta > 0) {
        r.nx = dx / d;
        r.ny = dy / d;
        r.overlap = delta;
        r.x = pi.x + r.nx * (pi.r - 0.5 * delta);
        r.y = pi.y + r.ny * (pi.r - 0.5 * delta);
        const double rvx = pj.vx - pi.vx, rvy = pj.vy - pi.vy;
        evaluate(r, settings.disc_law, delta, -(rvx * r.nx + rvy * r.ny), -rvx * r.ny + rvy * r.nx - (pi.om * pi.r + pj.om * pj.r),
                 1.0 / (pi.im + pj.im), r.xi);
      }
      f.rows.push_back(r);
    }
  }
  WallTouch touch[kSlots];
  for (std::size_t i = 0; i < n && !walls.empty(); ++i) {
    const PackedState& p = packed_[i];
    for (int s = 0; s < kSlots; ++s) {
      const std::size_t idx = i * kSlots + static_cast<std::size_t>(s);
      if (slot_stamp_[idx] != step_) continue;  // not touched at this step
      const std::size_t w = static_cast<std::size_t>(slot_key_[idx] >> 24);
      const int feature = slot_key_[idx] & 0xFFFFFF;
      ContactRow r;
      r.kind = "wall";
      r.id_i = discs.id[i];
      r.wall = walls[w].name;
      r.feature = feature;
      r.slot = s;
      r.xi = slot_xi_[idx];
      const int nt = wall_touches(walls[w], W, p.x, p.y, p.r, touch, kSlots);
      for (int q = 0; q < nt; ++q) {
        if (touch[q].feature != feature) continue;
        const Wall& wl = walls[w];
        r.nx = (p.x - touch[q].px) / touch[q].dist;
        r.ny = (p.y - touch[q].py) / touch[q].dist;
        r.overlap = p.r - touch[q].dist;
        r.x = touch[q].px - 0.5 * r.overlap * r.nx;
        r.y = touch[q].py - 0.5 * r.overlap * r.ny;
        const double rvx = p.vx - wl.vx, rvy = p.vy - wl.vy;
        evaluate(r, wl.law, r.overlap, -(rvx * r.nx + rvy * r.ny), -rvx * r.ny + rvy * r.nx - p.om * p.r, 1.0 / p.im, r.xi);
      }
      f.rows.push_back(r);
    }
  }
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(bonds.i[k]), j = static_cast<std::size_t>(bonds.j[k]);
    const PackedState &pi = packed_[i], &pj = packed_[j];
    ContactRow r;
    r.kind = "bond";
    r.id_i = discs.id[i];
    r.id_j = discs.id[j];
    double dx = pj.x - pi.x;
    if (W > 0) dx -= W * std::round(dx / W);
    const double dy = pj.y - pi.y, d = std::hypot(dx, dy);
    r.nx = dx / d;
    r.ny = dy / d;
    r.overlap = bonds.rest_length[k] - d;  // compression positive, stretch negative
    const double gap_mid = pi.r - 0.5 * (pi.r + pj.r - d);
    r.x = pi.x + r.nx * gap_mid;
    r.y = pi.y + r.ny * gap_mid;
    r.fn = bonds.fn[k];
    r.ft = bonds.ft[k];
    r.xi = bonds.xi[k];
    r.rest_length = bonds.rest_length[k];
    f.rows.push_back(r);
  }
  return f;
}

std::string contacts_csv(const Simulation& sim) { return contacts_csv_text(sim.contacts()); }

void Simulation::continue_from(const ContactsFile& f) {
  const std::size_t n = discs.size();
  auto refuse = [&](const ContactRow& r, const std::string& key, const std::string& why) { throw InputError(f.path, r.line, key, why); };
  auto index_of = [&](const ContactRow& r, int id, const char* key) {
    if (id < 0 || static_cast<std::size_t>(id) >= n) refuse(r, key, "disc id " + std::to_string(id) + " is not a disc of the discs file (" + std::to_string(n) + " discs)");
    return static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)]);
  };
  // The pairs touching now (the list initialise() built from the discs file's positions, in the
  // indices before the re-ordering below): the file must list every one of them, or it belongs to
  // another state.
  std::set<std::pair<std::int32_t, std::int32_t>> touching;
  for (std::size_t i = 0; i < n; ++i)
    for (std::int32_t k = nlist_.start()[i]; k < nlist_.start()[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nlist_.partner()[static_cast<std::size_t>(k)]);
      double dx = discs.x[j] - discs.x[i];
      if (settings.periodic_width > 0) dx -= settings.periodic_width * std::round(dx / settings.periodic_width);
      const double dy = discs.y[j] - discs.y[i], rs = discs.radius[i] + discs.radius[j];
      if (dx * dx + dy * dy < rs * rs) touching.insert({std::min(discs.id[i], discs.id[j]), std::max(discs.id[i], discs.id[j])});
    }
  // 1. The discs in the file's memory order, with its half-step velocities.
  std::vector<std::int32_t> order;
  std::vector<std::uint8_t> seen(n, 0);
  for (const ContactRow& r : f.rows) {
    if (r.kind != "disc") continue;
    const std::size_t i = index_of(r, r.id_i, "id_i");
    if (seen[i]++) refuse(r, "id_i", "disc " + std::to_string(r.id_i) + " has a second disc row");
    order.push_back(static_cast<std::int32_t>(i));
  }
  if (order.size() != n)
    throw InputError(f.path, 0, "", "has " + std::to_string(order.size()) + " disc rows, but the discs file has " + std::to_string(n) +
                                        " discs: the two files are not of one written state");
  std::vector<std::int32_t> bond_a(bonds.size()), bond_b(bonds.size());
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    bond_a[k] = discs.id[static_cast<std::size_t>(bonds.i[k])];
    bond_b[k] = discs.id[static_cast<std::size_t>(bonds.j[k])];
  }
  for (auto* v : {&discs.x, &discs.y, &discs.theta, &discs.vx, &discs.vy, &discs.omega, &discs.radius, &discs.mass, &discs.inv_mass,
                  &discs.inv_inertia, &discs.sliding_work, &discs.break_work})
    permute(*v, order);
  for (auto* v : {&discs.x_image, &discs.id, &discs.cluster}) permute(*v, order);
  permute(discs.glued, order);
  for (std::size_t i = 0; i < n; ++i) index_of_id_[static_cast<std::size_t>(discs.id[i])] = static_cast<std::int32_t>(i);
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    bonds.i[k] = index_of_id_[static_cast<std::size_t>(bond_a[k])];
    bonds.j[k] = index_of_id_[static_cast<std::size_t>(bond_b[k])];
  }
  std::vector<PackedForce> file_force(n);
  for (const ContactRow& r : f.rows) {
    if (r.kind != "disc") continue;
    const std::size_t i = index_of(r, r.id_i, "id_i");
    discs.vx[i] = r.vx;
    discs.vy[i] = r.vy;
    discs.omega[i] = r.omega;
    file_force[i] = {r.fx, r.fy, r.torque, 0.0};
  }
  pack_state();
  // 2. The neighbour list, pair by pair in the file's order.
  std::vector<std::int32_t> start(n + 1, 0), partner;
  std::vector<double> hist;
  std::size_t holder = 0;
  for (const ContactRow& r : f.rows) {
    if (r.kind != "contact" && r.kind != "near") continue;
    const std::size_t i = index_of(r, r.id_i, "id_i"), j = index_of(r, r.id_j, "id_j");
    if (i < holder) refuse(r, "id_i", "the pairs are not in the order of the disc rows (the neighbour list's order)");
    for (; holder < i; ++holder) start[holder + 1] = static_cast<std::int32_t>(partner.size());
    if (i == j) refuse(r, "id_j", "a pair of a disc with itself");
    partner.push_back(static_cast<std::int32_t>(j));
    hist.push_back(r.xi);
    touching.erase({std::min(r.id_i, r.id_j), std::max(r.id_i, r.id_j)});
  }
  if (!touching.empty())
    throw InputError(f.path, 0, "", "discs " + std::to_string(touching.begin()->first) + " and " + std::to_string(touching.begin()->second) +
                                        " touch in the discs file, but this file does not list them: the two files are not of one written state");
  for (; holder < n; ++holder) start[holder + 1] = static_cast<std::int32_t>(partner.size());
  nlist_.restore(std::move(start), std::move(partner), std::move(hist), nlist_.rebuild_count());
  // 3. Wall-contact springs in their slots (walls this scene does not have are left out).
  std::map<std::string, std::size_t> wall_index;
  for (std::size_t w = 0; w < walls.size(); ++w) wall_index[walls[w].name] = w;
  std::fill(slot_key_.begin(), slot_key_.end(), -1);
  std::fill(slot_stamp_.begin(), slot_stamp_.end(), -2);
  std::fill(slot_xi_.begin(), slot_xi_.end(), 0.0);
  for (const ContactRow& r : f.rows) {
    if (r.kind != "wall") continue;
    const std::size_t i = index_of(r, r.id_i, "id_i");
    const auto w = wall_index.find(r.wall);
    if (w == wall_index.end()) continue;
    if (r.slot >= kSlots) refuse(r, "slot", "must be below " + std::to_string(kSlots));
    if (r.feature >= (1 << 24)) refuse(r, "feature", "is not a wall feature number");
    const std::size_t idx = i * kSlots + static_cast<std::size_t>(r.slot);
    if (slot_stamp_[idx] == step_ - 1) refuse(r, "slot", "disc " + std::to_string(r.id_i) + " has two wall contacts in this slot");
    slot_key_[idx] = static_cast<std::int32_t>(w->second) * (1 << 24) + r.feature;
    // "touched at the previous step": the wall pass of step 6 below then finds each contact in its own
    // slot (a stamp of this step would read as ended, and the contact would take a new, unloaded slot)
    slot_stamp_[idx] = step_ - 1;
    slot_xi_[idx] = r.xi;
  }
  // 4. Bonds: rest lengths and springs (bonds this scene does not have are left out).
  std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> bond_of;
  for (std::size_t k = 0; k < bonds.size(); ++k) bond_of[{std::min(bond_a[k], bond_b[k]), std::max(bond_a[k], bond_b[k])}] = k;
  for (const ContactRow& r : f.rows) {
    if (r.kind != "bond") continue;
    index_of(r, r.id_i, "id_i");
    index_of(r, r.id_j, "id_j");
    const auto b = bond_of.find({std::min(r.id_i, r.id_j), std::max(r.id_i, r.id_j)});
    if (b == bond_of.end()) continue;
    if (!(r.rest_length > 0)) refuse(r, "rest_length", "must be positive");
    bonds.rest_length[b->second] = r.rest_length;
    bonds.xi[b->second] = r.xi;
  }
  // 5. What the last rebuild left: the displacement bound, wall candidates, per-pair masses.
  const auto bound = f.meta.find("neighbour_displacement_bound_m");
  char* end = nullptr;
  disp_bound_ = bound == f.meta.end() ? NAN : std::strtod(bound->second.c_str(), &end);
  if (!std::isfinite(disp_bound_) || disp_bound_ < 0 || end == bound->second.c_str())
    throw InputError(f.path, 0, "neighbour_displacement_bound_m", "needs a \"# neighbour_displacement_bound_m = ...\" line with a non-negative number");
  find_wall_candidates();
  count_glued_partners();
  index_pair_masses();
  // 6. The forces of the written step: the walls' from the restored contacts (the history untouched),
  // or the file's for a wall of the same name and motion; every disc's from the file.
  const std::vector<double> hist_saved = nlist_.history(), slot_saved = slot_xi_, bond_saved = bonds.xi, work_saved = discs.sliding_work;
  for (PackedForce& p : force_) p.fx = p.fy = p.tq = 0;
  force_dt_ = 0.0;
  compute_forces();
  nlist_.history() = hist_saved;
  slot_xi_ = slot_saved;
  bonds.xi = bond_saved;
  discs.sliding_work = work_saved;
  for (std::size_t i = 0; i < n; ++i) {
    force_[i].fx = file_force[i].fx;
    force_[i].fy = file_force[i].fy;
    force_[i].tq = file_force[i].tq;
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    const auto it = f.meta.find("wall " + wl.name);
    if (it != f.meta.end()) {
      std::istringstream in(it->second);
      std::string motion;
      double vx = 0, vy = 0, fx = 0, fy = 0;
      int contacts = 0;
      if (!(in >> motion >> vx >> vy >> fx >> fy >> contacts))
        throw InputError(f.path, 0, "wall " + wl.name, "must be \"<motion> <vx> <vy> <fx> <fy> <contacts>\"");
      if (motion == motion_law(wl.motion).name) {
        wl.fx = fx;
        wl.fy = fy;
        wl.contacts = contacts;
        if (motion_law(wl.motion).free_normal) {
          wl.vx = vx;
          wl.vy = vy;
        }
      }
    }
    wall_fx_prev_[w] = wl.fx;
    wall_fy_prev_[w] = wl.fy;
  }
  forces_ready_ = true;
  soa_stale_ = false;
  ledger = EnergyLedger{};
  ledger.kinetic = kinetic_energy();
  ledger.elastic = elastic_energy();
  ledger.initial = ledger.kinetic + ledger.elastic;
}

}  // namespace dem2d
