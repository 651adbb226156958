// Analytic cases 3 and 4 of the solver-core issue.
//
// 3. A solid disc (I = m r^2 / 2) released on an incline of angle theta under gravity g:
//    rolls without slip when tan(theta) < 3 mu, with a = (2/3) g sin(theta) and alpha = a / r;
//    slides when tan(theta) > 3 mu, with a = g (sin(theta) - mu cos(theta)), alpha = 2 mu g cos(theta) / r.
// 4. A disc glued to a load-carrying wall and dragged at speed v along a fixed floor under normal
//    load N: the tangential spring loads to mu N / kt, then slides; the sliding work of Eq. 2-3 is
//    W = mu N s with s = v t - mu N / kt the sliding (plastic) displacement, and W = 0 before that.
#include <cmath>

#include "harness/validation_case.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

void incline(CaseContext& c) {
  const double g = 9.81;
  struct Run { const char* name; double theta_deg, mu; bool rolls; };
  std::vector<std::vector<double>> rows;
  for (const Run run : {Run{"rolling", 20.0, 0.4, true}, Run{"sliding", 60.0, 0.2, false}}) {
    Scene s = load_validation_scene("analytic/scenes/disc_on_incline.toml");
    const double th = run.theta_deg * M_PI / 180.0;
    linear_law(s.settings.disc_law).mu = run.mu;
    Wall& w = s.walls[0];
    w.nx = -std::sin(th);
    w.ny = std::cos(th);
    w.law = s.settings.disc_law;
    const double r = s.discs[0].radius;
    const double m = s.density * M_PI * r * r * s.settings.thickness;
    const double delta_static = m * g * std::cos(th) / linear_law(s.settings.disc_law).kn;
    s.discs[0].x = (r - delta_static) * w.nx;
    s.discs[0].y = (r - delta_static) * w.ny;
    Simulation sim = build_simulation(s);
    // downhill direction t = (-ny, nx) of the wall normal; slip = v.t - omega r
    const double tx = -w.ny, ty = w.nx;
    const double t1 = 0.005, t2 = s.duration;
    double u1 = 0, w1 = 0;
    while (sim.time() < t1 - 0.5 * s.settings.dt) sim.step();
    sim.observe();
    u1 = sim.vx_now(0) * tx + sim.vy_now(0) * ty;
    w1 = sim.omega_now(0);
    const double time1 = sim.time();
    long k = 0;
    while (sim.time() < t2 - 0.5 * s.settings.dt) {
      sim.step();
      if (++k % 200 == 0) {
        sim.observe();
        rows.push_back({run.rolls ? 0.0 : 1.0, sim.time(), sim.vx_now(0) * tx + sim.vy_now(0) * ty, sim.omega_now(0) * r});
      }
    }
    sim.observe();
    const double dt = sim.time() - time1;
    const double a = (sim.vx_now(0) * tx + sim.vy_now(0) * ty - u1) / dt;
    const double alpha = (sim.omega_now(0) - w1) / dt;
    const double a_ref = run.rolls ? (2.0 / 3.0) * g * std::sin(th) : g * (std::sin(th) - run.mu * std::cos(th));
    const double alpha_ref = run.rolls ? a_ref / r : 2.0 * run.mu * g * std::cos(th) / r;
    const std::string src = run.rolls ? "closed form, rolling without slip: a = (2/3) g sin(theta), alpha = a/r (tan theta < 3 mu)"
                                      : "closed form, sliding: a = g (sin theta - mu cos theta), alpha = 2 mu g cos(theta)/r (tan theta > 3 mu)";
    const std::string tol = "issue 'solver core' case 3: within 0.5 %";
    c.relative(std::string(run.name) + ".acceleration", std::string("downhill acceleration, ") + run.name, a, a_ref, 5e-3, "m/s^2", src, tol);
    c.relative(std::string(run.name) + ".angular_acceleration", std::string("angular acceleration, ") + run.name, alpha, alpha_ref, 5e-3, "rad/s^2", src, tol);
  }
  c.write_csv("incline.csv", "sliding,t_s,downhill_velocity_m_s,rim_speed_m_s", rows);
  c.figure("incline", "Disc on an incline: rolling and sliding",
           "Downhill velocity (lines) and rim speed omega r (points) of a disc released at rest. At 20 degrees with mu = 0.4 "
           "(tan < 3 mu) the two coincide (rolling, a = 2/3 g sin); at 60 degrees with mu = 0.2 the disc slides and spins up "
           "more slowly than it translates. Dashed lines: the closed forms.",
           "reports/figures/incline.gp");
}

void drag_sliding_work(CaseContext& c) {
  Scene s = load_validation_scene("analytic/scenes/disc_dragged_on_wall.toml");
  Simulation sim = build_simulation(s);
  const double N = -s.walls[1].load_fy, mu = linear_law(s.walls[0].law).mu, kt = linear_law(s.walls[0].law).kt, v = s.walls[1].vx;
  const double t_onset = mu * N / (kt * v);
  double work_before_onset = 0;
  std::vector<std::vector<double>> rows;
  for (long k = 1; k <= s.steps; ++k) {
    sim.step();
    if (sim.time() < t_onset - s.settings.dt) work_before_onset = std::max(work_before_onset, sim.discs.sliding_work[0]);
    if (k % 500 == 0) rows.push_back({sim.walls[1].dx_total, sim.discs.sliding_work[0], mu * N * std::max(0.0, sim.walls[1].dx_total - mu * N / kt)});
  }
  sim.observe();
  const double s_slid = sim.walls[1].dx_total - mu * N / kt;
  const std::string tol = "issue 'solver core' case 4: 1e-9 relative";
  c.relative("sliding_work", "sliding work of the dragged disc (Eq. 2-3)", sim.discs.sliding_work[0], mu * N * s_slid, 1e-9, "J",
             "closed form: W = mu N s, s = v t - mu N / kt (the tangential spring holds mu N / kt)", tol);
  c.relative("sliding_work_ledger", "sliding work in the energy ledger (once per contact)", sim.ledger.sliding_work, mu * N * s_slid, 1e-9, "J",
             "closed form: W = mu N s (one contact: ledger = disc's W_i)", tol);
  c.absolute("friction_dissipation", "frictional dissipation of the energy audit (trapezoidal in the force)", sim.ledger.friction,
             mu * N * s_slid, 0.5 * mu * N * v * s.settings.dt, "J", "closed form: W = mu N s",
             "the trapezoidal booking differs from |ft| d_delta_s only in the step the slip starts: at most (mu N / 2) v dt "
             "(contact/linear_spring_law.hpp)");
  c.absolute("no_work_while_sticking", "sliding work before the spring reaches the Coulomb limit", work_before_onset, 0.0, 0.0, "J",
             "the contact sticks until kt v t = mu N (t = mu N / (kt v))", "exactly zero: work grows only while the contact slides");
  c.relative("normal_force", "normal force on the floor", -sim.walls[0].fy, N, 1e-9, "N", "static balance of the load-carrying wall", tol);
  c.write_csv("drag.csv", "slider_displacement_m,sliding_work_J,mu_N_s_J", rows);
  c.figure("drag", "Sliding work of a dragged disc",
           "Sliding work W of a disc dragged along a floor under a constant normal load against mu N s (dashed): zero while "
           "the tangential spring loads, then growing with the sliding distance.",
           "reports/figures/drag.gp");
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.incline", "analytic", "Disc on an incline: rolling and sliding", incline);
DEM2D_VALIDATION_CASE("analytic.drag_sliding_work", "analytic", "Sliding work of a disc dragged along a wall", drag_sliding_work);

}  // namespace dem2d::validation
