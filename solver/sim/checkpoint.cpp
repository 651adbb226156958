// Checkpoints: the complete state of a Simulation at an observed step, so that a resumed run is
// bit-identical to an uninterrupted one (the neighbour list is restored in its exact order, because
// the order of force summation decides the last bits). One field list, `transfer`, serves writing
// and reading, so the two cannot drift apart.
#include "sim/simulation.hpp"

#include <variant>

#include "io/binary_stream.hpp"

namespace dem2d {

namespace {
constexpr std::uint64_t kMagic = 0x32504b43324d4544ull;  // "DEM2CKP2"

template <class A, class Wl>
void transfer_wall(A& a, Wl& x) {
  a.io(x.name);
  a.io(x.shape);
  a.io(x.motion);
  for (auto* v : {&x.ox, &x.oy, &x.nx, &x.ny, &x.period, &x.height, &x.vx, &x.vy, &x.load_fx, &x.load_fy, &x.mass, &x.servo_gain, &x.servo_max_speed, &x.servo_kn, &x.fx, &x.fy, &x.dx_total, &x.dy_total}) a.io(*v);
  a.io(x.teeth);
  a.io(x.contacts);
  a.io(x.glued_partners);
  std::visit([&a](auto& law) { a.io(law); }, x.law);  // the law's parameters (its kind is the scene's)
  a.io(x.glued_ids);
  a.io(x.glued_dx);
  a.io(x.glued_dy);
  a.io(x.glued_theta);
}

template <class A, class E>
void transfer_event(A& a, E& e) {
  a.io(e.step);
  a.io(e.time);
  a.io(e.disc_id);
  a.io(e.cluster);
  a.io(e.cluster_type);
  a.io(e.criterion);
  for (auto* v : {&e.sliding_work, &e.threshold_work, &e.max_bond_tension, &e.max_bond_shear}) a.io(*v);
}

// A count written before a list; on reading it sizes the list.
template <class V>
void transfer_count(BinaryWriter& a, V& list) { a.put(static_cast<std::uint64_t>(list.size())); }
template <class V>
void transfer_count(BinaryReader& a, V& list) {
  std::uint64_t n = 0;
  a.get(n);
  list.resize(n);
}
}  // namespace

template <class A>
void Simulation::transfer(A& a, std::vector<std::int32_t>& start, std::vector<std::int32_t>& partner,
                          std::vector<double>& hist, std::int64_t& rebuilds) {
  a.io(step_);
  a.io(time_);
  a.io(disp_bound_);
  a.io(ledger);
  discs.for_each_field([&a](auto& field, auto) { a.io(field); });
  a.io(force_);
  a.io(start);
  a.io(partner);
  a.io(hist);
  a.io(rebuilds);
  std::uint64_t nw = walls.size();
  a.io(nw);
  if (nw != walls.size()) throw std::runtime_error("the checkpoint has another number of walls than the scene");
  for (Wall& x : walls) transfer_wall(a, x);
  wall_candidates_.resize(walls.size());
  for (auto& c : wall_candidates_) a.io(c);
  a.io(slot_key_);
  a.io(slot_stamp_);
  for (auto* v : {&slot_xi_, &wall_fx_prev_, &wall_fy_prev_, &wall_vx_drift_, &wall_vy_drift_}) a.io(*v);
  for (auto* v : {&bonds.i, &bonds.j, &bonds.cluster}) a.io(*v);
  for (auto* v : {&bonds.rest_length, &bonds.xi, &bonds.fn, &bonds.ft}) a.io(*v);
  transfer_count(a, clusters.clusters);
  for (ClusterState& c : clusters.clusters) {
    a.io(c.shape.type_name);
    a.io(c.shape.centres);
    a.io(c.shape.radii);
    a.io(c.shape.bonds);
    a.io(c.members);
    a.io(c.alive);
  }
  transfer_count(a, break_events);
  for (BreakEvent& e : break_events) transfer_event(a, e);
}

std::string Simulation::checkpoint() {
  observe();  // forces of this step computed and `discs` in sync
  BinaryWriter w;
  w.put(kMagic);
  std::vector<std::int32_t> start = nlist_.start(), partner = nlist_.partner();
  std::vector<double> hist = nlist_.history();
  std::int64_t rebuilds = nlist_.rebuild_count();
  transfer(w, start, partner, hist, rebuilds);
  return w.bytes();
}

void Simulation::restore(const std::string& bytes) {
  BinaryReader r(bytes);
  std::uint64_t magic = 0;
  r.get(magic);
  if (magic != kMagic) throw std::runtime_error("not a dem2d checkpoint (or another version)");
  std::vector<std::int32_t> start, partner;
  std::vector<double> hist;
  std::int64_t rebuilds = 0;
  transfer(r, start, partner, hist, rebuilds);
  if (!r.done()) throw std::runtime_error("checkpoint has trailing bytes");
  nlist_.configure(settings.periodic_width, settings.skin, settings.sort_discs);
  nlist_.restore(std::move(start), std::move(partner), std::move(hist), rebuilds);
  index_of_id_.resize(discs.size());
  for (std::size_t i = 0; i < discs.size(); ++i) index_of_id_[static_cast<std::size_t>(discs.id[i])] = static_cast<std::int32_t>(i);
  pack_state();
  index_pair_masses();
  forces_ready_ = true;
  soa_stale_ = false;
  topology_changed_ = false;
  blow_up_ = BlowUp{};
}

template void Simulation::transfer(BinaryWriter&, std::vector<std::int32_t>&, std::vector<std::int32_t>&, std::vector<double>&, std::int64_t&);
template void Simulation::transfer(BinaryReader&, std::vector<std::int32_t>&, std::vector<std::int32_t>&, std::vector<double>&, std::int64_t&);

}  // namespace dem2d
