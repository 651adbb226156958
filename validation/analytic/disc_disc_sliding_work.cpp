// Sliding work of disc-disc contacts on both discs (Eq. 2; issue 31: the only closed-form sliding-work case
// dragged a disc on a wall, so a defect in the bookkeeping of disc-disc contacts passed every check).
//
// Disc B spins between disc A, glued to a fixed floor, and disc C, glued to a fixed lid, both pressing on it
// with the overlap delta (validation/analytic/scenes/spinning_disc_between_discs.toml; no gravity, no
// dashpots). The centre distance d = 2 r - delta never changes (B does not translate: the two contacts'
// forces cancel), so the normal force is fn = kn delta and the contact point (midway in the overlap,
// contact/pair_kinematics.hpp) has the lever arm a = d / 2. Both contacts slide from the first step
// (a omega dt > mu fn / kt); each contact's tangential spring then holds mu fn / kt and its contact point has
// slipped by a theta_B, so each contact's sliding work is
//   W_c = mu fn (a theta_B - mu fn / kt),
// and Eq. 2 gives every disc the work of each contact it is in: W_A = W_C = W_c, W_B = 2 W_c; the run's
// sliding work (once per contact) is 2 W_c. The spin runs down at alpha = -2 a mu fn / I_B, I = m r^2 / 2.
// Tolerance: round-off (constant fn and arm: the sum of Eq. 2's increments a omega dt is exactly a theta_B).
#include <cmath>

#include "harness/validation_case.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

void disc_disc_sliding_work(CaseContext& c) {
  Scene s = load_validation_scene("analytic/scenes/spinning_disc_between_discs.toml");
  Simulation sim = build_simulation(s);
  const LinearSpringLaw& law = linear_law(s.settings.disc_law);
  const double r_a = s.discs[0].radius, r_b = s.discs[1].radius, d = s.discs[1].y - s.discs[0].y;
  const double fn = law.kn * (r_a + r_b - d), a = 0.5 * (d + r_b - r_a);
  const double theta0 = s.discs[1].theta;
  const long k1 = s.steps / 10;
  sim.advance(k1);
  sim.observe();
  const std::size_t B1 = static_cast<std::size_t>(sim.index_of_id()[1]);
  const double omega1 = sim.omega_now(B1), t1 = sim.time();
  sim.advance(s.steps - k1);
  sim.observe();
  const std::size_t iA = static_cast<std::size_t>(sim.index_of_id()[0]), iB = static_cast<std::size_t>(sim.index_of_id()[1]),
                    iC = static_cast<std::size_t>(sim.index_of_id()[2]);
  const double slip = a * (sim.discs.theta[iB] - theta0) - law.mu * fn / law.kt;
  const double W_c = law.mu * fn * slip;
  const std::string src = "closed form: W_c = mu fn (a theta_B - mu fn / kt), a = d/2, fn = kn (2 r - d), both contacts sliding";
  const std::string tol = "round-off: constant fn and arm, so the sum of Eq. 2's increments is exact (as issue 'solver core' case 4: 1e-9)";
  c.relative("spinning_disc", "sliding work of the spinning disc B, in two sliding contacts (Eq. 2)", sim.discs.sliding_work[iB], 2 * W_c,
             1e-9, "J", src + "; W_B = 2 W_c (B is in both contacts)", tol);
  c.relative("floor_disc", "sliding work of disc A (glued to the floor), the other disc of the lower contact", sim.discs.sliding_work[iA], W_c,
             1e-9, "J", src + "; W_A = W_c (both discs of a contact receive its increment)", tol);
  c.relative("lid_disc", "sliding work of disc C (glued to the lid), the other disc of the upper contact", sim.discs.sliding_work[iC], W_c,
             1e-9, "J", src + "; W_C = W_c (both discs of a contact receive its increment)", tol);
  c.relative("ledger", "sliding work of the run (once per contact)", sim.ledger.sliding_work, 2 * W_c, 1e-9, "J",
             src + "; two contacts", tol);
  const double I_b = 0.5 * sim.discs.mass[iB] * r_b * r_b;
  c.relative("spin_down", "angular acceleration of the spinning disc", (sim.omega_now(iB) - omega1) / (sim.time() - t1), -2.0 * a * law.mu * fn / I_b,
             1e-9, "rad/s^2", "closed form: I alpha = -2 a mu fn (two Coulomb forces at the lever arm a = d/2, I = m r^2 / 2)",
             "round-off: constant torque, the leapfrog integrates it exactly");
}

// The disc-wall twin (validation/analytic/scenes/spinning_disc_between_walls.toml): the disc spins between a
// fixed floor and a fixed lid at the overlap delta; each wall contact's arm is a = r - delta/2 (sim/wall_pass.cpp),
// so W_disc = 2 mu fn (a theta - mu fn / kt) and I alpha = -2 a mu fn.
void disc_wall_sliding(CaseContext& c) {
  Scene s = load_validation_scene("analytic/scenes/spinning_disc_between_walls.toml");
  Simulation sim = build_simulation(s);
  const LinearSpringLaw& law = linear_law(s.walls[0].law);
  const double r = s.discs[0].radius, delta = r - (s.discs[0].y - s.walls[0].oy);
  const double fn = law.kn * delta, a = r - 0.5 * delta;
  const long k1 = s.steps / 10;
  sim.advance(k1);
  sim.observe();
  const double omega1 = sim.omega_now(0), t1 = sim.time();
  sim.advance(s.steps - k1);
  sim.observe();
  const double W_c = law.mu * fn * (a * (sim.discs.theta[0] - s.discs[0].theta) - law.mu * fn / law.kt);
  const std::string tol = "round-off: constant fn and arm, so the sum of Eq. 2's increments is exact (as issue 'solver core' case 4: 1e-9)";
  c.relative("walls.spinning_disc", "sliding work of a disc spinning between two walls (Eq. 2, two wall contacts)", sim.discs.sliding_work[0],
             2 * W_c, 1e-9, "J", "closed form: W = 2 mu fn (a theta - mu fn / kt), a = r - delta/2, fn = kn delta", tol);
  c.relative("walls.spin_down", "angular acceleration of the disc spinning between two walls", (sim.omega_now(0) - omega1) / (sim.time() - t1),
             -2.0 * a * law.mu * fn / (0.5 * sim.discs.mass[0] * r * r), 1e-9, "rad/s^2",
             "closed form: I alpha = -2 a mu fn, a = r - delta/2 (the middle of the overlap), I = m r^2 / 2",
             "round-off: constant torque, the leapfrog integrates it exactly");
}

void sliding_work_cases(CaseContext& c) {
  disc_disc_sliding_work(c);
  disc_wall_sliding(c);
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.disc_disc_sliding_work", "analytic", "Sliding work of disc-disc contacts on both discs (Eq. 2), and of wall contacts",
                      sliding_work_cases);

}  // namespace dem2d::validation
