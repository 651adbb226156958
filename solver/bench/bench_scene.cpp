#include "bench/bench_scene.hpp"

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <vector>

#include "io/disc_state_csv.hpp"

namespace dem2d::bench {

namespace {
constexpr double kDensity = 2650, kThickness = 1e-3, kDmin = 0.113e-3, kDmax = 0.3e-3;
constexpr double kLoadPer15mm = 33.3;

SimulationSettings bench_settings(const BenchSpec& spec) {
  SimulationSettings s;
  s.dt = spec.dt;
  s.periodic_width = spec.width;
  s.disc_law = LinearSpringLaw{1.2e6, 1.2e6, 0.4, 0.05, 0.05};
  s.skin = 0.1 * kDmin;
  s.energy_check_interval = 0;  // the benchmark measures the kernel alone
  return s;
}

Wall flat_wall(const char* name, double y, double ny, const ContactLaw& law) {
  Wall w;
  w.name = name;
  w.shape = WallShape::flat;
  w.ox = 0;
  w.oy = y;
  w.nx = 0;
  w.ny = ny;
  w.law = law;
  return w;
}

double total_mass(const Discs& d) {
  double m = 0;
  for (double x : d.mass) m += x;
  return m;
}
}  // namespace

double bench_width(int discs) {
  if (discs == 700) return 0.0075;
  if (discs == 2700) return 0.015;
  if (discs == 10800) return 0.030;
  return 0.015 * std::sqrt(static_cast<double>(discs) / 2700.0);  // the same bed height-to-width ratio
}

Simulation prepare_bench_packing(const BenchSpec& spec, bool verbose) {
  Simulation sim;
  sim.settings = bench_settings(spec);
  const double W = spec.width;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, spec.seed);
  // Deposition under a height map: each disc, swept left to right, rests on the envelope of the
  // discs below it (bins of 5 um, periodic).
  const int nbins = static_cast<int>(W / 5e-6);
  const double bw = W / nbins;
  std::vector<double> h(static_cast<std::size_t>(nbins), 0.0);
  double cursor = 0;
  for (int k = 0; k < spec.discs; ++k) {
    const double r = 0.5 * (kDmin + (kDmax - kDmin) * gsl_rng_uniform(rng));
    const double x = std::fmod(cursor + r, W);
    cursor += 2 * r * (1.0 + 0.02 * gsl_rng_uniform(rng));
    const int b0 = static_cast<int>(std::floor((x - r) / bw)), b1 = static_cast<int>(std::ceil((x + r) / bw));
    double y = r;
    for (int b = b0; b <= b1; ++b) {
      const double xb = (b + 0.5) * bw - x;
      if (std::fabs(xb) >= r) continue;
      y = std::max(y, h[static_cast<std::size_t>(((b % nbins) + nbins) % nbins)] + std::sqrt(r * r - xb * xb));
    }
    y += 1e-7;
    for (int b = b0; b <= b1; ++b) {
      const double xb = (b + 0.5) * bw - x;
      if (std::fabs(xb) >= r) continue;
      double& hb = h[static_cast<std::size_t>(((b % nbins) + nbins) % nbins)];
      hb = std::max(hb, y + std::sqrt(r * r - xb * xb));
    }
    sim.discs.add(x, y, r, kDensity, kThickness);
  }
  gsl_rng_free(rng);
  const double top = *std::max_element(h.begin(), h.end()) + 1e-6;
  const ContactLaw law = sim.settings.disc_law;
  sim.walls.push_back(flat_wall("bottom", 0.0, 1.0, law));
  sim.walls.push_back(flat_wall("top", top, -1.0, law));
  const double load = kLoadPer15mm * W / 0.015;
  sim.initialise();
  // Compaction: the top wall moves down at 0.5 m/s until it carries the load ...
  Wall& tw = sim.walls[1];
  tw.vy = -0.5;
  long k = 0;
  while (tw.fy < load && k < 2000000) {
    sim.step();
    ++k;
  }
  if (verbose) std::fprintf(stderr, "bench: N = %d compacted in %ld steps\n", spec.discs, k);
  // ... then carries it: free in y with the discs' total mass, fixed in x.
  tw.motion = WallMotion::load;
  tw.vx = 0;
  tw.vy = 0;
  tw.load_fx = 0;
  tw.load_fy = -load;
  tw.mass = total_mass(sim.discs);
  sim.advance(20000);
  // Shear, untimed: the bottom wall moves at the shear speed.
  sim.walls[0].vx = spec.shear_speed;
  sim.advance(20000);
  if (sim.blow_up().detected) throw std::runtime_error("bench preparation blew up: " + sim.blow_up().what);
  if (verbose) std::fprintf(stderr, "bench: N = %d settled and sheared (top wall at y = %.4g mm)\n", spec.discs, tw.oy * 1e3);
  return sim;
}

