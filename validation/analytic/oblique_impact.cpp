// Analytic case 5 of the solver-core issue: oblique impacts in the gross-sliding regime
// (Chung & Ooi 2011, Granular Matter 13, 643-656, tests 6 and 7, transferred to 2D discs with the
// linear model; the closed forms are derived below).
//   Test 6 analogue: a disc with spin omega0 and normal speed v_n, no tangential speed, onto a flat
//   wall. If r omega0 >= 3 mu (1 + e) v_n the contact slides throughout; the tangential impulse is
//   mu J_n = mu m (1 + e) v_n, hence |v_t'| = mu (1 + e) v_n and r omega' = r omega0 - 2 mu (1 + e) v_n
//   (I = m r^2 / 2). With a no-tension normal force the identity is exact; undamped, e = 1.
//   Test 7 analogue: two equal discs head-on with spins +omega0 and -omega0: the contact points move
//   together (slip = -(omega1 + omega2) r = 0), so the spins and the tangential velocities are unchanged.
#include <cmath>

#include "harness/validation_case.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

void oblique_impact(CaseContext& c) {
  {
    Scene s = load_validation_scene("analytic/scenes/disc_onto_flat_wall.toml");
    const double vn = 0.2, mu = linear_law(s.settings.disc_law).mu, r = s.discs[0].radius, e = 1.0;
    const double omega0 = 5.0 * 3.0 * mu * (1 + e) * vn / r;  // five times the gross-sliding threshold
    s.discs[0].vy = -vn;
    s.discs[0].omega = omega0;
    const double m = s.density * M_PI * r * r * s.settings.thickness;
    set_time_step(s, M_PI * std::sqrt(m / linear_law(s.settings.disc_law).kn) / 100.0);  // 100 steps per contact
    Simulation sim = build_simulation(s);
    sim.advance(s.steps);
    sim.observe();
    const std::string src = "closed form, gross sliding throughout (Chung & Ooi 2011 test 6, disc: I = m r^2/2)";
    const std::string tol = "1e-3 relative at 100 steps per contact (analytic_benchmarks.md sec. 9, T3)";
    c.relative("spin_impact.tangential_velocity", "tangential rebound velocity |v_t'|", std::fabs(sim.vx_now(0)), mu * (1 + e) * vn, 1e-3, "m/s",
               src + ": |v_t'| = mu (1+e) v_n", tol);
    c.relative("spin_impact.spin", "rim speed after impact r omega'", sim.omega_now(0) * r, omega0 * r - 2 * mu * (1 + e) * vn, 1e-3, "m/s",
               src + ": r omega' = r omega0 - 2 mu (1+e) v_n", tol);
    c.relative("spin_impact.normal_rebound", "normal rebound velocity", sim.vy_now(0), e * vn, 1e-3, "m/s", src + ": e = 1 undamped", tol);
  }
  {
    Scene s = load_validation_scene("analytic/scenes/two_discs_head_on.toml");
    const double omega0 = 200.0;
    s.discs[0].omega = omega0;
    s.discs[1].omega = -omega0;
    Simulation sim = build_simulation(s);
    sim.advance(s.steps);
    sim.observe();
    const std::size_t a = static_cast<std::size_t>(sim.index_of_id()[0]), b = static_cast<std::size_t>(sim.index_of_id()[1]);
    const std::string src = "closed form: no slip at the contact, so no tangential force (Chung & Ooi 2011 test 7)";
    const std::string tol = "round-off: 1e-12 absolute (a null test)";
    c.absolute("opposite_spins.omega_a", "spin of disc A after impact", sim.omega_now(a), omega0, 1e-12 * omega0, "rad/s", src, tol);
    c.absolute("opposite_spins.omega_b", "spin of disc B after impact", sim.omega_now(b), -omega0, 1e-12 * omega0, "rad/s", src, tol);
    c.absolute("opposite_spins.tangential_velocity", "tangential velocity of disc A after impact", sim.vy_now(a), 0.0, 1e-12, "m/s", src, tol);
  }
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.oblique_impact", "analytic", "Oblique impacts in gross sliding (Chung & Ooi tests 6-7)", oblique_impact);

}  // namespace dem2d::validation
