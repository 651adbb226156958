// Micromechanics, verification 1 (issue 30, item 5): in static equilibrium between flat walls the
// whole sample's Love-Weber stress sigma_yy (observe/love_weber_stress.hpp, compression positive)
// is the platen's normal force over width x thickness.
//   a) a square stack of equal discs between two fixed flat walls, every contact overlapping by the
//      same delta, at rest and without gravity: an exact equilibrium, so sigma_yy = F_lid / (W t) to
//      round-off (the reference: the solver's own wall force; closed form kn delta / (2 r t)); the
//      shear components and sigma_xx (the columns only touch) vanish;
//   b) a random polydisperse packing compressed to rest by a servo platen: from the Love-Weber sum,
//      sigma_yy W t = F_top + sum_p (y_p - y_bottom) F_p,y / h (F_p: the discs' net forces), so
//      |sigma_yy W t / F_top - 1| <= sum_p |F_p,y| / F_top, the unbalanced force the packing has
//      left; the tolerance is that sum, measured from the solver's disc forces (not the contact rows
//      the stress reads).
// The stress is the one the time series writes: micromechanics(granular_sample(sim)).
#include <gsl/gsl_rng.h>

#include <cmath>

#include "harness/validation_case.hpp"
#include "observe/micromechanics.hpp"
#include "observe/rest_criterion.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

std::size_t wall_index(const Simulation& sim, const std::string& name) {
  for (std::size_t w = 0; w < sim.walls.size(); ++w)
    if (sim.walls[w].name == name) return w;
  throw std::runtime_error("no wall " + name);
}

void square_stack(CaseContext& c) {
  Scene s = load_validation_scene("micromechanics/scenes/flat_walls_box.toml");
  // columns 2 r + 2 um apart: they do not touch, so only the vertical contacts carry force
  const double r = 1.49e-4, delta = 1e-6, W = s.settings.periodic_width, t = s.settings.thickness;
  const int columns = 6, rows = 7;
  s.discs.clear();
  for (int k = 0; k < rows; ++k)
    for (int i = 0; i < columns; ++i) {
      DiscSpec d;
      d.radius = r;
      d.x = (i + 0.5) * W / columns;
      d.y = r - delta + k * (2 * r - delta);
      s.discs.push_back(d);
    }
  s.walls[1].oy = r - delta + (rows - 1) * (2 * r - delta) + r - delta;
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  sim.advance(100);  // it stays put: no force is unbalanced
  sim.observe();
  const Micromechanics m = micromechanics(granular_sample(sim), 0);
  const StressTensor st = m.sample.stress.total();
  const double F = sim.walls[wall_index(sim, "lid")].fy;
  const double kn = std::get<LinearSpringLaw>(s.settings.disc_law).kn;
  const std::string src = "static equilibrium between flat walls: the Love-Weber stress is the boundary traction average";
  const std::string tol = "round-off: the overlaps are differences of positions ~1e-3 m, delta = 1e-6 m, so about 1e-16 x 1e3 relative";
  c.relative("stack.stress_yy_vs_lid", "square stack: sigma_yy vs lid force / (W t)", st.yy, F / (W * t), 1e-11, "Pa", src, tol);
  c.relative("stack.stress_yy_closed_form", "square stack: sigma_yy vs columns kn delta / (W t)", st.yy, columns * kn * delta / (W * t), 1e-9, "Pa",
             "closed form: each column carries kn delta through every row", "delta is rounded as a difference of positions: 1e-9");
  c.absolute("stack.stress_xx", "square stack: sigma_xx / sigma_yy (the columns do not touch)", st.xx / st.yy, 0.0, 1e-12, "-",
             "no horizontal contact, hence no horizontal force", "round-off");
  c.absolute("stack.stress_xy", "square stack: sigma_xy / sigma_yy", st.xy / st.yy, 0.0, 1e-12, "-", "no tangential force at rest", "round-off");
  c.absolute("stack.stress_yx", "square stack: sigma_yx / sigma_yy", st.yx / st.yy, 0.0, 1e-12, "-", "no tangential force at rest", "round-off");
  c.relative("stack.height", "square stack: V's height vs the distance between the wall contact lines", m.sample.stress.height,
             s.walls[1].oy + delta, 1e-12, "m", "a wall contact's point is the middle of the overlap, delta/2 beyond the wall's line", "round-off");
  c.absolute("stack.mechanical_coordination", "square stack: mechanical coordination", m.sample.network.coordination_mechanical(), 2.0, 0.0, "-",
             "every disc has one contact above and one below (a wall for the end rows)", "a count: exact");
}

