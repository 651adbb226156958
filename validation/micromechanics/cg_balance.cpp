// Micromechanics, verification 5 (issue 30, item 5): the coarse-grained fields
// (observe/coarse_grained_fields.hpp) hold the sample's mass and balance it, for a moving sample.
//
// The sample: 150 polydisperse discs thrown about in a periodic box between two flat walls at about
// 1 m/s, colliding (walls and discs), sampled at the first step with four contacts after 20000; both kernels, a grid of cells smaller
// than the kernel.
//  a) the density integrates to the total mass: sum over the cells of rho dx dy t = sum m, to
//     round-off (each disc's kernel integrates to 1 over the grid, exactly, as products of the 1D
//     kernel's integral; the grid covers every kernel);
//  b) mass balance over one step n -> n+1: each cell's mass changes by the kernel mass flux through
//     its faces (CgFaceFluxes), taken at the step's middle x_{n+1/2} with the leapfrog velocity
//     v_{n+1/2}, which moves every disc from x_n to x_{n+1} along a straight line: the midpoint rule
//     in time, whose error is of relative order (v dt / w)^2 / 24 ~ 1e-10 here, below the round-off of
//     the mass differences (1e-16 of a cell's mass over a change of 1e-4 of it);
//  c) the contact stress integrates to the whole sample's Love-Weber moment: sum over the cells of
//     sigma^c dx dy = (1/t) sum F (x) l, i.e. the time series' stress (its contact part) x width x height
//     (round-off: every branch segment's kernel lies inside the grid, and the line integrals are
//     exact pieces).
#include <gsl/gsl_rng.h>

#include <cmath>

#include "harness/validation_case.hpp"
#include "observe/coarse_grained_fields.hpp"
#include "observe/micromechanics.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

// the sample at the current step with positions moved by `shift` x dt x (the half-step velocities)
GranularSample moved(const Simulation& sim, double shift) {
  GranularSample g = granular_sample(sim);
  const auto& index = sim.index_of_id();
  for (std::size_t id = 0; id < g.discs.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(index[id]);
    g.discs[id].vx = sim.discs.vx[i];  // v_{n+1/2} after the step to n+1
    g.discs[id].vy = sim.discs.vy[i];
    g.discs[id].x += shift * sim.settings.dt * sim.discs.vx[i];
    g.discs[id].y += shift * sim.settings.dt * sim.discs.vy[i];
    const double W = sim.settings.periodic_width;
    if (W > 0) g.discs[id].x -= W * std::floor(g.discs[id].x / W);
  }
  return g;
}

