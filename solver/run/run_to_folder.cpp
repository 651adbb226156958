#include "run/run_to_folder.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "io/text_file.hpp"
#include "snapshot/vtk_collection.hpp"
#include "observe/layer_profile.hpp"
#include "observe/rest_criterion.hpp"
#include "run/breakage_events_csv.hpp"
#include "run/checkpoint_file.hpp"
#include "run/probes_csv.hpp"
#include "run/run_end.hpp"
#include "run/state_outputs.hpp"
#include "run/stop_signals.hpp"
#include "run/summary_json.hpp"
#include "run/timeseries_columns.hpp"
#include "run/timeseries_file.hpp"
#include "io/input_error.hpp"
#include "sim/blow_up_rule.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d {

namespace {

std::string read_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The requested state time t is written at the first step with time >= t - dt/2.
std::string state_suffix(double t) {
  char name[64];
  std::snprintf(name, sizeof name, "t%.6e", t);
  return name;
}

}  // namespace

int run_to_folder(const Scene& s, const RunOptions& opt) {
  std::vector<InputHash> inputs = hash_inputs(s.input_files);
  if (!s.record.overrides.empty()) inputs.push_back(hash_overrides(s.record.overrides));
  RunFolder folder(opt.out_dir, s.file, inputs, opt.mode);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  Simulation sim = build_simulation(s);
  const LayerReference layer_ref = layer_reference(sim);  // the start of the run, also when resuming
  const InitialSizes initial = initial_sizes(sim);
  RestMeasure rest_now;
  const Columns columns = timeseries_columns(sim, initial, s.rest.enabled ? &rest_now : nullptr, s.layers);
  auto observe_row = [&]() {
    sim.observe();
    if (s.rest.enabled) rest_now = measure_rest(sim);
    return row_line(columns);
  };
  TimeSeriesFile series;
  const std::string series_path = folder.path("timeseries.csv"), checkpoint_path = folder.path("checkpoint.bin");
  std::uint64_t next_state = 0;
  long first_step = 1;
  RunReport report;
  std::uint64_t head_bytes = 0;  // the preamble and the header
  const bool probing = s.probe_interval > 0;
  std::string probes;  // probes.csv, kept until the run ends (short verification runs)
  std::size_t probes_good = 0;  // its length at the last good time-series row
  if (opt.mode == FolderMode::resume && std::filesystem::exists(checkpoint_path)) {
    if (probing)
      throw InputError(s.file, 0, "probes", "probes.csv is kept in memory until a run ends, so a run with [probes] cannot be resumed: start it again with --overwrite");
    const Checkpoint c = decode_checkpoint(read_binary(checkpoint_path), checkpoint_path);
    const std::string changed = inputs_changed(c.inputs, inputs);
    if (!changed.empty()) throw InputError(checkpoint_path, 0, "", "was written with other inputs: " + changed + "; cannot resume (start again with --overwrite)");
    sim.restore(c.simulation);
    series.reopen(series_path, c.progress.series_bytes, c.progress.series_crc);
    folder.restore_written(c.progress.written);
    next_state = c.progress.next_state;
    first_step = static_cast<long>(c.progress.step) + 1;
    if (opt.progress) std::fprintf(stderr, "dem2d: resuming %s at step %ld\n", s.file.c_str(), first_step - 1);
  } else {
    if (opt.mode == FolderMode::resume && opt.progress) std::fprintf(stderr, "dem2d: no checkpoint in %s; starting from the beginning\n", opt.out_dir.c_str());
    const std::string head = timeseries_preamble(s) + header_line(columns);
    head_bytes = head.size();
    series.create(series_path, head + observe_row());
    if (probing) probes = probes_header() + probe_rows(sim, s.probe_discs);
    probes_good = probes.size();
    report.blow_up_reason = blow_up_reason(sim.ledger, sim.walls, s.settings.max_energy_growth);  // the initial state
  }
  folder.start();
  // the folder describes its run: the scene as read, every default and derived value explicit
  folder.write("scene.toml", s.record.to_toml({"The scene as dem2d read it from " + s.file + " (every key with the value used: \"# default\" marks",
                                               "a default it applied, \"# derived\" a value it derived, \"# --set\" a command-line override).",
                                               "Written by dem2d run into its output folder; `dem2d run` reads it back as the same scene."}));
  auto save_checkpoint = [&](long step) {
    series.flush();
    Checkpoint c;
    c.inputs = inputs;
    c.progress = {step, series.bytes(), series.crc(), next_state, folder.written()};
    c.simulation = sim.checkpoint();
    write_file_atomic(checkpoint_path, encode_checkpoint(c));
  };
  const bool initial_blow_up = !report.blow_up_reason.empty();
  auto last_good = std::make_unique<Simulation>(sim);
  std::uint64_t last_good_bytes = initial_blow_up ? head_bytes : series.bytes();
  std::vector<double> state_times = s.state_times;
  std::sort(state_times.begin(), state_times.end());
  double last_print = 0;
  if (s.vtk_interval > 0) std::filesystem::create_directories(folder.path("vtk"));
  const VtkEncoding vtk_encoding = s.vtk_ascii ? VtkEncoding::ascii : VtkEncoding::binary;
  long last_frame = -1;  // the step of the last VTK frame written
  RunEnd end;
  const StopSignals signals;
  for (long k = first_step; k <= s.steps && !initial_blow_up; ++k) {
    sim.step();
    if (sim.blow_up().detected) {
      report.blow_up_reason = sim.blow_up().what;
      break;
    }
    if (probing && k % s.probe_interval == 0) {
      sim.observe();
      probes += probe_rows(sim, s.probe_discs);
    }
    const bool row_due = k % s.output_interval == 0 || k == s.steps;
    if (row_due) {
      series.append(observe_row());
      report.blow_up_reason = blow_up_reason(sim.ledger, sim.walls, s.settings.max_energy_growth);
      if (!report.blow_up_reason.empty()) break;
      *last_good = sim;
      last_good_bytes = series.bytes();
      probes_good = probes.size();
      if (s.rest.enabled && sim.time() >= s.rest.min_time - 0.5 * s.settings.dt && rest_now.at_rest(s.rest)) {
        report.at_rest = true;
        break;
      }
    }
    while (next_state < state_times.size() && sim.time() >= state_times[next_state] - 0.5 * s.settings.dt) {
      sim.observe();
      write_state(folder, WriteMode::now, s, layer_ref, sim, state_suffix(state_times[next_state]));
      ++next_state;
    }
    if (s.vtk_interval > 0 && k % s.vtk_interval == 0) {  // discs, force chains and walls (snapshot/vtk_collection.hpp)
      sim.observe();
      for (const auto& [name, text] : vtk_frame(sim, k, s.settings.dt, vtk_encoding)) folder.write(name, text);
      last_frame = k;
    }
    const bool stop_now = signals.pending() != 0 && (row_due || k % kSignalCheckSteps == 0);
    if (k < s.steps && ((row_due && k % s.checkpoint_interval == 0) || stop_now)) {
      save_checkpoint(k);
      if (stop_now) {
        end = {RunEnd::stopped, signals.pending()};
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
  if (end.kind == RunEnd::stopped) {
    folder.set_status(end.status());
    std::fprintf(stderr, "dem2d: stopped by signal %d at step %lld; checkpoint in %s (continue with --resume)\n", end.signal,
                 static_cast<long long>(sim.step_count()), checkpoint_path.c_str());
    return end.exit_code();
  }
  const bool blew_up = !report.blow_up_reason.empty();
  const bool rest_missed = s.rest.enabled && !report.at_rest && !blew_up;
  end.kind = blew_up ? RunEnd::blow_up : rest_missed ? RunEnd::not_at_rest : RunEnd::completed;
  report.end = end;
  report.blow_up_step = static_cast<long long>(sim.blow_up().detected ? sim.blow_up().step : sim.step_count());
  if (initial_blow_up) last_good.reset();  // nothing passed the rule: no state is written as data
  series.close_at(blew_up ? last_good_bytes : series.bytes());
  if (blew_up && last_good) write_state(folder, WriteMode::staged, s, layer_ref, *last_good, "last_good");
  if (!blew_up) {
    sim.observe();
    write_state(folder, WriteMode::staged, s, layer_ref, sim, "final");
    if (s.vtk_interval > 0 && sim.step_count() != last_frame)  // the final state is the last frame
      for (const auto& [name, text] : vtk_frame(sim, static_cast<long>(sim.step_count()), s.settings.dt, vtk_encoding)) folder.stage(name, text);
  }
  folder.note_written("timeseries.csv");
  if (probing && !initial_blow_up) folder.stage("probes.csv", blew_up ? probes.substr(0, probes_good) : probes);
  if (s.vtk_interval > 0) folder.stage("run.pvd", vtk_collection(folder.written(), s.settings.dt));  // ParaView's time series
  const Simulation* fin = blew_up ? last_good.get() : &sim;
  if (sim.damage.enabled() && fin) folder.stage("breakage_events.csv", break_events_csv(*fin));
  for (std::size_t k = next_state; k < state_times.size(); ++k) report.states_not_reached.push_back(state_times[k]);
  report.last = fin;
  report.rest = rest_now;
  report.cpu_s = cpu_seconds() - cpu0;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.files = folder.written();
  folder.commit(end.status(), summary_json(s, report));
  for (const double t : report.states_not_reached)
    std::fprintf(stderr, "dem2d: %s: the requested state time %g s is after the end of the run (%g s): no state_%s.csv\n", s.file.c_str(), t,
                 fin ? fin->time() : 0.0, state_suffix(t).c_str());
  if (blew_up) {
    std::fprintf(stderr, "dem2d: blow-up at step %lld (t = %.6g s): %s\n", report.blow_up_step, sim.time(), report.blow_up_reason.c_str());
    if (fin) std::fprintf(stderr, "dem2d: the last good state (step %lld) is in %s\n", static_cast<long long>(fin->step_count()),
                          folder.path("state_last_good.csv").c_str());
    else std::fprintf(stderr, "dem2d: the initial state already fails the check: no state written\n");
  } else if (rest_missed) {
    std::fprintf(stderr, "dem2d: %s: not at rest after %g s (%s); the final state is written, but the [stop] criterion was not met\n",
                 s.file.c_str(), sim.time(), rest_now.describe().c_str());
  }
  if (end.kind == RunEnd::completed && opt.progress)
    std::fprintf(stderr, "dem2d: %lld steps done (%s%ld requested); outputs in %s\n", static_cast<long long>(sim.step_count()),
                 report.at_rest ? "stopped at rest; " : "", s.steps, opt.out_dir.c_str());
  return end.exit_code();
}

}  // namespace dem2d