void settled_packing(CaseContext& c) {
  Scene s = load_validation_scene("micromechanics/scenes/servo_box.toml");
  const double W = s.settings.periodic_width, t = s.settings.thickness;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 30);
  s.discs.clear();
  const int nx = 10, ny = 13;
  for (int k = 0; k < ny; ++k)
    for (int i = 0; i < nx; ++i) {
      DiscSpec d;
      d.radius = 1.5e-4 * (0.7 + 0.3 * gsl_rng_uniform(rng));
      d.x = (i + 0.5 + 0.3 * (gsl_rng_uniform(rng) - 0.5)) * W / nx;  // staggered: no straight columns
      d.y = 1.6e-4 + k * 3.2e-4;
      s.discs.push_back(d);
    }
  gsl_rng_free(rng);
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  RestCriterion rest;
  // ten to a hundred times stricter than the [stop] defaults (scene/rest_thresholds.hpp)
  rest.max_unbalanced_force_ratio = 1e-5;
  rest.max_kinetic_energy_ratio = 1e-6;
  rest.max_servo_force_error = 1e-3;
  long steps = 0;
  bool at_rest = false;
  while (steps < s.steps && !at_rest) {
    sim.advance(500);
    steps += 500;
    sim.observe();
    at_rest = sim.time() > 2e-3 && measure_rest(sim).at_rest(rest);
  }
  const Micromechanics m = micromechanics(granular_sample(sim), 0);
  const double F = sim.walls[wall_index(sim, "platen")].fy;
  // the identity's residual: the discs' unbalanced vertical forces, and their vertical momentum flux
  // (the kinetic part, sum m v_y^2 over the height)
  double unbalanced = 0, flux = 0;
  for (std::size_t i = 0; i < sim.discs.size(); ++i) {
    unbalanced += std::fabs(sim.fy(i));
    flux += sim.discs.mass[i] * sim.vy_now(i) * sim.vy_now(i) / m.sample.stress.height;
  }
  const RestMeasure rm = measure_rest(sim);
  c.info("packing.unbalanced_force_ratio", "random packing: unbalanced force ratio when compared", rm.unbalanced_force_ratio, "-", "observe/rest_criterion.hpp");
  c.info("packing.kinetic_energy_ratio", "random packing: kinetic/elastic energy when compared", rm.kinetic_energy_ratio, "-", "observe/rest_criterion.hpp");
  c.info("packing.time", "random packing: time at rest", sim.time(), "s", "the servo compresses it from a loose grid");
  c.bound("packing.at_rest", "random packing under the servo platen: at rest (unbalanced force ratio <= 1e-5, kinetic/elastic <= 1e-6, servo error <= 1e-3)",
          at_rest ? 1.0 : 0.0, 1.0, false, "-", "the packing must be quasi-static for the comparison", "observe/rest_criterion.hpp");
  Check& k = c.relative("packing.stress_yy_vs_platen", "random packing at rest: sigma_yy vs platen force / (W t)", m.sample.stress.total().yy,
                        F / (W * t), (unbalanced + flux) / F, "Pa", "static equilibrium: the Love-Weber stress is the boundary traction average",
                        "the identity's residual: the discs' unbalanced vertical forces and vertical momentum flux (the solver's disc forces and velocities) over the platen force");
  char notes[160];
  std::snprintf(notes, sizeof notes, "platen force %.6g N; unbalanced %.3g N; momentum flux %.3g N", F, unbalanced, flux);
  k.notes = notes;
  c.info("packing.coordination", "random packing at rest: coordination", m.sample.network.coordination(), "-", "all links per free disc");
  c.info("packing.rattler_fraction", "random packing at rest: rattler fraction", m.sample.network.rattler_fraction(), "-", "discs with fewer than 2 links");
}

void static_platen(CaseContext& c) {
  square_stack(c);
  settled_packing(c);
}

}  // namespace

DEM2D_VALIDATION_CASE("micromechanics.static_platen", "micromechanics", "Love-Weber stress in static equilibrium between flat walls vs the platen force",
                      static_platen);

}  // namespace dem2d::validation
