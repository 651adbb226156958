// Micromechanics, verification 4 (issue 30, item 5): the kinetic part of the stress of a gas of free
// discs is its kinetic pressure.
//
// N equal discs (mass m) fly freely in a periodic strip, far apart (no contact during the case), with
// the velocities u + v0 (cos theta_k, sin theta_k), theta_k = 2 pi (k + 1/2) / N: a common drift u
// and N directions evenly spread, so sum e_k = 0, sum cos^2 = sum sin^2 = N/2, sum cos sin = 0
// exactly. The kinetic part (observe/love_weber_stress.hpp) takes the fluctuations about the mass
// mean, u, so it must be the isotropic kinetic pressure of a 2D ideal gas,
//   sigma^k_xx = sigma^k_yy = p = N (m v0^2 / 2) / V = n k T,  sigma^k_xy = 0
// (kT = m <|v'|^2> / 2 in 2D; e.g. Reif 1965, section 7.13), with V = W x h x t, h the discs' extent
// in y (no wall loads the gas: observe/love_weber_stress.hpp), recomputed here from the positions.
// The contact part is 0 and so is q. Checked at the start and after 200 steps of free flight.
#include <cmath>

#include "harness/validation_case.hpp"
#include "observe/micromechanics.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

void kinetic_gas(CaseContext& c) {
  Scene s = load_validation_scene("micromechanics/scenes/flat_walls_box.toml");
  s.walls.clear();
  const int n = 64, per_row = 8;
  const double r = 5e-5, v0 = 1.0, ux = 0.3, uy = -0.2, W = s.settings.periodic_width, t = s.settings.thickness;
  const double m = s.density * M_PI * r * r * t;
  s.discs.clear();
  for (int k = 0; k < n; ++k) {
    DiscSpec d;
    d.radius = r;
    d.x = ((k % per_row) + 0.5) * W / per_row;
    d.y = (k / per_row + 0.5) * W / per_row;
    const double theta = 2 * M_PI * (k + 0.5) / n;
    d.vx = ux + v0 * std::cos(theta);
    d.vy = uy + v0 * std::sin(theta);
    s.discs.push_back(d);
  }
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  for (const int when : {0, 200}) {
    if (when > 0) sim.advance(when);
    sim.observe();
    const Micromechanics mm = micromechanics(granular_sample(sim), 0);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < sim.discs.size(); ++i) {
      lo = std::min(lo, sim.discs.y[i] - r);
      hi = std::max(hi, sim.discs.y[i] + r);
    }
    const double p = n * 0.5 * m * v0 * v0 / (W * (hi - lo) * t);
    const std::string at = when == 0 ? "start" : "after 200 steps";
    const std::string id = when == 0 ? "start" : "later";
    const std::string src = "kinetic pressure of a 2D ideal gas: p = N (m v0^2 / 2) / V (the drift u removed), isotropic";
    const StressTensor& k = mm.sample.stress.kinetic;
    c.relative(id + ".kinetic_xx", "gas, " + at + ": sigma^k_xx vs the kinetic pressure", k.xx, p, 1e-12, "Pa", src, "round-off");
    c.relative(id + ".kinetic_yy", "gas, " + at + ": sigma^k_yy vs the kinetic pressure", k.yy, p, 1e-12, "Pa", src, "round-off");
    c.absolute(id + ".kinetic_xy", "gas, " + at + ": sigma^k_xy / p", k.xy / p, 0.0, 1e-12, "-", "evenly spread directions: sum cos sin = 0", "round-off");
    c.relative(id + ".mean_stress", "gas, " + at + ": the total mean stress p (mean_stress_p_Pa) vs the kinetic pressure", mm.sample.stress.total().p(), p, 1e-12,
               "Pa", src + "; no contact, so no contact part", "round-off");
    c.absolute(id + ".links", "gas, " + at + ": contacts, bonds and wall contacts", static_cast<double>(mm.sample.network.contacts + mm.sample.network.bonds),
               0.0, 0.0, "-", "the discs are far apart: free flight", "a count: exact");
  }
}

}  // namespace

DEM2D_VALIDATION_CASE("micromechanics.kinetic_gas", "micromechanics", "A gas of free discs: the kinetic part of the stress is its kinetic pressure",
                      kinetic_gas);

}  // namespace dem2d::validation
