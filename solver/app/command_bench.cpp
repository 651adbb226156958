#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/commands.hpp"
#include "bench/bench_scene.hpp"
#include "bench/cluster_bench_scene.hpp"
#include "io/disc_state_csv.hpp"
#include "snapshot/disc_rows.hpp"
#include "io/json.hpp"
#include "io/text_file.hpp"

namespace dem2d {

namespace {
// A whole number in [lo, hi] written in decimal digits; anything else is a usage error (exit code 2).
long parse_count(const std::string& option, const std::string& text, long lo, long hi) {
  const bool digits = !text.empty() && text.size() <= 13 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const long v = digits ? std::stol(text) : -1;
  if (!digits || v < lo || v > hi)
    throw UsageError("bench: " + option + " needs whole numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" + text + "'");
  return v;
}

// One timed scene: its prepared state and every round's timing of the same steps from it, the
// kernel alone (no energy audit, as LAMMPS's gran/hooke/history runs) and with the audit's
// dissipation bookkeeping (every scene's default).
struct BenchEntry {
  std::string scene;  // "discs" or "clusters-C5A"
  Simulation state;
  double width = 0;
  std::size_t bonds = 0, clusters = 0;  // at the start of the timing
  std::vector<bench::BenchTiming> kernel_rounds, audited_rounds;
  bench::BenchTiming kernel, audited;  // the best (least CPU) of the rounds
};

BenchEntry prepared(const std::string& scene, Simulation sim) {
  BenchEntry e;
  e.scene = scene;
  e.width = sim.settings.periodic_width;
  e.bonds = sim.bonds.size();
  e.clusters = sim.clusters.alive_count();
  e.state = std::move(sim);
  return e;
}

bench::BenchTiming time_once(const Simulation& state, bool energy_audit, long steps) {
  Simulation sim = state;
  sim.settings.energy_audit = energy_audit;
  return bench::time_steps(sim, steps);
}

bench::BenchTiming least_cpu(const std::vector<bench::BenchTiming>& rounds) {
  return *std::min_element(rounds.begin(), rounds.end(), [](const auto& a, const auto& b) { return a.cpu_s < b.cpu_s; });
}

void print_entry(const BenchEntry& e) {
  const bench::BenchTiming& t = e.kernel;
  const std::string& scene = e.scene;
  std::printf("%-12s N = %6d  width = %5.2f mm  steps = %ld  cpu = %.3f s  particle-steps/s = %.2f M (with energy audit %.2f M)  "
              "contacts/disc = %.2f  listed pairs/disc = %.2f  rebuilds = %ld\n",
              scene.c_str(), t.discs, e.width * 1e3, t.steps, t.cpu_s, t.particle_steps_per_s / 1e6, e.audited.particle_steps_per_s / 1e6,
              t.contacts_per_disc, t.listed_pairs_per_disc, t.rebuilds);
  std::fflush(stdout);
}

// The rounds interleave the scenes (round r times every scene once, in both modes), so a drift of
// the machine's speed reaches every scene alike and round r's timings of two scenes are a pair.
void time_in_rounds(std::vector<BenchEntry>& entries, long steps, int repeats) {
  for (int r = 0; r < repeats; ++r)
    for (BenchEntry& e : entries) {
      e.kernel_rounds.push_back(time_once(e.state, false, steps));
      e.audited_rounds.push_back(time_once(e.state, true, steps));
    }
  for (BenchEntry& e : entries) {
    e.kernel = least_cpu(e.kernel_rounds);
    e.audited = least_cpu(e.audited_rounds);
    print_entry(e);
  }
}

void write_bench_state(const std::string& dir, const Simulation& sim, const bench::BenchSpec& spec) {
  std::filesystem::create_directories(dir);
  std::map<std::string, std::string> meta;
  meta["periodic_width_m"] = Json::number(spec.width);
  meta["wall bottom y_m"] = Json::number(sim.walls[0].oy);
  meta["wall top y_m"] = Json::number(sim.walls[1].oy);
  meta["bench"] = "dem2d bench settled and sheared packing; law kn = kt = 1.2e6 N/m, mu = 0.4, zeta = 0.05, rho 2650, t 1 mm";
  const std::string path = (std::filesystem::path(dir) / ("bench_state_N" + std::to_string(spec.discs) + ".csv")).string();
  write_file_atomic(path, disc_state_csv(disc_rows(sim), sim.ledger.sliding_work, meta));
  std::fprintf(stderr, "bench: settled state written to %s\n", path.c_str());
}

// The clusters-C5A scene's preparation folder: DIR/clusters-C5A with --write-state DIR, else a
// temporary folder removed afterwards.
Simulation cluster_scene(const bench::ClusterBenchSpec& spec, const std::string& write_state) {
  namespace fs = std::filesystem;
  if (!write_state.empty()) return bench::prepare_cluster_bench(spec, (fs::path(write_state) / "clusters-C5A").string(), true);
  const fs::path tmp = fs::temp_directory_path() / ("dem2d-bench-" + std::to_string(::getpid()));
  struct Remove {
    fs::path p;
    ~Remove() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } remove{tmp};
  return bench::prepare_cluster_bench(spec, tmp.string(), true);
}

}  // namespace

int command_bench(const std::vector<std::string>& args) {
  std::vector<int> sizes = {700, 2700, 10800};
  long steps = 20000;
  int repeats = 1;
  std::string state, json_path, write_state;
  bool discs = true, clusters = true;
  bench::ClusterBenchSpec cluster_spec;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= args.size()) throw UsageError("bench: " + a + " needs a value");
      return args[++k];
    };
    if (a == "--n") {
      sizes.clear();
      std::stringstream ss(value());
      std::string item;
      while (std::getline(ss, item, ',')) sizes.push_back(static_cast<int>(parse_count(a, item, 1, 100000000)));
    } else if (a == "--steps") {
      steps = parse_count(a, value(), 1, 1000000000000L);
    } else if (a == "--repeats") {
      repeats = static_cast<int>(parse_count(a, value(), 1, 1000));
    } else if (a == "--scenes") {
      discs = clusters = false;
      std::stringstream ss(value());
      std::string item;
      while (std::getline(ss, item, ',')) {
        if (item == "discs") discs = true;
        else if (item == "clusters-C5A") clusters = true;
        else throw UsageError("bench: --scenes: unknown scene '" + item + "' (known: discs, clusters-C5A)");
      }
    } else if (a == "--cluster-grains") {
      cluster_spec.grains = static_cast<int>(parse_count(a, value(), 10, 1000000));
    } else if (a == "--state") {
      state = value();
    } else if (a == "--json") {
      json_path = value();
    } else if (a == "--write-state") {
      write_state = value();
    } else {
      throw UsageError("bench: unexpected argument '" + a + "'");
    }
  }
  std::vector<BenchEntry> entries;
  if (!state.empty()) sizes = {0};
  for (int n : discs ? sizes : std::vector<int>{}) {
    bench::BenchSpec spec;
    Simulation sim;
    if (!state.empty()) {
      sim = bench::bench_from_state(state, spec);
      sim.advance(2000);  // let the walls' forces settle into the state
    } else {
      spec.discs = n;
      spec.width = bench::bench_width(n);
      sim = bench::prepare_bench_packing(spec, true);
      if (!write_state.empty()) write_bench_state(write_state, sim, spec);
    }
    entries.push_back(prepared("discs", std::move(sim)));
  }
  if (clusters) entries.push_back(prepared("clusters-C5A", cluster_scene(cluster_spec, write_state)));
  time_in_rounds(entries, steps, repeats);
  Json j;
  j.begin_object().field("benchmark", "dem2d bench");
  if (clusters) {
    // the cluster scene against the plain-disc kernel at the nearest N of the same run: the ratio of
    // the two bests, and round by round (the timings of one round are a pair)
    const BenchEntry& c = entries.back();
    const BenchEntry* nearest = nullptr;
    for (const BenchEntry& e : entries)
      if (e.scene == "discs" && (!nearest || std::abs(e.kernel.discs - c.kernel.discs) < std::abs(nearest->kernel.discs - c.kernel.discs))) nearest = &e;
    if (nearest) {
      const double r = c.kernel.particle_steps_per_s / nearest->kernel.particle_steps_per_s;
      const double ra = c.audited.particle_steps_per_s / nearest->audited.particle_steps_per_s;
      std::vector<double> rounds;
      for (std::size_t k = 0; k < c.kernel_rounds.size(); ++k)
        rounds.push_back(c.kernel_rounds[k].particle_steps_per_s / nearest->kernel_rounds[k].particle_steps_per_s);
      std::vector<double> sorted = rounds;
      std::sort(sorted.begin(), sorted.end());
      const std::size_t m = sorted.size();
      const double median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
      std::printf("clusters-C5A / discs at N = %d: particle-steps/s ratio %.3f of the bests (with energy audit %.3f); round by round median %.3f, %.3f to %.3f over %zu rounds\n",
                  nearest->kernel.discs, r, ra, median, sorted.front(), sorted.back(), m);
      j.begin_object("cluster_to_disc_ratio").field("scene", c.scene).field("discs", c.kernel.discs).field("reference_scene", "discs");
      j.field("reference_discs", nearest->kernel.discs).field("particle_steps_per_s_ratio", r).field("particle_steps_per_s_ratio_with_energy_audit", ra);
      j.field("median_of_rounds", median).begin_array("per_round");
      for (double x : rounds) j.field("", x);
      j.end_array().end_object();
    }
  }
  j.begin_array("results");
  for (const BenchEntry& e : entries) {
    const auto& t = e.kernel;
    j.begin_object().field("scene", e.scene).field("discs", t.discs).field("width_m", e.width).field("steps", t.steps).field("repeats", repeats)
        .field("cpu_s", t.cpu_s);
    j.field("particle_steps_per_s", t.particle_steps_per_s).field("contacts_per_disc", t.contacts_per_disc);
    j.field("particle_steps_per_s_with_energy_audit", e.audited.particle_steps_per_s).field("cpu_s_with_energy_audit", e.audited.cpu_s);
    j.field("neighbour_rebuilds", t.rebuilds).field("listed_pairs_per_disc", t.listed_pairs_per_disc);
    j.field("bonds", static_cast<long>(e.bonds)).field("clusters", static_cast<long>(e.clusters)).end_object();
  }
  j.end_array().end_object();
  std::fputs(j.str().c_str(), stdout);
  if (!json_path.empty()) write_file_atomic(json_path, j.str());
  return 0;
}

}  // namespace dem2d