void cg_balance(CaseContext& c) {
  Scene s = load_validation_scene("micromechanics/scenes/servo_box.toml");
  s.walls[1].motion = WallMotion::velocity;  // a fixed lid: a closed box
  s.walls[1].oy = 3.0e-3;
  const double W = s.settings.periodic_width;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 5);
  s.discs.clear();
  for (int k = 0; k < 150; ++k) {
    DiscSpec d;
    d.radius = 8e-5 * (0.8 + 0.4 * gsl_rng_uniform(rng));
    d.x = ((k % 15) + 0.5) * W / 15;
    d.y = 1.2e-4 + (k / 15) * 2.0e-4;
    d.vx = 2 * (gsl_rng_uniform(rng) - 0.5);
    d.vy = 2 * (gsl_rng_uniform(rng) - 0.5);
    s.discs.push_back(d);
  }
  gsl_rng_free(rng);
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  sim.advance(20000);
  sim.observe();
  // then to the first step with four contacts (collisions last some ten steps)
  for (int k = 0; k < 20000 && sim.contact_count() < 4; ++k) {
    sim.step();
    sim.observe();
  }
  const GranularSample now = granular_sample(sim);
  double mass = 0;
  for (const SampleDisc& d : now.discs) mass += d.m;
  c.bound("contacts", "moving sample: disc-disc and wall contacts at the sampled step (the case needs several)",
          static_cast<double>(now.links.size()), 4, false, "-", "a colliding sample", "at least four");
  for (const CgKernel::Type type : {CgKernel::gauss, CgKernel::lucy}) {
    CgKernel k;
    k.type = type;
    k.width = 1.2e-4;
    const std::string name = k.name();
    const CgGrid grid = cg_grid(now, 40, 50, k);
    // a) mass
    const CgFields f = coarse_grain(now, grid, k);
    double integral = 0;
    for (const double rho : f.density) integral += rho * grid.dx * grid.dy * now.thickness;
    c.relative(name + ".mass", name + ": the coarse-grained density integrated over the grid vs the discs' mass", integral, mass, 1e-13, "kg",
               "sum m of the discs", "round-off: the kernel's integral over the grid is exactly 1 per disc");
    // c) the contact stress's integral vs the Love-Weber moment
    const Micromechanics mm = micromechanics(now, 0);
    const double volume = mm.sample.stress.width * mm.sample.stress.height * now.thickness;
    const StressTensor& lw = mm.sample.stress.contact;
    double sxx = 0, sxy = 0, syx = 0, syy = 0;
    for (std::size_t q = 0; q < grid.cells(); ++q) {
      const double a = grid.dx * grid.dy * now.thickness;
      sxx += f.contact_xx[q] * a;
      sxy += f.contact_xy[q] * a;
      syx += f.contact_yx[q] * a;
      syy += f.contact_yy[q] * a;
    }
    const double scale = std::max({std::fabs(lw.xx), std::fabs(lw.yy), std::fabs(lw.xy), std::fabs(lw.yx)}) * volume;
    const double worst = std::max({std::fabs(sxx - lw.xx * volume), std::fabs(sxy - lw.xy * volume), std::fabs(syx - lw.yx * volume),
                                   std::fabs(syy - lw.yy * volume)}) / scale;
    c.absolute(name + ".stress_integral", name + ": the coarse-grained contact stress integrated over the grid vs the Love-Weber sum (worst component)", worst,
               0.0, 1e-11, "-", "the Love-Weber moment sum F (x) l of the same links (observe/love_weber_stress.hpp)",
               "round-off: every segment's kernel inside the grid, line integrals exact between the cell weights' kinks");
  }
  // b) mass balance over the step n -> n+1 (x_{n+1} = x_n + v_{n+1/2} dt)
  for (const CgKernel::Type type : {CgKernel::gauss, CgKernel::lucy}) {
    CgKernel k;
    k.type = type;
    k.width = 1.2e-4;
    const std::string name = k.name();
    sim.observe();
    const GranularSample before = granular_sample(sim);
    const CgGrid grid = cg_grid(before, 40, 50, k);
    const std::vector<double> m0 = cell_masses(before, grid, k);
    sim.step();
    sim.observe();
    const std::vector<double> m1 = cell_masses(moved(sim, 0.0), grid, k);
    const CgFaceFluxes flux = mass_fluxes(moved(sim, -0.5), grid, k);
    const double dt = sim.settings.dt;
    double worst = 0, biggest = 0;
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t q = static_cast<std::size_t>(i) + static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(j);
        const std::size_t xf = static_cast<std::size_t>(i) + static_cast<std::size_t>(grid.nx + 1) * static_cast<std::size_t>(j);
        const std::size_t yf = static_cast<std::size_t>(i) + static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(j);
        const double out = flux.x[xf + 1] - flux.x[xf] + flux.y[yf + static_cast<std::size_t>(grid.nx)] - flux.y[yf];
        worst = std::max(worst, std::fabs(m1[q] - m0[q] + dt * out));
        biggest = std::max(biggest, std::fabs(m1[q] - m0[q]));
      }
    c.info(name + ".mass_change", name + ": the largest change of a cell's mass over the step", biggest, "kg", "what the balance is relative to");
    c.absolute(name + ".mass_balance", name + ": cell mass change + dt x net face flux (worst cell) / largest change", worst / biggest, 0.0, 1e-7, "-",
               "the continuity equation d rho/dt + div(rho V) = 0 integrated over each cell (Weinhart et al. 2012)",
               "the midpoint rule in time, (v dt / w)^2 / 24 ~ 1e-10, and the round-off of the mass differences ~1e-12; 1e-7 with margin");
  }
}

}  // namespace

DEM2D_VALIDATION_CASE("micromechanics.cg_balance", "micromechanics", "Coarse-grained fields: total mass, mass balance of a moving sample, stress integral",
                      cg_balance);

}  // namespace dem2d::validation
