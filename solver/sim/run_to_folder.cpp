#include "sim/run_to_folder.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "io/binary_stream.hpp"
#include "io/clusters_file.hpp"
#include "io/disc_state_csv.hpp"
#include "io/json.hpp"
#include "io/text_file.hpp"
#include "io/vtk_collection.hpp"
#include "observe/breakage.hpp"
#include "observe/layer_profile.hpp"
#include "observe/rest_criterion.hpp"
#include "sim/build_simulation.hpp"
#include "sim/contact_state.hpp"

namespace dem2d {

namespace fs = std::filesystem;

void prepare_output_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + dir + ": " + ec.message());
  const std::string probe = (fs::path(dir) / ".dem2d_write_probe").string();
  try {
    write_file_atomic(probe, "probe\n");
  } catch (const std::exception& e) {
    throw std::runtime_error("the output folder " + dir + " is not writable: " + e.what());
  }
  fs::remove(probe, ec);
}

namespace {

std::string timeseries_header(const Simulation& sim, bool rest) {
  // without the energy audit ([output] energy_audit = false) the dissipation totals and the residual
  // are not measured, and their columns are left out
  std::string h = sim.settings.energy_audit ? "step,time_s,kinetic_J,kinetic_whole_step_J,elastic_J,friction_dissipated_J,viscous_dissipated_J,"
                                              "external_work_J,energy_residual_rel,contacts,sliding_work_J,disc_sliding_work_sum_J"
                                            : "step,time_s,kinetic_J,kinetic_whole_step_J,elastic_J,external_work_J,contacts,sliding_work_J,disc_sliding_work_sum_J";
  if (sim.settings.periodic_width > 0) h += ",sliding_work_per_area_J_m2";
  if (!sim.clusters.clusters.empty())
    h += ",clusters,free_discs,breakage_factor_paper_d50,breakage_factor_mass_median,breaks";
  for (const Wall& w : sim.walls)
    h += "," + w.name + "_fx_N," + w.name + "_fy_N," + w.name + "_dx_m," + w.name + "_dy_m";
  if (rest) h += ",unbalanced_force_ratio,kinetic_energy_ratio,servo_force_error";
  return h + "\n";
}

struct InitialSizes {
  double paper_d50 = 0, median = 0;
};

std::string timeseries_row(Simulation& sim, const InitialSizes& initial, const RestMeasure* rest) {
  sim.observe();
  const EnergyLedger& e = sim.ledger;
  double sw = 0;
  for (double w : sim.discs.sliding_work) sw += w;
  char b[512];
  if (sim.settings.energy_audit)
    std::snprintf(b, sizeof b, "%lld,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.6e,%zu,%.12g,%.12g", static_cast<long long>(sim.step_count()),
                  sim.time(), e.kinetic, sim.kinetic_energy_whole_step(), e.elastic, e.friction, e.viscous, e.external, e.relative_residual(),
                  sim.contact_count(), e.sliding_work, sw);
  else
    std::snprintf(b, sizeof b, "%lld,%.12g,%.12g,%.12g,%.12g,%.12g,%zu,%.12g,%.12g", static_cast<long long>(sim.step_count()), sim.time(),
                  e.kinetic, sim.kinetic_energy_whole_step(), e.elastic, e.external, sim.contact_count(), e.sliding_work, sw);
  std::string row = b;
  if (sim.settings.periodic_width > 0) {
    // docs/design.md section 2.7: the sliding work (Eq. 2, once per contact) over the domain width x thickness
    std::snprintf(b, sizeof b, ",%.12g", e.sliding_work / (sim.settings.periodic_width * sim.settings.thickness));
    row += b;
  }
  if (!sim.clusters.clusters.empty()) {
    const auto grains = current_grains(sim);
    std::snprintf(b, sizeof b, ",%zu,%zu,%.12g,%.12g,%zu", sim.clusters.alive_count(), free_disc_count(sim),
                  clusters::breakage_factor(initial.paper_d50, clusters::paper_d50(grains)),
                  clusters::breakage_factor(initial.median, clusters::mass_median_size(grains)), sim.break_events.size());
    row += b;
  }
  for (const Wall& w : sim.walls) {
    std::snprintf(b, sizeof b, ",%.12g,%.12g,%.12g,%.12g", w.fx, w.fy, w.dx_total, w.dy_total);
    row += b;
  }
  if (rest) {
    std::snprintf(b, sizeof b, ",%.6e,%.6e,%.6e", rest->unbalanced_force_ratio, rest->kinetic_energy_ratio, rest->servo_force_error);
    row += b;
  }
  return row + "\n";
}

std::map<std::string, std::string> state_meta(const Simulation& sim, const Scene& s) {
  std::map<std::string, std::string> m;
  m["scene"] = s.file;
  m["step"] = std::to_string(sim.step_count());
  m["time_s"] = Json::number(sim.time());
  m["periodic_width_m"] = Json::number(s.periodic_width);
  for (const Wall& w : sim.walls) {
    m["wall " + w.name + " x_m"] = Json::number(w.ox);
    m["wall " + w.name + " y_m"] = Json::number(w.oy);
  }
  return m;
}

std::string break_events_csv(const Simulation& sim) {
  std::string out = "# dem2d breakage events: one row per disc leaving a cluster; criterion sliding_work (Eq. 1), overstress, or "
                    "declustering (left without a rigid sub-assembly)\n"
                    "step,time_s,disc_id,cluster,cluster_type,criterion,sliding_work_J,threshold_J,max_bond_tension_N,max_bond_shear_N\n";
  char b[512];
  for (const BreakEvent& e : sim.break_events) {
    std::snprintf(b, sizeof b, "%lld,%.12g,%d,%d,%s,%s,%.12g,%.12g,%.12g,%.12g\n", e.step, e.time, e.disc_id, e.cluster, e.cluster_type.c_str(),
                  e.criterion.c_str(), e.sliding_work, e.threshold_work, e.max_bond_tension, e.max_bond_shear);
    out += b;
  }
  return out;
}

// FNV-1a, to recognise the scene a checkpoint belongs to.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string read_text_file_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// SIGINT / SIGTERM: finish the step, write a checkpoint at the next output row, exit.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }
void install_stop_handlers() {
  stop_signal = 0;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}
void restore_default_handlers() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int run_to_folder(const Scene& s, const RunOptions& opt) {
  prepare_output_folder(opt.out_dir);
  const fs::path dir(opt.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  Simulation sim = build_simulation(s);
  const LayerReference layer_ref = layer_reference(sim);  // the start of the run, also when resuming
  InitialSizes initial;
  if (!sim.clusters.clusters.empty()) {
    const auto grains = current_grains(sim);
    initial.paper_d50 = clusters::paper_d50(grains);
    initial.median = clusters::mass_median_size(grains);
  }
  std::string series = "# dem2d time series: " + s.file + "\n# units: time s, energies J, forces N, displacements m" +
                       "; kinetic_J = sum m v(n-1/2).v(n+1/2)/2 + I omega(n-1/2) omega(n+1/2)/2 (leapfrog, the audit's)" +
                       ", kinetic_whole_step_J = sum m v(n)^2/2 + I omega(n)^2/2 (the state files' velocities)" +
                       (s.energy_audit ? "; energy_residual_rel = (kinetic + elastic + dissipated - initial - external) / (|initial| + |external|)\n"
                                       : "; no energy audit ([output] energy_audit = false)\n") +
                       timeseries_header(sim, s.rest.enabled);
  RestMeasure rest_now;
  auto add_row = [&]() {
    if (s.rest.enabled) rest_now = measure_rest(sim);
    series += timeseries_row(sim, initial, s.rest.enabled ? &rest_now : nullptr);
  };
  add_row();
  std::vector<std::string> written;
  std::uint64_t next_state = 0;
  long first_step = 1;
  const std::string checkpoint_path = (dir / "checkpoint.bin").string();
  const std::uint64_t scene_hash = fnv1a(read_text_file(s.file, 4u << 20));
  if (opt.resume && fs::exists(checkpoint_path)) {
    // the run loop's own state, then the simulation's
    const std::string bytes = read_text_file_binary(checkpoint_path);
    BinaryReader r(bytes);
    std::uint64_t hash = 0;
    std::string sim_bytes;
    long step = 0;
    r.get(hash);
    if (hash != scene_hash) throw std::runtime_error(checkpoint_path + " was written for another version of " + s.file + ": cannot resume");
    r.get(step);
    r.get(series);
    r.get(next_state);
    std::uint64_t nw = 0;
    r.get(nw);
    written.resize(nw);
    for (auto& w : written) r.get(w);
    r.get(sim_bytes);
    sim.restore(sim_bytes);
    first_step = step + 1;
    if (opt.progress) std::fprintf(stderr, "dem2d: resuming %s at step %ld\n", s.file.c_str(), step);
  } else if (opt.resume && opt.progress) {
    std::fprintf(stderr, "dem2d: no checkpoint in %s; starting from the beginning\n", opt.out_dir.c_str());
  }
  auto save_checkpoint = [&](long step) {
    BinaryWriter w;
    w.put(scene_hash);
    w.put(step);
    w.put(series);
    w.put(next_state);
    w.put(static_cast<std::uint64_t>(written.size()));
    for (const auto& f : written) w.put(f);
    w.put(sim.checkpoint());
    write_file_atomic(checkpoint_path, w.bytes());
  };
  auto last_good = std::make_unique<Simulation>(sim);
  std::size_t last_good_len = series.size();
  std::vector<double> state_times = s.state_times;
  std::sort(state_times.begin(), state_times.end());
  double last_print = 0;
  auto write = [&](const std::string& name, const std::string& content) {
    write_file_atomic((dir / name).string(), content);
    if (std::find(written.begin(), written.end(), name) == written.end()) written.push_back(name);
  };
  if (s.vtk_interval > 0) fs::create_directories(dir / "vtk");
  bool blew_up = false, at_rest = false;
  int interrupted = 0;
  // a disc state with its companions: the clusters (to read back with the state) and layer profiles
  auto write_state = [&](const Simulation& at, const std::string& suffix) {
    write("state_" + suffix + ".csv", disc_state_csv(at, state_meta(at, s)));
    if (s.contacts_output) write("contacts_" + suffix + ".csv", contacts_csv(at));
    if (!at.clusters.clusters.empty()) write("clusters_" + suffix + ".toml", clusters_toml(at));
    if (s.layers > 0) write("layers_" + suffix + ".csv", layer_profile_csv(layer_profile(at, layer_ref, s.layers), at.time()));
  };
  install_stop_handlers();
  for (long k = first_step; k <= s.steps; ++k) {
    sim.step();
    if (sim.blow_up().detected) { blew_up = true; break; }
    const bool row_due = k % s.output_interval == 0 || k == s.steps;
    if (row_due) {
      add_row();
      if (sim.ledger.relative_growth() > s.max_energy_growth) {
        blew_up = true;
        break;
      }
      *last_good = sim;
      last_good_len = series.size();
      if (s.rest.enabled && sim.time() >= s.rest.min_time - 0.5 * s.dt && rest_now.at_rest(s.rest)) {
        at_rest = true;
        break;
      }
    }
    while (next_state < state_times.size() && sim.time() >= state_times[next_state] - 0.5 * s.dt) {
      char name[64];
      std::snprintf(name, sizeof name, "t%.6e", state_times[next_state]);
      sim.observe();
      write_state(sim, name);
      ++next_state;
    }
    if (s.vtk_interval > 0 && k % s.vtk_interval == 0) {
      sim.observe();
      for (const auto& [name, text] : vtk_frame(sim, k, s.dt)) write(name, text);
    }
    if (row_due && (k % s.checkpoint_interval == 0 || stop_signal != 0) && k < s.steps) {
      save_checkpoint(k);
      if (stop_signal != 0) {
        interrupted = stop_signal;
        break;
      }
    }
    if (opt.progress && (k & 1023) == 0) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (el > 3.0 && el - last_print > 5.0) {
        last_print = el;
        const double frac = static_cast<double>(k) / static_cast<double>(s.steps);
        std::fprintf(stderr, "dem2d: step %ld/%ld (%.1f%%), t = %.4g s, elapsed %.0f s, ETA %.0f s\n", k, s.steps, 100 * frac,
                     sim.time(), el, el * (1 - frac) / frac);
      }
    }
  }
  restore_default_handlers();
  if (interrupted) {
    std::fprintf(stderr, "dem2d: stopped by signal %d at step %lld; checkpoint in %s (continue with --resume)\n", interrupted,
                 static_cast<long long>(sim.step_count()), checkpoint_path.c_str());
    return 128 + interrupted;
  }
  const double cpu = cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string reason;
  if (blew_up) {
    reason = sim.blow_up().detected ? sim.blow_up().what
                                    : "energy grew: kinetic + elastic is " + Json::number(sim.ledger.relative_growth()) + " times the energy put in";
    series.resize(last_good_len);
    write_state(*last_good, "last_good");
  } else {
    sim.observe();
    write_state(sim, "final");
  }
  if (s.vtk_interval > 0) write("run.pvd", vtk_collection(written, s.dt));
  write("timeseries.csv", series);
  const Simulation& fin = blew_up ? *last_good : sim;
  if (sim.damage.enabled()) write("breakage_events.csv", break_events_csv(fin));
  Json j;
  j.begin_object();
  const bool rest_missed = s.rest.enabled && !at_rest && !blew_up;
  j.field("scene", s.file).field("name", s.name).field("status", blew_up ? "blow-up" : rest_missed ? "not at rest" : "completed");
  if (blew_up) {
    j.field("blow_up_step", static_cast<long long>(sim.blow_up().detected ? sim.blow_up().step : sim.step_count()));
    j.field("blow_up_reason", reason).field("last_good_step", static_cast<long long>(fin.step_count()));
  }
  j.field("discs", fin.discs.size()).field("steps_requested", s.steps).field("steps_done", static_cast<long long>(fin.step_count()));
  j.field("dt_s", s.dt).field("dt_crit_s", s.dt_crit).field("dt_over_dt_crit", s.dt / s.dt_crit).field("time_s", fin.time());
  j.field("neighbour_rebuilds", static_cast<long long>(fin.rebuilds()));
  if (s.rest.enabled) {
    j.begin_object("stop_at_rest").field("reached", at_rest);
    j.field("unbalanced_force_ratio", rest_now.unbalanced_force_ratio).field("max_unbalanced_force_ratio", s.rest.max_unbalanced_force_ratio);
    j.field("kinetic_energy_ratio", rest_now.kinetic_energy_ratio).field("max_kinetic_energy_ratio", s.rest.max_kinetic_energy_ratio);
    j.field("servo_force_error", rest_now.servo_force_error).field("max_servo_force_error", s.rest.max_servo_force_error);
    j.end_object();
  }
  j.begin_object("energy_J");
  j.field("audit", fin.settings.energy_audit);
  j.field("initial", fin.ledger.initial).field("kinetic", fin.ledger.kinetic).field("elastic", fin.ledger.elastic);
  if (fin.settings.energy_audit) j.field("friction_dissipated", fin.ledger.friction).field("viscous_dissipated", fin.ledger.viscous);
  j.field("sliding_work", fin.ledger.sliding_work);
  j.field("external_work", fin.ledger.external);
  if (fin.settings.energy_audit) j.field("residual_relative", fin.ledger.relative_residual());
  j.end_object();
  j.begin_array("walls");
  for (const Wall& w : fin.walls) {
    j.begin_object().field("name", w.name).field("fx_N", w.fx).field("fy_N", w.fy);
    j.field("dx_m", w.dx_total).field("dy_m", w.dy_total).end_object();
  }
  j.end_array();
  j.field("cpu_s", cpu).field("wall_s", wall);
  j.field("particle_steps_per_s", cpu > 0 ? static_cast<double>(fin.discs.size()) * static_cast<double>(fin.step_count()) / cpu : 0.0);
  j.begin_array("files");
  for (const auto& f : written) j.begin_object().field("path", f).end_object();
  j.end_array();
  j.end_object();
  write_file_atomic((dir / "summary.json").string(), j.str());
  if (blew_up) {
    std::fprintf(stderr, "dem2d: blow-up at step %lld (t = %.6g s): %s\n", static_cast<long long>(sim.blow_up().detected ? sim.blow_up().step : sim.step_count()),
                 sim.time(), reason.c_str());
    std::fprintf(stderr, "dem2d: the last good state (step %lld) is in %s\n", static_cast<long long>(fin.step_count()),
                 (dir / "state_last_good.csv").c_str());
    return 3;
  }
  if (rest_missed) {
    std::fprintf(stderr, "dem2d: %s: not at rest after %g s (%s); the final state is written, but the [stop] criterion was not met\n",
                 s.file.c_str(), sim.time(), rest_now.describe().c_str());
    return 4;
  }
  return 0;
}

}  // namespace dem2d
