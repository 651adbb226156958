#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/commands.hpp"
#include "bench/bench_scene.hpp"
#include "io/disc_state_csv.hpp"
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
}  // namespace

int command_bench(const std::vector<std::string>& args) {
  std::vector<int> sizes = {700, 2700, 10800};
  long steps = 20000;
  std::string state, json_path, write_state;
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
  std::vector<bench::BenchTiming> results, audited_results;
  std::vector<double> widths;
  if (!state.empty()) sizes = {0};
  for (int n : sizes) {
    bench::BenchSpec spec;
    Simulation sim;
    if (!state.empty()) {
      sim = bench::bench_from_state(state, spec);
      sim.advance(2000);  // let the walls' forces settle into the state
    } else {
      spec.discs = n;
      spec.width = bench::bench_width(n);
      sim = bench::prepare_bench_packing(spec, true);
      if (!write_state.empty()) {
        std::filesystem::create_directories(write_state);
        std::map<std::string, std::string> meta;
        meta["periodic_width_m"] = Json::number(spec.width);
        meta["wall bottom y_m"] = Json::number(sim.walls[0].oy);
        meta["wall top y_m"] = Json::number(sim.walls[1].oy);
        meta["bench"] = "dem2d bench settled and sheared packing; law kn = kt = 1.2e6 N/m, mu = 0.4, zeta = 0.05, rho 2650, t 1 mm";
        const std::string path = (std::filesystem::path(write_state) / ("bench_state_N" + std::to_string(n) + ".csv")).string();
        write_file_atomic(path, disc_state_csv(sim, meta));
        std::fprintf(stderr, "bench: settled state written to %s\n", path.c_str());
      }
    }
    // The same steps from the same state twice: the kernel alone (no energy audit, as LAMMPS's
    // gran/hooke/history runs) and with the audit's dissipation bookkeeping (every scene's default).
    Simulation audited = sim;
    sim.settings.energy_audit = false;
    audited.settings.energy_audit = true;
    const bench::BenchTiming t = bench::time_steps(sim, steps);
    const bench::BenchTiming ta = bench::time_steps(audited, steps);
    std::printf("N = %6d  width = %5.2f mm  steps = %ld  cpu = %.3f s  particle-steps/s = %.2f M (with energy audit %.2f M)  "
                "contacts/disc = %.2f  listed pairs/disc = %.2f  rebuilds = %ld\n",
                t.discs, sim.settings.periodic_width * 1e3, t.steps, t.cpu_s, t.particle_steps_per_s / 1e6,
                ta.particle_steps_per_s / 1e6, t.contacts_per_disc, t.listed_pairs_per_disc, t.rebuilds);
    std::fflush(stdout);
    results.push_back(t);
    audited_results.push_back(ta);
    widths.push_back(sim.settings.periodic_width);
  }
  Json j;
  j.begin_object().field("benchmark", "dem2d bench").begin_array("results");
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& t = results[k];
    j.begin_object().field("discs", t.discs).field("width_m", widths[k]).field("steps", t.steps).field("cpu_s", t.cpu_s);
    j.field("particle_steps_per_s", t.particle_steps_per_s).field("contacts_per_disc", t.contacts_per_disc);
    j.field("particle_steps_per_s_with_energy_audit", audited_results[k].particle_steps_per_s).field("cpu_s_with_energy_audit", audited_results[k].cpu_s);
    j.field("neighbour_rebuilds", t.rebuilds).field("listed_pairs_per_disc", t.listed_pairs_per_disc).end_object();
  }
  j.end_array().end_object();
  std::fputs(j.str().c_str(), stdout);
  if (!json_path.empty()) write_file_atomic(json_path, j.str());
  return 0;
}

}  // namespace dem2d
