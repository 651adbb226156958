#pragma once
// A simulation assembled from only the parts a scene names: discs always; walls, bonds, gravity and
// the periodic seam only when present. One step of explicit central difference (DESIGN.md sec. 2):
//   v_{n+1/2} = v_{n-1/2} + (F_n / m + g) dt,   x_{n+1} = x_n + v_{n+1/2} dt   (same for theta, omega)
//   F_{n+1} from x_{n+1} and, for the dashpots, v_{n+1/2}.
// After step() the arrays hold x_{n+1}, v_{n+1/2} and F_{n+1}.
#include <cstdint>
#include <string>
#include <vector>

#include "boundaries/wall.hpp"
#include "contact/bonds.hpp"
#include "contact/contact_law.hpp"
#include "contact/neighbour_list.hpp"
#include "core/discs.hpp"
#include "observe/energy_ledger.hpp"

namespace dem2d {

struct SimulationSettings {
  double dt = 0;                   // s
  double periodic_width = 0;       // m; <= 0: not periodic
  double gx = 0, gy = 0;           // m/s^2
  ContactLaw disc_law;             // disc-disc contacts
  double skin = 0;                 // neighbour-list skin, m
  bool sort_discs = true;          // re-sort discs by cell at rebuilds (cache locality)
  double max_overlap_fraction = 0.5;  // blow-up: overlap above this fraction of the smaller radius
  double max_energy_residual = 0.5;   // blow-up: energy residual above this fraction of the input
  int energy_check_interval = 1000;   // steps between energy checks (0: never)
};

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
  SimulationSettings settings;
  EnergyLedger ledger;

  // Builds the neighbour list, computes F_0 and sets v_{-1/2} = v_0 - a_0 dt / 2.
  void initialise();
  void step();
  // Advances up to n steps; stops early at a blow-up (returns false).
  bool advance(std::int64_t n);

  std::int64_t step_count() const { return step_; }
  double time() const { return time_; }
  const BlowUp& blow_up() const { return blow_up_; }

  // Kinetic and elastic energy now (whole-step velocities); also stores them in the ledger.
  void measure_energy();
  double kinetic_energy() const;
  double elastic_energy() const;
  // Whole-step velocity of disc i.
  double vx_now(std::size_t i) const { return discs.vx[i] + 0.5 * settings.dt * (discs.fx[i] * discs.inv_mass[i] + settings.gx); }
  double vy_now(std::size_t i) const { return discs.vy[i] + 0.5 * settings.dt * (discs.fy[i] * discs.inv_mass[i] + settings.gy); }
  double omega_now(std::size_t i) const { return discs.omega[i] + 0.5 * settings.dt * discs.torque[i] * discs.inv_inertia[i]; }

  std::size_t contact_count() const;         // touching disc-disc and disc-wall pairs now
  const NeighbourList& neighbours() const { return nlist_; }
  std::int64_t rebuilds() const { return nlist_.rebuild_count(); }
  // index_of_id()[id] = current index of the disc with that persistent id
  const std::vector<std::int32_t>& index_of_id() const { return index_of_id_; }

 private:
  void rebuild();
  void kick_drift();
  void compute_forces();
  template <bool Periodic> void disc_disc_forces();
  void wall_forces();
  void bond_forces();
  void account_wall_work();
  void check_energy();
  void flag(const std::string& what);

  NeighbourList nlist_;
  std::int64_t step_ = 0;
  double time_ = 0;
  double disp_bound_ = 0;   // bound on disc displacement since the last rebuild, m
  double force_dt_ = 0;           // dt of the history increments (0 for F_0)
  std::int64_t force_stamp_ = 0;  // step index of the forces being computed
  BlowUp blow_up_;
  double overlap_limit_ratio_ = 0;
  std::int32_t bad_i_ = -1, bad_j_ = -1;
  std::vector<std::int32_t> index_of_id_;

  // Wall contacts: candidates per wall, and up to kSlots tangential histories per disc.
  static constexpr int kSlots = 4;
  std::vector<std::vector<std::int32_t>> wall_candidates_;
  std::vector<std::int32_t> slot_key_;
  std::vector<std::int64_t> slot_stamp_;
  std::vector<double> slot_xi_;
  std::vector<double> wall_fx_prev_, wall_fy_prev_;
};

}  // namespace dem2d
