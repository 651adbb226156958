// Micromechanics, verification 3 (issue 30, item 5): columns of discs resting on a floor under
// gravity give a stress sigma_yy(y) linear in the depth, sigma_yy = rho_b g (y_surface - y).
//
// Setup: equal discs (radius r, mass m) in vertical columns, spaced so that columns do not touch, on a
// flat floor, g = 9.81 m/s^2 down, at rest; each contact carries the weight of the discs above it, so
// the overlaps are placed exactly (delta_k = k m g / kn for the k-th contact from the top): every disc
// is in equilibrium. Per column of width b = W / columns the contact force between the k-th and the
// (k+1)-th disc from the top is k m g, and the Love-Weber stress of a horizontal band (each branch
// segment cut by the band, observe/love_weber_stress.hpp) is the band average of the staircase
//   sigma_yy(y) = m g (number of centres above y) / (b t),
// whose linear trend is rho_b g (y_top + s/2 - y), rho_b = m / (b s t) with s the centre spacing.
// Checks:
//  - per layer (the layer<k>_stress_yy_Pa of the time series, 8 bands): each band's value against the
//    band average of the staircase computed independently (round-off), and against the linear trend
//    within m g / (2 b t) (the staircase stays within half a step of its trend);
//  - coarse-grained (a Gaussian of width 2 r, cells of s/4): the interior profile's least-squares slope
//    against -rho_b g (the staircase's steps, spaced s, are smoothed by exp(-2 pi^2 (w/s)^2) = 7e-3
//    of a step: tolerance 1e-2 of the slope), and d sigma_yy / dy = -rho g with the coarse-grained
//    density rho in the interior (the momentum balance at rest, within the same smoothing).
#include <cmath>

#include "harness/validation_case.hpp"
#include "observe/coarse_grained_fields.hpp"
#include "observe/micromechanics.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

