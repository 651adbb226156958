#pragma once
// Disc state, structure-of-arrays (flat arrays; the hot loops stream over them).
// A disc of radius r and out-of-plane thickness t has V = pi r^2 t, m = rho V, I = m r^2 / 2
// (docs/design.md section 2.1). Velocities are stored at half steps (central difference, sim/simulation.hpp);
// the forces live with the simulation (packed per disc for the hot loop).
#include <cstdint>
#include <limits>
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

  // The per-disc fields, declared once: f(field, value of a new disc) for each, in the order of the
  // checkpoint. Resizing, the re-sort by cell (contact/neighbour_list.cpp) and the checkpoint
  // (sim/checkpoint.cpp) go through this list, so a new per-disc field is one member and one line here.
  // (The disc-state CSV writes the scene's disc row, core/disc_spec.hpp, which the loader reads back:
  // a file format, not this list.)
  template <class F>
  void for_each_field(F&& f) {
    constexpr double never = std::numeric_limits<double>::infinity();
    f(x, 0.0); f(y, 0.0); f(theta, 0.0); f(vx, 0.0); f(vy, 0.0); f(omega, 0.0);
    f(radius, 0.0); f(mass, 0.0); f(inv_mass, 0.0); f(inv_inertia, 0.0);
    f(sliding_work, 0.0); f(break_work, never);
    f(x_image, std::int32_t{0}); f(id, std::int32_t{0}); f(cluster, std::int32_t{-1});
    f(glued, std::uint8_t{0});
  }

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Adds one disc at rest; returns its index.
  std::size_t add(double x, double y, double radius, double density, double thickness);
  void set_properties(std::size_t i, double radius, double density, double thickness);
};

}  // namespace dem2d
