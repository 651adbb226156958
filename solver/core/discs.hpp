#pragma once
// Disc state, structure-of-arrays (flat arrays; the hot loops stream over them).
// A disc of radius r and out-of-plane thickness t has V = pi r^2 t, m = rho V, I = m r^2 / 2
// (docs/design.md section 2.1). Velocities are stored at half steps (central difference, sim/simulation.hpp);
// the forces live with the simulation (packed per disc for the hot loop).
#include <cstdint>
#include <vector>

namespace dem2d {

struct Discs {
  // kinematics
  std::vector<double> x, y, theta;      // m, m, rad (x wrapped into [0, W) when periodic)
  std::vector<double> vx, vy, omega;    // m/s, m/s, rad/s at t - dt/2
  std::vector<std::int32_t> x_image;    // periodic image count: unwrapped x = x + x_image * W
  // properties
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  // bookkeeping
  std::vector<std::int32_t> id;         // persistent id (input order); survives re-sorting
  std::vector<std::int32_t> cluster;    // cluster index or -1 for a free disc
  std::vector<double> sliding_work;     // W_i of Eq. 2-3, J (never decreases)
  std::vector<double> break_work;       // W_i at which the disc breaks off its cluster (Eq. 1), J; inf: never
  std::vector<std::uint8_t> glued;      // 1: moves with the top boundary (shear test)

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Adds one disc at rest; returns its index.
  std::size_t add(double x, double y, double radius, double density, double thickness);
  void set_properties(std::size_t i, double radius, double density, double thickness);
};

}  // namespace dem2d
