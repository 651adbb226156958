#pragma once
// A checked scene: everything a run needs, in SI units, with the derived time step.
// The file format is documented in docs/scene_reference.md.
#include <array>
#include <string>
#include <vector>

#include "boundaries/wall.hpp"
#include "clusters/declustering.hpp"
#include "contact/contact_laws.hpp"
#include "core/disc_spec.hpp"
#include "damage/damage_settings.hpp"
#include "io/contacts_csv.hpp"
#include "io/scene_record.hpp"
#include "scene/rest_thresholds.hpp"
#include "scene/simulation_settings.hpp"

namespace dem2d {

struct Scene {
  std::string file, name;
  // Every file the run reads (the scene first, then discs, clusters and contacts files and reference
  // tables), as the loader opened them; a checkpoint records their hashes (run/run_inputs.hpp).
  std::vector<std::string> input_files;
  // [time]
  double dt_fraction = 0;      // of dt_crit; 0 when dt_s is given
  double dt_given = 0;         // s; 0 when dt_fraction is given
  bool allow_unstable_dt = false;
  double duration = 0;         // s
  // [domain], [material] thickness and disc law, [output] energy_audit, [checks], [neighbours], and
  // the derived step dt: what the simulation is built with (scene/simulation_settings.hpp)
  SimulationSettings settings;
  // [material]
  double density = 0;
  // bodies
  std::vector<DiscSpec> discs;
  std::vector<Wall> walls;
  // [[bond]] pairs (disc indices in input order) and [bond_material]; bonds read from a clusters file
  // carry their rest length and tangential spring (NaN and 0 otherwise: the rest length is then the
  // initial centre distance)
  std::vector<std::array<int, 2>> bonds;
  std::vector<double> bond_rest_length, bond_xi;
  LinearSpringLaw bond_law;  // the bonds' springs: linear (paper section I.A), whatever the contact law
  // [[cluster]] (and [discs_file] clusters_path): each placed cluster's discs (indices into `discs`, in local-number order) and its
  // reference shape; its bonds are in `bonds` too.
  struct Cluster {
    std::vector<int> discs;
    clusters::ClusterShape shape;
    bool alive = true;  // a cluster of a clusters file may have broken up already
  };
  std::vector<Cluster> clusters;
  // [discs_file] contacts_path: the contact history of the discs file's step (read back exactly)
  bool has_contacts = false;
  ContactsFile contacts;
  // [discs_file] sliding_work: "keep" continues the ledger's total sliding work (Eq. 2) from the discs
  // file (its "# sliding_work_total_J" line) beside the discs' W_i; "reset" starts both at zero
  double initial_sliding_work = 0;  // J
  // [damage]
  DamageSettings damage;
  // [output]
  long output_interval = 0;    // steps between time-series rows
  std::vector<double> state_times;  // s
  long vtk_interval = 0;       // steps; 0: no VTK
  bool vtk_ascii = false;      // [output] vtk_format = "ascii" (default "binary": io/vtk_polydata.hpp)
  int layers = 0;              // layer profiles (observe/layer_profile.hpp); 0: none
  long checkpoint_interval = 0;  // steps between checkpoints (a multiple of output_interval); 0: default
  bool contacts_output = true;  // a contacts file beside every written disc state
  // [probes]: per-step rows of chosen discs in probes.csv (run/probes_csv.hpp); interval 0: none
  std::vector<int> probe_discs;  // disc indices (input order = persistent ids)
  long probe_interval = 0;       // steps
  // [stop]
  RestCriterion rest;
  // derived
  double dt_crit = 0;
  long steps = 0;
  // the scene as read: every key with the value used, defaults and derived values explicit, the
  // --set overrides applied, the [case] factors (a run writes it as scene.toml)
  SceneRecord record;
};

// Reads and checks a scene file, with command-line overrides "table.key=value" (dem2d run --set)
// applied first; throws InputError naming file, line, key and reason (or the override).
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace dem2d