Simulation bench_from_state(const std::string& path, const BenchSpec& spec_in) {
  const DiscStateFile f = read_disc_state(path);
  BenchSpec spec = spec_in;
  auto meta = [&](const std::string& key) {
    const auto it = f.meta.find(key);
    if (it == f.meta.end()) throw std::runtime_error(path + ": the header lacks '# " + key + " = ...'");
    return std::stod(it->second);
  };
  spec.width = meta("periodic_width_m");
  Simulation sim;
  sim.settings = bench_settings(spec);
  for (const DiscSpec& d : f.discs) {
    const std::size_t i = sim.discs.add(d.x, d.y, d.radius, kDensity, kThickness);
    sim.discs.vx[i] = d.vx;
    sim.discs.vy[i] = d.vy;
    sim.discs.omega[i] = d.omega;
    sim.discs.theta[i] = d.theta;
  }
  const ContactLaw law = sim.settings.disc_law;
  sim.walls.push_back(flat_wall("bottom", meta("wall bottom y_m"), 1.0, law));
  sim.walls.push_back(flat_wall("top", meta("wall top y_m"), -1.0, law));
  sim.walls[0].vx = spec.shear_speed;
  Wall& tw = sim.walls[1];
  tw.motion = WallMotion::load;
  tw.load_fy = -kLoadPer15mm * spec.width / 0.015;
  tw.mass = total_mass(sim.discs);
  sim.initialise();
  return sim;
}

BenchTiming time_steps(Simulation& sim, long steps) {
  BenchTiming t;
  t.discs = static_cast<int>(sim.discs.size());
  const long r0 = static_cast<long>(sim.rebuilds());
  const std::clock_t c0 = std::clock();
  sim.advance(steps);
  const std::clock_t c1 = std::clock();
  if (sim.blow_up().detected) throw std::runtime_error("bench blew up: " + sim.blow_up().what);
  t.steps = steps;
  t.cpu_s = static_cast<double>(c1 - c0) / CLOCKS_PER_SEC;
  t.particle_steps_per_s = t.discs * static_cast<double>(steps) / t.cpu_s;
  // contact_count() counts disc-disc pairs once; coordination counts both discs of a pair.
  const std::size_t c = sim.contact_count();
  std::size_t wall_contacts = 0;
  for (std::size_t i = 0; i < sim.discs.size(); ++i) {
    for (const Wall& w : sim.walls) {
      WallTouch touch[4];
      wall_contacts += static_cast<std::size_t>(wall_touches(w, sim.settings.periodic_width, sim.discs.x[i], sim.discs.y[i], sim.discs.radius[i], touch, 4));
    }
  }
  t.contacts_per_disc = (2.0 * static_cast<double>(c - wall_contacts) + static_cast<double>(wall_contacts)) / t.discs;
  t.rebuilds = static_cast<long>(sim.rebuilds()) - r0;
  t.listed_pairs_per_disc = static_cast<double>(sim.neighbours().pair_count()) / t.discs;
  return t;
}

}  // namespace dem2d::bench
