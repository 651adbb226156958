// Damage and declustering during a run (paper section II): the criteria (damage/damage_criteria.cpp) mark discs, the cluster's
// declustering rule (Table 1 or rigidity) decides what remains, bonds that no longer join two discs
// of one fragment are removed, and every break is recorded.
#include <algorithm>
#include <cmath>
#include <variant>
#include <limits>
#include <map>

#include "damage/damage_criterion.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

void Simulation::apply_damage() {
  if (clusters.clusters.empty()) return;
  // 1. which discs break (criteria only decide that)
  std::map<std::int32_t, std::vector<std::int32_t>> broken;  // cluster -> disc indices
  std::map<std::int32_t, const char*> why;                   // disc index -> the criterion that marked it
  auto bond_loads = [&](std::size_t i, double& t, double& sh) {
    t = 0;
    sh = 0;
    for (std::size_t k = 0; k < bonds.size(); ++k)
      if (static_cast<std::size_t>(bonds.i[k]) == i || static_cast<std::size_t>(bonds.j[k]) == i) {
        t = std::max(t, -bonds.fn[k]);
        sh = std::max(sh, std::fabs(bonds.ft[k]));
      }
  };
  // the criteria in table order (damage/damage_criteria.cpp); a disc is listed once, under the first
  // criterion that marks it
  const CriterionInput input{discs, bonds, clusters.clusters.size()};
  for (const DamageCriterion& criterion : damage_criteria()) {
    if (!(damage.*criterion.enabled)) continue;
    marked_.clear();
    criterion.mark(input, damage, marked_);
    for (const std::int32_t e : marked_) {
      auto& list = broken[discs.cluster[static_cast<std::size_t>(e)]];
      if (std::find(list.begin(), list.end(), e) != list.end()) continue;
      list.push_back(e);
      why[e] = criterion.name;
    }
  }
  if (broken.empty()) return;
  sync_discs();  // only now: the criteria need no positions, the bond bookkeeping below does
  // 2. decluster each cluster once, with all of its broken discs
  for (auto& entry : broken) {
    const std::int32_t c = entry.first;  // (a structured binding cannot be captured by a lambda in C++17)
    const std::vector<std::int32_t>& list = entry.second;
    ClusterState& cl = clusters.clusters[static_cast<std::size_t>(c)];
    std::vector<int> local;
    for (const std::int32_t i : list) {
      const auto it = std::find(cl.members.begin(), cl.members.end(), discs.id[static_cast<std::size_t>(i)]);
      local.push_back(static_cast<int>(it - cl.members.begin()));
    }
    std::sort(local.begin(), local.end());
    // rigidity mode never reads Table 1, which is then not loaded: give it an empty one
    static const clusters::DeclusteringTable no_table{};
    const clusters::DeclusterResult res = clusters::decluster(cl.shape, local, damage.mode, table1 ? *table1 : no_table);
    auto record = [&](int k, const char* criterion) {
      const std::size_t i = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(cl.members[static_cast<std::size_t>(k)])]);
      BreakEvent e;
      e.step = step_;
      e.time = time_;
      e.disc_id = discs.id[i];
      e.cluster = c;
      e.cluster_type = cl.shape.type_name;
      e.criterion = criterion ? criterion : why.at(static_cast<std::int32_t>(i));
      e.sliding_work = discs.sliding_work[i];
      e.threshold_work = discs.break_work[i];
      bond_loads(i, e.max_bond_tension, e.max_bond_shear);
      break_events.push_back(e);
    };
    for (const int k : local) record(k, nullptr);
    // discs left without a rigid sub-assembly by the breaks above
    for (const int k : res.free_discs)
      if (!std::binary_search(local.begin(), local.end(), k)) record(k, "declustering");
    // 3. the new membership: the first fragment keeps the index, others get new ones
    const ClusterState old = cl;
    for (const int k : res.free_discs) {
      const std::size_t i = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(old.members[static_cast<std::size_t>(k)])]);
      discs.cluster[i] = -1;
      discs.break_work[i] = std::numeric_limits<double>::infinity();
    }
    clusters.clusters[static_cast<std::size_t>(c)].alive = false;
    for (std::size_t f = 0; f < res.fragments.size(); ++f) {
      ClusterState frag;
      frag.shape = clusters::fragment_shape(old.shape, res.fragments[f]);
      for (const int k : res.fragments[f].discs) frag.members.push_back(old.members[static_cast<std::size_t>(k)]);
      std::int32_t index = c;
      if (f == 0) {
        clusters.clusters[static_cast<std::size_t>(c)] = frag;
      } else {
        index = static_cast<std::int32_t>(clusters.clusters.size());
        clusters.clusters.push_back(frag);
      }
      for (const std::int32_t id : frag.members) discs.cluster[static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(id)])] = index;
    }
  }
  // 4. bonds survive only inside one fragment; a broken bond's elastic energy leaves the ledger's
  // elastic term and is booked as bond breakage
  const double W = settings.periodic_width;
  bonds.remove_if([&](std::size_t k) {
    const std::int32_t a = discs.cluster[static_cast<std::size_t>(bonds.i[k])], b = discs.cluster[static_cast<std::size_t>(bonds.j[k])];
    const bool drop = a < 0 || a != b;
    if (drop) {
      const std::size_t i = static_cast<std::size_t>(bonds.i[k]), j = static_cast<std::size_t>(bonds.j[k]);
      double dx = discs.x[j] - discs.x[i];
      if (W > 0) dx -= W * std::round(dx / W);
      const double d = std::hypot(dx, discs.y[j] - discs.y[i]);
      const double delta = bonds.rest_length[k] - d;
      // what the pair keeps as an ordinary contact (a fresh contact: overlap only, no history)
      const double overlap = discs.radius[i] + discs.radius[j] - d;
      const double kept = overlap > 0 ? std::visit([&](const auto& l) { return l.normal_energy(overlap); }, settings.disc_law) : 0.0;
      ledger.bond_breakage += 0.5 * bonds.kn * delta * delta + 0.5 * bonds.kt * bonds.xi[k] * bonds.xi[k] - kept;
    }
    return drop;
  });
  for (std::size_t k = 0; k < bonds.size(); ++k) bonds.cluster[k] = discs.cluster[static_cast<std::size_t>(bonds.i[k])];
  topology_changed_ = true;
}

}  // namespace dem2d
