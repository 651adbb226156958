// Analytic case 8 of the solver-core issue: the periodic seam (domain.periodic_width_m).
//   a) a free disc crossing the seam keeps its velocity exactly and its unwrapped position is x0 + v t;
//   b) a collision across the seam is the same collision as in the middle of the domain (translation
//      invariance): restitution and peak force agree to round-off;
//   c) a periodic box of colliding discs conserves total momentum (pairwise equal and opposite forces).
#include <gsl/gsl_rng.h>

#include <cmath>

#include "harness/validation_case.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

struct PairOutcome {
  double restitution = 0, peak_force = 0;
};

PairOutcome seam_pair(double centre) {
  Scene s = load_validation_scene("analytic/scenes/periodic_box.toml");
  const double r = 1.5e-4, W = s.settings.periodic_width;
  DiscSpec a, b;
  a.radius = b.radius = r;
  a.y = b.y = 1e-3;
  a.x = std::fmod(centre - 1.05 * r + W, W);
  b.x = std::fmod(centre + 1.05 * r + W, W);
  a.vx = 0.5;
  b.vx = -0.5;
  s.discs = {a, b};
  s.duration = 2e-5;
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  PairOutcome o;
  for (long k = 0; k < s.steps; ++k) {
    sim.step();
    sim.observe();
    o.peak_force = std::max(o.peak_force, std::hypot(sim.fx(0), sim.fy(0)));
  }
  const std::size_t ia = static_cast<std::size_t>(sim.index_of_id()[0]), ib = static_cast<std::size_t>(sim.index_of_id()[1]);
  o.restitution = (sim.vx_now(ib) - sim.vx_now(ia)) / 1.0;  // separation speed / closing speed (1 m/s)
  return o;
}

void periodic_seam(CaseContext& c) {
  const std::string tol_exact = "round-off only";
  {  // a) free crossing
    Scene s = load_validation_scene("analytic/scenes/periodic_box.toml");
    Simulation sim = build_simulation(s);
    const double x0 = s.discs[0].x, v = s.discs[0].vx, W = s.settings.periodic_width;
    sim.advance(s.steps);
    sim.observe();
    const double unwrapped = sim.discs.x[0] + sim.discs.x_image[0] * W;
    c.absolute("free_disc.velocity", "velocity after crossing the seam", sim.vx_now(0), v, 0.0, "m/s", "free flight: v constant", "exact");
    c.relative("free_disc.position", "unwrapped position after crossing", unwrapped, x0 + v * sim.time(), 1e-12, "m", "free flight: x0 + v t", tol_exact);
    c.absolute("free_disc.image", "periodic image count", sim.discs.x_image[0], 1, 0, "-", "the disc crossed the seam once", "exact");
  }
  {  // b) a collision across the seam against the same collision mid-domain
    const double W = load_validation_scene("analytic/scenes/periodic_box.toml").settings.periodic_width;
    const PairOutcome seam = seam_pair(0.0), middle = seam_pair(0.5 * W);
    c.relative("seam_collision.restitution", "restitution across the seam vs mid-domain", seam.restitution, middle.restitution, 1e-9, "-",
               "translation invariance: the same collision mid-domain (independent run)", "1e-9: positions differ by W/2, so round-off differs");
    c.relative("seam_collision.peak_force", "peak contact force across the seam vs mid-domain", seam.peak_force, middle.peak_force, 1e-9, "N",
               "translation invariance: the same collision mid-domain (independent run)", "1e-9: round-off");
  }
  {  // c) momentum of a periodic box of colliding discs
    Scene s = load_validation_scene("analytic/scenes/periodic_box.toml");
    const double W = s.settings.periodic_width, r = 1.0e-4, H = 2.5e-3;
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    s.discs.clear();
    const int nx = 20, ny = 10;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        DiscSpec d;
        d.radius = r * (0.8 + 0.4 * gsl_rng_uniform(rng));
        d.x = (i + 0.5) * W / nx;
        d.y = (j + 0.5) * H / ny;
        d.vx = gsl_rng_uniform(rng) - 0.5;
        d.vy = gsl_rng_uniform(rng) - 0.5;
        d.omega = 1e3 * (gsl_rng_uniform(rng) - 0.5);
        s.discs.push_back(d);
      }
    gsl_rng_free(rng);
    // a box in y too: two flat walls would exchange momentum, so use a tall strip and a short run
    s.duration = 4e-4;
    derive_time_step(s, 0);
    Simulation sim = build_simulation(s);
    auto momentum = [&](double& px, double& py, double& scale) {
      px = py = scale = 0;
      for (std::size_t i = 0; i < sim.discs.size(); ++i) {
        px += sim.discs.mass[i] * sim.vx_now(i);
        py += sim.discs.mass[i] * sim.vy_now(i);
        scale += sim.discs.mass[i] * std::hypot(sim.vx_now(i), sim.vy_now(i));
      }
    };
    double px0, py0, s0, px1, py1, s1;
    sim.observe();
    momentum(px0, py0, s0);
    sim.advance(s.steps);
    sim.observe();
    momentum(px1, py1, s1);
    const std::string src = "Newton's third law: pairwise equal and opposite contact forces, no walls, no gravity";
    const std::string tol = "issue 'solver core' case 8: 1e-12 relative (to sum of m |v|)";
    c.absolute("box.momentum_x", "change of total x momentum / sum m|v|", (px1 - px0) / s0, 0.0, 1e-12, "-", src, tol);
    c.absolute("box.momentum_y", "change of total y momentum / sum m|v|", (py1 - py0) / s0, 0.0, 1e-12, "-", src, tol);
    c.info("box.contacts", "collisions happened: friction dissipated [J]", sim.ledger.friction + sim.ledger.viscous, "J", "must be > 0 for the test to mean anything");
    c.bound("box.dissipation", "energy dissipated by the collisions", sim.ledger.friction + sim.ledger.viscous, 1e-12, false, "J",
            "the discs must have collided (otherwise momentum is trivially conserved)", "> 0");
  }
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.periodic_seam", "analytic", "Periodic seam: crossing, collisions across it, momentum", periodic_seam);

}  // namespace dem2d::validation
