#include "run/timeseries_columns.hpp"

#include "clusters/breakage_factor.hpp"
#include "observe/breakage.hpp"
#include "observe/micromechanics.hpp"

namespace dem2d {

namespace {

// sim/energy_ledger.hpp; without the energy audit ([output] energy_audit = false) the
// dissipation totals and the residual are not measured, and their columns are left out
ColumnGroup energy_columns(const Simulation& sim) {
  const bool audit = sim.settings.energy_audit;
  ColumnGroup g;
  g.names = audit ? std::vector<std::string>{"step", "time_s", "kinetic_J", "kinetic_whole_step_J", "elastic_J", "friction_dissipated_J", "viscous_dissipated_J",
                                             "external_work_J", "energy_residual_rel", "contacts", "sliding_work_J", "disc_sliding_work_sum_J"}
                  : std::vector<std::string>{"step", "time_s", "kinetic_J", "kinetic_whole_step_J", "elastic_J", "external_work_J", "contacts", "sliding_work_J",
                                             "disc_sliding_work_sum_J"};
  g.values = [&sim, audit](std::vector<std::string>& v) {
    const EnergyLedger& e = sim.ledger;
    double sw = 0;
    for (double w : sim.discs.sliding_work) sw += w;
    v.push_back(count(sim.step_count()));
    v.push_back(g12(sim.time()));
    v.push_back(g12(e.kinetic));
    v.push_back(g12(sim.kinetic_energy_whole_step()));
    v.push_back(g12(e.elastic));
    if (audit) {
      v.push_back(g12(e.friction));
      v.push_back(g12(e.viscous));
    }
    v.push_back(g12(e.external));
    if (audit) v.push_back(e6(e.relative_residual()));
    v.push_back(count(static_cast<long long>(sim.contact_count())));
    v.push_back(g12(e.sliding_work));
    v.push_back(g12(sw));
  };
  return g;
}

// docs/design.md section 2.7: the sliding work (Eq. 2, once per contact) over the domain width x thickness
ColumnGroup sliding_work_per_area_column(const Simulation& sim) {
  return {{"sliding_work_per_area_J_m2"}, [&sim](std::vector<std::string>& v) {
            v.push_back(g12(sim.ledger.sliding_work / (sim.settings.periodic_width * sim.settings.thickness)));
          }};
}

// observe/breakage.hpp: the breakage factors B = D50i / D50f (Eq. 4-5)
ColumnGroup breakage_columns(const Simulation& sim, const InitialSizes& initial) {
  return {{"clusters", "free_discs", "breakage_factor_paper_d50", "breakage_factor_mass_median", "breaks"},
          [&sim, &initial](std::vector<std::string>& v) {
            const auto grains = current_grains(sim);
            v.push_back(count(static_cast<long long>(sim.clusters.alive_count())));
            v.push_back(count(static_cast<long long>(free_disc_count(sim))));
            v.push_back(g12(clusters::breakage_factor(initial.paper_d50, clusters::paper_d50(grains))));
            v.push_back(g12(clusters::breakage_factor(initial.median, clusters::mass_median_size(grains))));
            v.push_back(count(static_cast<long long>(sim.break_events.size())));
          }};
}

// boundaries/wall.hpp: each wall's force on the discs and its displacement
ColumnGroup wall_columns(const Simulation& sim) {
  ColumnGroup g;
  for (const Wall& w : sim.walls)
    for (const char* q : {"_fx_N", "_fy_N", "_dx_m", "_dy_m"}) g.names.push_back(w.name + q);
  g.values = [&sim](std::vector<std::string>& v) {
    for (const Wall& w : sim.walls)
      for (const double x : {w.fx, w.fy, w.dx_total, w.dy_total}) v.push_back(g12(x));
  };
  return g;
}

// observe/rest_criterion.hpp
ColumnGroup rest_columns(const RestMeasure& rest) {
  return {{"unbalanced_force_ratio", "kinetic_energy_ratio", "servo_force_error"}, [&rest](std::vector<std::string>& v) {
            for (const double x : {rest.unbalanced_force_ratio, rest.kinetic_energy_ratio, rest.servo_force_error}) v.push_back(e6(x));
          }};
}

// observe/micromechanics.hpp: the Love-Weber stress, the contact network and fabric, the solid
// fraction; per layer band (layer<k>_<name>) the subset marked for the series. Measured once per row.
ColumnGroup micromechanics_columns(const Simulation& sim, int layers) {
  ColumnGroup g;
  for (const MicroColumn& c : micro_columns())
    if (c.sample) g.names.push_back(c.name);
  for (int b = 0; b < layers; ++b)
    for (const MicroColumn& c : micro_columns())
      if (c.layer_series) g.names.push_back("layer" + std::to_string(b) + "_" + c.name);
  g.values = [&sim, layers](std::vector<std::string>& v) {
    const Micromechanics m = micromechanics(granular_sample(sim), layers);
    const auto put = [&v](const MicroColumn& c, const MicroRow& r) {
      v.push_back(c.count ? count(static_cast<long long>(c.value(r))) : g12(c.value(r)));
    };
    for (const MicroColumn& c : micro_columns())
      if (c.sample) put(c, m.sample);
    for (int b = 0; b < layers; ++b)  // a sample of one height has no bands: zeros
      for (const MicroColumn& c : micro_columns())
        if (c.layer_series) put(c, static_cast<std::size_t>(b) < m.bands.size() ? m.bands[static_cast<std::size_t>(b)] : MicroRow{});
  };
  return g;
}

}  // namespace

InitialSizes initial_sizes(const Simulation& sim) {
  InitialSizes initial;
  if (!sim.clusters.clusters.empty()) {
    const auto grains = current_grains(sim);
    initial.paper_d50 = clusters::paper_d50(grains);
    initial.median = clusters::mass_median_size(grains);
  }
  return initial;
}

std::string timeseries_preamble(const Scene& s) {
  return "# dem2d time series: " + comment_text(s.file) + "\n# units: time s, energies J, forces N, displacements m" +
         "; kinetic_J = sum m v(n-1/2).v(n+1/2)/2 + I omega(n-1/2) omega(n+1/2)/2 (leapfrog, the audit's)" +
         ", kinetic_whole_step_J = sum m v(n)^2/2 + I omega(n)^2/2 (the state files' velocities)" +
         (s.settings.energy_audit ? "; energy_residual_rel = (kinetic + elastic + dissipated - initial - external) / (|initial| + |external|)\n"
                         : "; no energy audit ([output] energy_audit = false)\n");
}

Columns timeseries_columns(const Simulation& sim, const InitialSizes& initial, const RestMeasure* rest, int layers) {
  Columns c;
  c.push_back(energy_columns(sim));
  if (sim.settings.periodic_width > 0) c.push_back(sliding_work_per_area_column(sim));
  if (!sim.clusters.clusters.empty()) c.push_back(breakage_columns(sim, initial));
  if (!sim.walls.empty()) c.push_back(wall_columns(sim));
  if (rest) c.push_back(rest_columns(*rest));
  c.push_back(micromechanics_columns(sim, layers));
  return c;
}

}  // namespace dem2d
