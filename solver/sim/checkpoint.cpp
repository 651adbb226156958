// Checkpoints: the complete state of a Simulation at an observed step, so that a resumed run is
// bit-identical to an uninterrupted one (the neighbour list is restored in its exact order, because
// the order of force summation decides the last bits).
#include "sim/simulation.hpp"

#include "io/binary_stream.hpp"

namespace dem2d {

namespace {
constexpr std::uint64_t kMagic = 0x31504b43324d4544ull;  // "DEM2CKP1"

void put_wall(BinaryWriter& w, const Wall& x) {
  w.put(x.name);
  w.put(static_cast<int>(x.shape));
  w.put(static_cast<int>(x.motion));
  for (double v : {x.ox, x.oy, x.nx, x.ny, x.period, x.height, x.vx, x.vy, x.load_fx, x.load_fy, x.mass, x.fx, x.fy, x.dx_total, x.dy_total}) w.put(v);
  w.put(x.teeth);
  w.put(x.law);
  w.put(x.glued_ids);
  w.put(x.glued_dx);
  w.put(x.glued_dy);
  w.put(x.glued_theta);
}

void get_wall(BinaryReader& r, Wall& x) {
  r.get(x.name);
  int shape = 0, motion = 0;
  r.get(shape);
  r.get(motion);
  x.shape = static_cast<WallShape>(shape);
  x.motion = static_cast<WallMotion>(motion);
  for (double* v : {&x.ox, &x.oy, &x.nx, &x.ny, &x.period, &x.height, &x.vx, &x.vy, &x.load_fx, &x.load_fy, &x.mass, &x.fx, &x.fy, &x.dx_total, &x.dy_total}) r.get(*v);
  r.get(x.teeth);
  r.get(x.law);
  r.get(x.glued_ids);
  r.get(x.glued_dx);
  r.get(x.glued_dy);
  r.get(x.glued_theta);
}
}  // namespace

std::string Simulation::checkpoint() {
  observe();  // forces of this step computed and `discs` in sync
  BinaryWriter w;
  w.put(kMagic);
  w.put(step_);
  w.put(time_);
  w.put(disp_bound_);
  w.put(ledger);
  // discs
  for (const auto* v : {&discs.x, &discs.y, &discs.theta, &discs.vx, &discs.vy, &discs.omega, &discs.radius, &discs.mass,
                        &discs.inv_mass, &discs.inv_inertia, &discs.sliding_work, &discs.break_work})
    w.put(*v);
  w.put(discs.x_image);
  w.put(discs.id);
  w.put(discs.cluster);
  w.put(discs.glued);
  w.put(force_);
  // neighbour list, in its exact order
  w.put(nlist_.start());
  w.put(nlist_.partner());
  w.put(nlist_.history());
  w.put(static_cast<std::int64_t>(nlist_.rebuild_count()));
  // walls and their contacts
  w.put(static_cast<std::uint64_t>(walls.size()));
  for (const Wall& x : walls) put_wall(w, x);
  for (const auto& c : wall_candidates_) w.put(c);
  w.put(slot_key_);
  w.put(slot_stamp_);
  w.put(slot_xi_);
  w.put(wall_fx_prev_);
  w.put(wall_fy_prev_);
  w.put(wall_vx_drift_);
  w.put(wall_vy_drift_);
  // bonds and clusters
  w.put(bonds.i);
  w.put(bonds.j);
  w.put(bonds.rest_length);
  w.put(bonds.xi);
  w.put(bonds.cluster);
  w.put(bonds.fn);
  w.put(bonds.ft);
  w.put(static_cast<std::uint64_t>(clusters.clusters.size()));
  for (const ClusterState& c : clusters.clusters) {
    w.put(c.shape.type_name);
    w.put(c.shape.centres);
    w.put(c.shape.radii);
    w.put(c.shape.bonds);
    w.put(c.members);
    w.put(static_cast<std::uint8_t>(c.alive));
  }
  w.put(static_cast<std::uint64_t>(break_events.size()));
  for (const BreakEvent& e : break_events) {
    w.put(e.step);
    w.put(e.time);
    w.put(e.disc_id);
    w.put(e.cluster);
    w.put(e.cluster_type);
    w.put(e.criterion);
    for (double v : {e.sliding_work, e.threshold_work, e.max_bond_tension, e.max_bond_shear}) w.put(v);
  }
  return w.bytes();
}

void Simulation::restore(const std::string& bytes) {
  BinaryReader r(bytes);
  std::uint64_t magic = 0;
  r.get(magic);
  if (magic != kMagic) throw std::runtime_error("not a dem2d checkpoint (or another version)");
  r.get(step_);
  r.get(time_);
  r.get(disp_bound_);
  r.get(ledger);
  for (auto* v : {&discs.x, &discs.y, &discs.theta, &discs.vx, &discs.vy, &discs.omega, &discs.radius, &discs.mass,
                  &discs.inv_mass, &discs.inv_inertia, &discs.sliding_work, &discs.break_work})
    r.get(*v);
  r.get(discs.x_image);
  r.get(discs.id);
  r.get(discs.cluster);
  r.get(discs.glued);
  r.get(force_);
  std::vector<std::int32_t> start, partner;
  std::vector<double> hist;
  std::int64_t rebuilds = 0;
  r.get(start);
  r.get(partner);
  r.get(hist);
  r.get(rebuilds);
  nlist_.configure(settings.periodic_width, settings.skin, settings.sort_discs);
  nlist_.restore(std::move(start), std::move(partner), std::move(hist), rebuilds);
  std::uint64_t nw = 0;
  r.get(nw);
  if (nw != walls.size()) throw std::runtime_error("the checkpoint has another number of walls than the scene");
  for (Wall& x : walls) get_wall(r, x);
  wall_candidates_.assign(walls.size(), {});
  for (auto& c : wall_candidates_) r.get(c);
  r.get(slot_key_);
  r.get(slot_stamp_);
  r.get(slot_xi_);
  r.get(wall_fx_prev_);
  r.get(wall_fy_prev_);
  r.get(wall_vx_drift_);
  r.get(wall_vy_drift_);
  r.get(bonds.i);
  r.get(bonds.j);
  r.get(bonds.rest_length);
  r.get(bonds.xi);
  r.get(bonds.cluster);
  r.get(bonds.fn);
  r.get(bonds.ft);
  std::uint64_t nc = 0;
  r.get(nc);
  clusters.clusters.assign(nc, ClusterState{});
  for (ClusterState& c : clusters.clusters) {
    r.get(c.shape.type_name);
    r.get(c.shape.centres);
    r.get(c.shape.radii);
    r.get(c.shape.bonds);
    r.get(c.members);
    std::uint8_t alive = 0;
    r.get(alive);
    c.alive = alive != 0;
  }
  std::uint64_t ne = 0;
  r.get(ne);
  break_events.assign(ne, BreakEvent{});
  for (BreakEvent& e : break_events) {
    r.get(e.step);
    r.get(e.time);
    r.get(e.disc_id);
    r.get(e.cluster);
    r.get(e.cluster_type);
    r.get(e.criterion);
    for (double* v : {&e.sliding_work, &e.threshold_work, &e.max_bond_tension, &e.max_bond_shear}) r.get(*v);
  }
  if (!r.done()) throw std::runtime_error("checkpoint has trailing bytes");
  index_of_id_.resize(discs.size());
  for (std::size_t i = 0; i < discs.size(); ++i) index_of_id_[static_cast<std::size_t>(discs.id[i])] = static_cast<std::int32_t>(i);
  pack_state();
  forces_ready_ = true;
  soa_stale_ = false;
  topology_changed_ = false;
  blow_up_ = BlowUp{};
}

}  // namespace dem2d
