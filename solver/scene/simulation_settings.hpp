#pragma once
// The settings a scene hands its simulation: the one place their defaults are written. The scene
// loader reads each key with the default of this struct (docs/scene_reference.md names the keys);
// build_simulation copies the struct whole, and a hand-built Simulation (tests, the benchmark) starts
// from the same values.
#include "contact/contact_laws.hpp"

namespace dem2d {

struct SimulationSettings {
  double dt = 0;                   // s; derived from [time] dt_fraction x dt_crit, or dt_s
  double periodic_width = 0;       // m, [domain] periodic_width_m; <= 0: not periodic
  double gx = 0, gy = 0;           // m/s^2, [domain] gravity_m_s2
  ContactLaw disc_law;             // disc-disc contacts, [material]
  double thickness = 1e-3;         // m, out-of-plane, [material] thickness_m (disc volume V = pi r^2 t, Eq. 1)
  double skin = 0;                 // neighbour-list skin, m, [neighbours] skin_m; 0: half the smallest radius
  bool sort_discs = true;          // [neighbours] sort_discs: re-sort discs by cell at rebuilds (cache locality)
  // [checks] max_overlap_fraction: blow-up when an overlap exceeds this fraction of the smaller radius
  double max_overlap_fraction = 0.5;
  // [checks] max_energy_growth: blow-up when (|kinetic| + elastic) exceeds this factor times
  // |initial| + |external work|
  double max_energy_growth = 100.0;
  int energy_check_interval = 1000;   // [checks] energy_check_interval_steps (0: never)
  // [output] energy_audit: book the disc-disc contacts' frictional and viscous dissipation. Off, the
  // pair loop skips that bookkeeping (about 10 % of the benchmark's step); trajectories, sliding work
  // (Eq. 2) and the blow-up checks are unchanged, but the audit's dissipation totals are incomplete
  // and are not written.
  bool energy_audit = true;
};

}  // namespace dem2d
