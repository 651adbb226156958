#pragma once
// The throughput benchmark's scene (issue "solver core", section Benchmark):
// polydisperse discs, diameters uniform by number in [0.113, 0.3] mm, rho = 2650 kg/m^3, t = 1 mm,
// kn = kt = 1.2e6 N/m, mu = 0.4, damping ratio 0.05 (light), periodic in x between two flat walls.
// The bottom wall moves at 1 m/s in x; the top wall carries 33.3 N per 15 mm of width (free in y,
// fixed in x, mass = the discs' total mass). dt = 2e-8 s.
#include <cstdint>
#include <string>

#include "sim/simulation.hpp"

namespace dem2d::bench {

struct BenchSpec {
  int discs = 2700;
  double width = 0.015;      // m
  double dt = 2e-8;          // s
  double shear_speed = 1.0;  // m/s
  std::uint64_t seed = 1;
};

// Width of the paper-scaled bed for N discs: 7.5, 15 and 30 mm for 700, 2700, 10800 discs.
double bench_width(int discs);

// Deposits the discs under a height map, compacts them with the top wall until it carries the load,
// then lets the bed settle and shears it (untimed). Prints phases to stderr when verbose.
Simulation prepare_bench_packing(const BenchSpec& spec, bool verbose);

// A simulation of the benchmark's walls and law with the discs of a state file
// (dem2d bench --state FILE; the header gives periodic_width_m and the walls' y).
Simulation bench_from_state(const std::string& path, const BenchSpec& spec);

struct BenchTiming {
  int discs = 0;
  long steps = 0;
  double cpu_s = 0;
  double particle_steps_per_s = 0;
  double contacts_per_disc = 0;   // (2 disc-disc contacts + wall contacts) / N, at the end
  long rebuilds = 0;
  double listed_pairs_per_disc = 0;  // pairs in the half neighbour list (within r_i + r_j + skin) / N, at the end
};

BenchTiming time_steps(Simulation& sim, long steps);

}  // namespace dem2d::bench
