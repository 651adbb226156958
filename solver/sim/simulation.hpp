#pragma once
// A simulation assembled from only the parts a scene names: discs always; walls, bonds, gravity and
// the periodic seam only when present.
//
// Time integration: explicit central difference (docs/design.md section 2.1; leapfrog form)
//   v_{n+1/2} = v_{n-1/2} + (F_n / m + g) dt,   x_{n+1} = x_n + v_{n+1/2} dt   (theta, omega alike)
// with F_n computed from x_n and, for the dashpots, v_{n-1/2}.
//
// One step computes F_n (walls, bonds, then the disc-disc pass) and then kicks and drifts every disc
// to x_{n+1}. An observation at step n (energies, whole-step velocities, outputs) needs F_n:
// observe() computes it without moving the discs, and the next step reuses it, so observing never
// changes a trajectory.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "boundaries/wall.hpp"
#include "clusters/cluster_set.hpp"
#include "clusters/reference_tables.hpp"
#include "damage/damage_settings.hpp"
#include "contact/bond_slots.hpp"
#include "contact/bonds.hpp"
#include "contact/contact_laws.hpp"
#include "contact/neighbour_list.hpp"
#include "core/discs.hpp"
#include "io/contacts_csv.hpp"
#include "scene/simulation_settings.hpp"
#include "sim/energy_ledger.hpp"

namespace dem2d {

struct BlowUp {
  bool detected = false;
  std::int64_t step = 0;
  std::string what;  // which disc(s), which quantity
};

class Simulation {
 public:
  Discs discs;
  std::vector<Wall> walls;
  Bonds bonds;
  ClusterSet clusters;                 // empty for a scene without clusters
  DamageSettings damage;               // off unless the scene has a [damage] table
  std::shared_ptr<const clusters::DeclusteringTable> table1;  // for declustering mode "table"
  std::vector<BreakEvent> break_events;
  SimulationSettings settings;
  EnergyLedger ledger;

  // Builds the neighbour list, computes F_0 (from x_0, v_0) and sets v_{-1/2} = v_0 - a_0 dt / 2.
  void initialise();
  void step();
  // Advances up to n steps; stops early at a blow-up (returns false).
  bool advance(std::int64_t n);

  // Makes the current step observable: computes F_n if not yet done, updates `discs` and the
  // ledger's kinetic and elastic energy. Call before reading forces or whole-step velocities.
  void observe();

  // The complete state at the current step (observes it first), and its restoration into a
  // simulation built from the same scene: the continuation is bit-identical (sim/checkpoint.cpp).
  std::string checkpoint();
  void restore(const std::string& bytes);

  // The contacts file of the current step (after observe()), and the continuation from one written
  // with the disc state this simulation was built from (sim/contact_state.cpp): bit-identical to the
  // run that wrote it. Throws InputError for a file that does not fit.
  ContactsFile contacts() const;
  void continue_from(const ContactsFile& f);

  std::int64_t step_count() const { return step_; }
  double time() const { return time_; }
  const BlowUp& blow_up() const { return blow_up_; }

  // Glues discs (persistent ids) to wall w: from now on they move with it, without rotation.
  void glue(std::size_t w, const std::vector<std::int32_t>& ids);

  // Valid after observe(): whole-step velocities and forces of disc i (a glued disc: its wall's).
  double vx_now(std::size_t i) const { return discs.glued[i] ? discs.vx[i] : discs.vx[i] + 0.5 * settings.dt * (force_[i].fx * discs.inv_mass[i] + settings.gx); }
  double vy_now(std::size_t i) const { return discs.glued[i] ? discs.vy[i] : discs.vy[i] + 0.5 * settings.dt * (force_[i].fy * discs.inv_mass[i] + settings.gy); }
  double omega_now(std::size_t i) const { return discs.glued[i] ? 0.0 : discs.omega[i] + 0.5 * settings.dt * force_[i].tq * discs.inv_inertia[i]; }
  double fx(std::size_t i) const { return force_[i].fx; }
  double fy(std::size_t i) const { return force_[i].fy; }
  double torque(std::size_t i) const { return force_[i].tq; }
  double kinetic_energy() const;  // leapfrog form m v_{n-1/2}.v_{n+1/2}/2 (after observe()): the audit's
  // m v_n^2/2 + I omega_n^2/2 with the whole-step velocities the state files write (after observe())
  double kinetic_energy_whole_step() const;
  double elastic_energy() const;
  std::size_t contact_count() const { return contact_stats().count; }  // touching disc-disc pairs plus disc-wall features
  struct ContactStats {
    std::size_t count = 0;          // touching disc-disc pairs (bonds excluded) plus disc-wall features
    double normal_force_sum = 0;    // sum of their elastic normal forces kn delta, N
  };
  ContactStats contact_stats() const;

  const NeighbourList& neighbours() const { return nlist_; }
  std::int64_t rebuilds() const { return nlist_.rebuild_count(); }
  // index_of_id()[id] = current index of the disc with that persistent id
  const std::vector<std::int32_t>& index_of_id() const { return index_of_id_; }