void gravity_column(CaseContext& c) {
  Scene s = load_validation_scene("micromechanics/scenes/flat_walls_box.toml");
  const double r = 1.5e-4, g = 9.81, t = s.settings.thickness, W = s.settings.periodic_width;
  // a soft spring (for the disc-disc and the floor contacts), so that the overlaps, k m g / kn ~ 1e-6 m,
  // stand far above the round-off of the positions (~1e-18 m); the case only observes, it never steps
  const double kn = 2.0;
  std::get<LinearSpringLaw>(s.settings.disc_law).kn = kn;
  std::get<LinearSpringLaw>(s.walls[0].law).kn = kn;
  const int columns = 5, n = 30;
  const double b = W / columns, m = s.density * M_PI * r * r * t;
  s.settings.gy = -g;
  s.walls.resize(1);  // the floor only
  s.discs.clear();
  std::vector<double> y(static_cast<std::size_t>(n));
  y[0] = r - n * m * g / kn;  // the floor carries all n
  for (int k = 1; k < n; ++k) y[static_cast<std::size_t>(k)] = y[static_cast<std::size_t>(k - 1)] + 2 * r - (n - k) * m * g / kn;
  for (int i = 0; i < columns; ++i)
    for (int k = 0; k < n; ++k) {
      DiscSpec disc;
      disc.radius = r;
      disc.x = (i + 0.5) * b;
      disc.y = y[static_cast<std::size_t>(k)];
      s.discs.push_back(disc);
    }
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  sim.observe();
  const GranularSample sample = granular_sample(sim);
  const int layers = 8;
  const Micromechanics mm = micromechanics(sample, layers);
  // the staircase's band average, independently: a contact between the k-th and (k+1)-th disc from
  // the bottom carries (n - 1 - k) m g along [y_k, y_k+1]
  double worst_exact = 0, worst_linear = 0;
  const double s_mean = (y[static_cast<std::size_t>(n - 1)] - y[0]) / (n - 1);
  const double rho_b = m / (b * s_mean * t);
  for (int q = 0; q < layers; ++q) {
    const Band& band = mm.bands[static_cast<std::size_t>(q)].band;
    double sum = 0;
    for (int k = 0; k + 1 < n; ++k) {
      const double lo = std::max(band.lo, y[static_cast<std::size_t>(k)]), hi = std::min(band.hi, y[static_cast<std::size_t>(k + 1)]);
      if (hi > lo) sum += (n - 1 - k) * m * g * (hi - lo);
    }
    const double exact = sum / ((band.hi - band.lo) * b * t);
    const double measured = mm.bands[static_cast<std::size_t>(q)].stress.total().yy;
    worst_exact = std::max(worst_exact, std::fabs(measured / exact - 1));
    const double mid = 0.5 * (band.lo + band.hi);
    const double linear = rho_b * g * (y[static_cast<std::size_t>(n - 1)] + 0.5 * s_mean - mid);
    worst_linear = std::max(worst_linear, std::fabs(measured - linear) / (m * g / (b * t)));
  }
  c.absolute("layers_vs_staircase", "gravity column: per-layer sigma_yy vs the band average of the contact-force staircase (worst band, relative)",
             worst_exact, 0.0, 1e-9, "-", "independent sum: each contact's weight k m g over its branch segment's share of the band",
             "round-off of the overlaps as differences of positions: 1e-18 m / 1e-6 m, with margin");
  c.bound("layers_linear", "gravity column: per-layer sigma_yy vs rho_b g (y_surface - y), worst band, in units of one step m g / (b t)", worst_linear, 0.5,
          true, "-", "linear in the depth: the weight of what lies above", "the staircase stays within half a step m g / (b t) of its trend");
  // the coarse-grained profile: slope and momentum balance in the interior
  CgKernel k;
  k.width = 2 * r;
  const CgGrid grid = cg_grid(sample, 1, static_cast<int>(std::lround(4 * (y[static_cast<std::size_t>(n - 1)] - y[0]) / s_mean)), k);
  const CgFields f = coarse_grain(sample, grid, k);
  double sy = 0, syy = 0, sxy = 0, sx = 0, count = 0, worst_balance = 0;
  const double lo = y[0] + 2 * k.cutoff(), hi = y[static_cast<std::size_t>(n - 1)] - 2 * k.cutoff();
  for (int j = 0; j + 1 < grid.ny; ++j) {
    const double yc = grid.y(j);
    if (yc < lo || grid.y(j + 1) > hi) continue;
    const double sigma = f.contact_yy[static_cast<std::size_t>(j)];
    sx += yc;
    sy += sigma;
    sxy += yc * sigma;
    syy += yc * yc;
    count += 1;
    const double slope_here = (f.contact_yy[static_cast<std::size_t>(j + 1)] - sigma) / grid.dy;
    const double rho = 0.5 * (f.density[static_cast<std::size_t>(j)] + f.density[static_cast<std::size_t>(j + 1)]);
    worst_balance = std::max(worst_balance, std::fabs(slope_here / (-rho * g) - 1));
  }
  const double slope = (count * sxy - sx * sy) / (count * syy - sx * sx);
  c.info("cg_cells", "gravity column: interior coarse-grained cells", count, "-", "more than 2 cutoffs from the floor and the surface");
  c.relative("cg_slope", "gravity column: coarse-grained d sigma_yy / dy (least squares over the interior) vs -rho_b g", slope, -rho_b * g, 1e-2, "Pa/m",
             "linear in the depth: d sigma_yy / dy = -rho_b g, rho_b = m / (b s t)", "the steps (spacing s) smoothed by a Gaussian of width 2r = s: 7e-3 of a step");
  c.absolute("cg_momentum_balance", "gravity column: d sigma_yy / dy vs -rho g with the coarse-grained density (worst interior cell pair, relative)",
             worst_balance, 0.0, 5e-2, "-", "momentum balance at rest: div sigma = rho g (the coarse-grained fields, Weinhart et al. 2012)",
             "the Gaussian's residual of the discrete steps in both sigma and rho: a few 1e-2 at w = s");
}

}  // namespace

DEM2D_VALIDATION_CASE("micromechanics.gravity_column", "micromechanics", "Columns under gravity: sigma_yy linear in the depth (layers and coarse-grained)",
                      gravity_column);

}  // namespace dem2d::validation
