#include "sim/build_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "damage/damage_criterion.hpp"
#include "scene/glue.hpp"

namespace dem2d {

Simulation build_simulation(const Scene& s) {
  Simulation sim;
  sim.settings = s.settings;
  for (const DiscSpec& d : s.discs) {
    const std::size_t i = sim.discs.add(d.x, d.y, d.radius, s.density, s.settings.thickness);
    sim.discs.theta[i] = d.theta;
    sim.discs.vx[i] = d.vx;
    sim.discs.vy[i] = d.vy;
    sim.discs.omega[i] = d.omega;
    sim.discs.cluster[i] = d.cluster;
    sim.discs.sliding_work[i] = d.sliding_work;
    sim.discs.x_image[i] = d.x_image;
  }
  // Each connected group of [[bond]]s without a cluster index gets one (the bonds' owner; the cluster
  // column of the state files). Only the bonded pairs skip the contact law (contact/bonded_pairs.hpp):
  // two discs of one group that no bond joins touch through an ordinary contact.
  if (!s.bonds.empty()) {
    std::vector<int> root(s.discs.size());
    for (std::size_t i = 0; i < root.size(); ++i) root[i] = static_cast<int>(i);
    auto find = [&](int a) { while (root[static_cast<std::size_t>(a)] != a) a = root[static_cast<std::size_t>(a)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(a)])]; return a; };
    for (const auto& b : s.bonds) root[static_cast<std::size_t>(find(b[0]))] = find(b[1]);
    int next = 0;
    for (const DiscSpec& d : s.discs) next = std::max(next, d.cluster + 1);
    std::vector<int> label(s.discs.size(), -1);
    for (const auto& b : s.bonds)
      for (int e : b) {
        const std::size_t i = static_cast<std::size_t>(e);
        if (sim.discs.cluster[i] >= 0) continue;
        const std::size_t r = static_cast<std::size_t>(find(e));
        if (label[r] < 0) label[r] = next++;
        sim.discs.cluster[i] = label[r];
      }
    sim.bonds.kn = s.bond_law.kn;
    sim.bonds.kt = s.bond_law.kt;
    sim.bonds.zeta_n = s.bond_law.zeta_n;
    sim.bonds.zeta_t = s.bond_law.zeta_t;
    for (std::size_t k = 0; k < s.bonds.size(); ++k) {
      const auto& b = s.bonds[k];
      const DiscSpec &a = s.discs[static_cast<std::size_t>(b[0])], &c = s.discs[static_cast<std::size_t>(b[1])];
      double dx = c.x - a.x;
      if (s.settings.periodic_width > 0) dx -= s.settings.periodic_width * std::round(dx / s.settings.periodic_width);
      // a bond from a clusters file keeps its rest length and tangential spring; a new one is made
      // at zero force (docs/design.md section 2.3)
      const bool stored = k < s.bond_rest_length.size();
      sim.bonds.add(b[0], b[1], stored ? s.bond_rest_length[k] : std::hypot(dx, c.y - a.y), sim.discs.cluster[static_cast<std::size_t>(b[0])]);
      if (stored) sim.bonds.xi.back() = s.bond_xi[k];
    }
  }
  // Clusters: their shapes and members; discs of a cluster can break when damage is on.
  for (const Scene::Cluster& c : s.clusters) {
    ClusterState cl;
    cl.shape = c.shape;
    cl.alive = c.alive;
    for (const int d : c.discs) cl.members.push_back(d);
    sim.clusters.clusters.push_back(cl);
  }
  sim.damage = s.damage;
  if (s.damage.sliding_work)
    for (const Scene::Cluster& c : s.clusters)
      for (const int d : c.discs) {
        if (!c.alive) continue;  // a dead cluster of a clusters file: its discs broke off or are in fragments
        const double r = s.discs[static_cast<std::size_t>(d)].radius;
        sim.discs.break_work[static_cast<std::size_t>(d)] = sliding_work_threshold(s.damage, r, s.settings.thickness);  // Eq. 1
      }
  if (s.damage.enabled() && s.damage.mode == clusters::DeclusterMode::table)
    sim.table1 = std::make_shared<const clusters::DeclusteringTable>(clusters::load_table1(clusters::default_table1_path()));
  sim.walls = s.walls;
  // Discs touching a wall with glue = "touching" move with it from the start.
  for (Wall& w : sim.walls) {
    if (!w.glue_touching) continue;
    for (const int i : discs_touching_wall(w, s)) {
      const DiscSpec& d = s.discs[static_cast<std::size_t>(i)];
      w.glued_ids.push_back(static_cast<std::int32_t>(i));
      w.glued_dx.push_back(d.x + d.x_image * s.settings.periodic_width - w.ox);
      w.glued_dy.push_back(d.y - w.oy);
      w.glued_theta.push_back(d.theta);
    }
  }
  sim.initialise();
  if (s.has_contacts) sim.continue_from(s.contacts);
  sim.ledger.sliding_work = s.initial_sliding_work;  // [discs_file] sliding_work
  return sim;
}

}  // namespace dem2d