 private:
  // One 64-byte record of kinematics per disc for the hot loop (a partner costs one cache line) and
  // one 32-byte force accumulator. While stepping these are the truth; `discs` is synced on demand.
  struct alignas(64) PackedState { double x, y, vx, vy, om, r, im, theta; };
  // ii = 1/I = 2 / (m r^2) rides in the force record's fourth slot, beside the torque it multiplies
  // in the kick (no division per disc and step); the kick clears fx, fy, tq only.
  struct alignas(32) PackedForce { double fx = 0, fy = 0, tq = 0, ii = 0; };

  void rebuild();
  void find_wall_candidates();  // the discs near each wall (at rebuilds)
  void index_pair_masses();
  void count_glued_partners();  // for the servo's stiffness bound (boundaries/servo.hpp)
  void pack_state();
  void sync_discs();
  void compute_forces();
  void disc_forces();  // for the scene's contact law, in the pair loop below
  template <bool Periodic, bool Audit, class Law> void disc_forces(Law law);
  template <bool Periodic, bool Gravity> void kick_drift();
  void wall_forces();
  // One wall's contacts under its law; adds the slips and dashpot work to the sums (friction, sliding, viscous).
  template <class Law> void wall_contacts(std::size_t w, Law law, double& friction, double& sliding, double& viscous);
  template <bool Periodic, bool Audit> void bond_forces();
  void add_glued_forces_and_wall_work();
  void move_walls();
  void place_glued_discs();
  void remove_glued_gravity_power();
  double glued_mass(const Wall& w) const;
  void after_kick();
  void apply_damage();
  void check_energy();
  void flag(const std::string& what);
  // The checkpoint's field list, for BinaryWriter and BinaryReader alike (sim/checkpoint.cpp).
  template <class A>
  void transfer(A& a, std::vector<std::int32_t>& start, std::vector<std::int32_t>& partner, std::vector<double>& hist,
                std::int64_t& rebuilds);

  std::vector<PackedState> packed_;
  std::vector<PackedForce> force_;
  bool forces_ready_ = false;  // F_n of the current step is in force_
  bool soa_stale_ = false;     // `discs` kinematics older than packed_

  NeighbourList nlist_;
  BondedPairs bonded_;  // the pairs the neighbour list leaves to the bonds (by id), rebuilt with it
  std::vector<std::int32_t> bond_id_a_, bond_id_b_;  // scratch of rebuild
  std::vector<double> pair_meff_sqrt_;  // per listed pair (index_pair_masses)
  std::vector<std::int32_t> pair_owner_;  // per listed pair: its first disc i (index_pair_masses)
  // The touching pairs of one block of listed pairs in the disc-disc pass (sim/disc_forces.cpp):
  // scratch kept with the simulation, so that the pass allocates nothing; room for up to three
  // repeated entries that fill the last register.
  struct TouchingPairs {
    static constexpr std::size_t kBlock = 256;
    alignas(32) double dx[kBlock + 4], dy[kBlock + 4], d2[kBlock + 4];
    std::int32_t i[kBlock + 4], j[kBlock + 4], k[kBlock + 4];
    void repeat(std::size_t to, std::size_t from) {
      i[to] = i[from], j[to] = j[from], k[to] = k[from];
      dx[to] = dx[from], dy[to] = dy[from], d2[to] = d2[from];
    }
  };
  TouchingPairs touching_;
  BondSlots bond_slots_;  // the bonds in the bond pass's order (index_pair_masses)
  std::int64_t step_ = 0;
  double time_ = 0;
  double disp_bound_ = 0;      // bound on disc displacement since the last rebuild, m
  bool topology_changed_ = false;  // bonds broke: pairs of a former cluster may now touch
  double force_dt_ = 0;        // dt of the history increments (0 for F_0)
  // Collected by the kick of this step:
  double vmax2_ = 0, finite_probe_ = 0, gravity_power_ = 0;
  BlowUp blow_up_;
  std::int32_t bad_i_ = -1, bad_j_ = -1;
  bool bad_bond_ = false;  // the flagged pair is a bond (deformed beyond the overlap limit)
  std::vector<std::int32_t> index_of_id_;
  std::vector<std::int32_t> marked_;  // scratch of apply_damage: the discs a criterion marks

  // Wall contacts: candidates per wall, and up to kSlots tangential histories per disc, each tagged
  // with the step it was last touched at (a history not touched at the previous step has ended).
  static constexpr int kSlots = 4;
  std::vector<std::vector<std::int32_t>> wall_candidates_;
  std::vector<std::int32_t> slot_key_;
  std::vector<std::int64_t> slot_stamp_;
  std::vector<double> slot_xi_;
  std::vector<double> wall_fx_prev_, wall_fy_prev_;  // F at the previous step (trapezoidal work)
  std::vector<double> wall_vx_drift_, wall_vy_drift_;  // velocity of the last drift
};

}  // namespace dem2d
