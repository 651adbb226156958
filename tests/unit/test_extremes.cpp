// Stability at the extremes (issue 6, section 2): each case states what must happen — the run finishes
// with bounded energy, or the scene is refused / the run stopped with a clear message.
#define BOOST_TEST_MODULE extremes
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numeric>

#include "extremes/extreme_scene.hpp"
#include "io/input_error.hpp"

using namespace dem2d;
using namespace dem2d::extremes;

namespace {

// Two equal discs of radius r approaching head-on (plus a tangential offset velocity vt each way),
// at a speed that gives a peak overlap of 1 % of r: v_rel = 0.01 r sqrt(k / m_eff) (undamped
// linear spring, m_eff = m / 2). They start 1 % of r apart; the run lasts the approach plus three
// contact durations pi sqrt(m_eff / k). dt_fraction 0.1.
Scene collision(const char* name, double k, double r, double mu, double zeta, double vt_ratio = 0.0) {
  const double m = 2650.0 * M_PI * r * r * 1e-3, meff = 0.5 * m;
  const double vrel = 0.01 * r * std::sqrt(k / meff), gap = 0.01 * r;
  const double duration = gap / vrel + 3 * M_PI * std::sqrt(meff / k);
  const std::string t = "[time]\ndt_fraction = 0.1\nduration_s = " + num(duration) + "\n" + material(k, mu, zeta) +
                        "[[disc]]\nx_m = 0.0\ny_m = 0.0\nradius_m = " + num(r) + "\nvx_m_s = " + num(0.5 * vrel) +
                        "\nvy_m_s = " + num(0.5 * vt_ratio * vrel) + "\n" + "[[disc]]\nx_m = " + num(2 * r + gap) +
                        "\ny_m = 0.0\nradius_m = " + num(r) + "\nvx_m_s = " + num(-0.5 * vrel) + "\nvy_m_s = " +
                        num(-0.5 * vt_ratio * vrel) + "\n";
  return scene_from_text(name, t);
}

// Expectation for every collision: it finishes, without a blow-up, with a finite state, the energy
// audit stays within 0.1 of the energy put in (the ledger integrates the dashpot with the half-step
// velocity, an O(zeta omega dt) error, omega dt about 0.15 here; a blow-up makes it grow without
// bound), and no energy is created: after the discs separate, kinetic + elastic <= initial.
void expect_clean_collision(const Scene& s, const Outcome& o) {
  BOOST_TEST_CONTEXT(s.file) {
    BOOST_TEST(!o.blew_up, o.what);
    BOOST_TEST(o.finite);
    BOOST_TEST(o.max_abs_residual <= 0.1);
    BOOST_TEST(o.final_mechanical <= o.initial * (1 + 1e-9));
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(stiffness_1e2_and_1e10) {
  for (const double k : {1e2, 1e10}) {
    const Scene s = collision(k < 1 ? "k" : (k < 1e5 ? "k_1e2" : "k_1e10"), k, 1.5e-4, 0.4, 0.0);
    const Outcome o = run_scene(s, 10);
    expect_clean_collision(s, o);
    // undamped: the energy comes back (restitution 1) to 1 %: the contact's start and end fall
    // between steps, an O(dt / t_contact) error with t_contact / dt of about 30 here
    BOOST_TEST(o.final_mechanical / o.initial == 1.0, boost::test_tools::tolerance(1e-2));
  }
}

BOOST_AUTO_TEST_CASE(radius_1e_6_and_1e_1) {
  for (const double r : {1e-6, 1e-1}) {
    const Scene s = collision(r < 1e-3 ? "r_1e-6" : "r_1e-1", 1.2e6, r, 0.4, 0.1);
    expect_clean_collision(s, run_scene(s, 10));
  }
}

BOOST_AUTO_TEST_CASE(friction_0_and_10) {
  // An oblique collision (tangential speed equal to the normal one).
  for (const double mu : {0.0, 10.0}) {
    const Scene s = collision(mu == 0 ? "mu_0" : "mu_10", 1.2e6, 1.5e-4, mu, 0.1, 1.0);
    Simulation sim = build_simulation(s);
    const Outcome o = run(sim, s.steps, 10);
    expect_clean_collision(s, o);
    if (mu == 0) {
      // no tangential force at all: the discs never spin and keep their tangential velocity exactly
      BOOST_TEST(sim.discs.omega[0] == 0.0);
      BOOST_TEST(sim.discs.omega[1] == 0.0);
      BOOST_TEST(sim.ledger.friction == 0.0);
      BOOST_TEST(sim.ledger.sliding_work == 0.0);
    } else {
      // mu = 10 never reaches Coulomb's limit while the discs press: no sliding work (Eq. 2), the
      // contact only sticks. When the normal force returns to zero the tangential spring still
      // holds energy, which the audit books as frictional dissipation (contact/linear_spring_law.hpp):
      // at most the peak stored tangential energy kt xi^2 / 2 <= (mu fn_max)^2 / (2 kt) -- here far
      // below it, a small fraction of the impact energy.
      BOOST_TEST(sim.ledger.sliding_work == 0.0);
      BOOST_TEST(sim.ledger.friction >= 0.0);
      BOOST_TEST(sim.ledger.friction < 0.05 * std::fabs(o.initial));
      BOOST_TEST(std::fabs(sim.discs.omega[0]) > 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(damping_ratio_0_and_1) {
  const Scene s0 = collision("zeta_0", 1.2e6, 1.5e-4, 0.4, 0.0);
  const Outcome o0 = run_scene(s0, 10);
  expect_clean_collision(s0, o0);
  BOOST_TEST(o0.final_mechanical / o0.initial == 1.0, boost::test_tools::tolerance(1e-2));  // as for the stiffness case
  const Scene s1 = collision("zeta_1", 1.2e6, 1.5e-4, 0.4, 1.0);
  const Outcome o1 = run_scene(s1, 10);
  expect_clean_collision(s1, o1);
  // critically damped dashpot with the no-tension clamp: most of the energy is dissipated; the
  // closed-form restitution of this law is checked by validation case analytic.damped_restitution,
  // here only that the energy left (e^2) is below 10 %
  BOOST_TEST(o1.final_mechanical / o1.initial < 0.1);
}

// A disc of radius r thrown at a fixed flat wall at speed v: undamped, the peak overlap is
// v sqrt(m / kn) (docs/design.md section 2.2). The refusal limit checks.max_overlap_fraction = 0.5 is
// reached at v_lim = 0.5 r sqrt(kn / m). Expectation: 0.9 v_lim finishes (the overlap stays below
// the limit: leapfrog at 0.1 dt_crit reproduces the peak to about 1 %), 1.1 v_lim is stopped as a
// blow-up naming the overlap and the wall (exit code 3 in dem2d run, tests/cli/test_blowup_exit_code.sh).
BOOST_AUTO_TEST_CASE(impact_speed_up_to_the_overlap_limit) {
  const double r = 1.5e-4, k = 1.2e6, m = 2650.0 * M_PI * r * r * 1e-3;
  const double v_lim = 0.5 * r * std::sqrt(k / m);
  for (const double factor : {0.5, 0.9, 1.1}) {
    const double duration = (0.01 * r) / (factor * v_lim) + 2 * M_PI * std::sqrt(m / k);
    const std::string t = "[time]\ndt_fraction = 0.1\nduration_s = " + num(duration) + "\n" + material(k, 0.4, 0.0) +
                          "[[disc]]\nx_m = 0.0\ny_m = " + num(1.01 * r) + "\nradius_m = " + num(r) + "\nvy_m_s = " +
                          num(-factor * v_lim) + "\n[[wall]]\nname = \"floor\"\npoint_m = [0.0, 0.0]\nnormal = [0.0, 1.0]\n";
    const Scene s = scene_from_text("impact_" + std::to_string(static_cast<int>(100 * factor)), t);
    Simulation sim = build_simulation(s);
    double min_y = INFINITY;
    for (long n = 0; n < s.steps && sim.advance(1); ++n) min_y = std::min(min_y, sim.discs.y[0]);
    BOOST_TEST_CONTEXT("v = " << factor << " v_lim") {
      if (factor < 1) {
        BOOST_TEST(!sim.blow_up().detected, sim.blow_up().what);
        BOOST_TEST((r - min_y) / r == factor * 0.5, boost::test_tools::tolerance(0.02));  // peak overlap
      } else {
        BOOST_TEST(sim.blow_up().detected);
        BOOST_TEST(sim.blow_up().what.find("overlap above 0.5") != std::string::npos, sim.blow_up().what);
        BOOST_TEST(sim.blow_up().what.find("a wall") != std::string::npos, sim.blow_up().what);
      }
    }
  }
}

// A disc resting exactly on a tooth tip of a sawtooth floor (centre straight above the tip, touching
// it), under gravity, damping 0.3. The tip is a convex vertex whose contact normal is vertical here:
// expectation: it finishes, finite, the disc stays above the tip (|x - x_tip| below 1e-9 m over the
// run: the equilibrium is unstable, but a round-off perturbation grows only as e^{t sqrt(g / r)},
// a factor 1.3 in 1 ms) and it does not sink into the tooth (overlap below m g / kn x 2).
BOOST_AUTO_TEST_CASE(disc_exactly_on_a_sawtooth_tip) {
  const double P = 1e-3, alpha = 30.0, H = 0.5 * P * std::tan(alpha * M_PI / 180), r = 1.5e-4, x_tip = 0.5 * P;
  const std::string t = "[time]\ndt_fraction = 0.1\nduration_s = 1e-3\n[domain]\nperiodic_width_m = 2e-3\ngravity_m_s2 = [0.0, -9.81]\n" +
                        material(1.2e6, 0.4, 0.3) + "[[disc]]\nx_m = " + num(x_tip) + "\ny_m = " + num(H + r) +
                        "\nradius_m = " + num(r) + "\n[[wall]]\nname = \"floor\"\nshape = \"sawtooth\"\nbase_y_m = 0.0\n" +
                        "tooth_period_m = 1e-3\nface_angle_deg = 30.0\n";
  const Scene s = scene_from_text("sawtooth_tip", t);
  Simulation sim = build_simulation(s);
  const Outcome o = run(sim, s.steps, 100);
  const double m = 2650.0 * M_PI * r * r * 1e-3;
  BOOST_TEST(!o.blew_up, o.what);
  BOOST_TEST(o.finite);
  BOOST_TEST(std::fabs(sim.discs.x[0] - x_tip) < 1e-9);
  BOOST_TEST(H + r - sim.discs.y[0] < 2 * m * 9.81 / 1.2e6);
  BOOST_TEST(H + r - sim.discs.y[0] > 0.0);  // it does press on the tip
}

// Discs exactly at the periodic seam: x = 0 moving left, and x just below W (the largest double
// below W) moving right. Expectation: they cross the seam, stay in [0, W) and the unwrapped position
// x + x_image W is x0 + v t to round-off (no wall, no contact: a free flight; the drift sums about
// 1e4 increments, each rounded to ulp(W) = 8.7e-19 m, so 1e-13 m bounds it).
BOOST_AUTO_TEST_CASE(disc_exactly_at_the_periodic_seam) {
  const double W = 5e-3, below = std::nextafter(W, 0.0);
  const std::string t = "[time]\ndt_fraction = 0.1\nduration_s = 1e-4\n[domain]\nperiodic_width_m = " + num(W) + "\n" +
                        material(1.2e6, 0.4, 0.1) + "[[disc]]\nx_m = 0.0\ny_m = 0.0\nradius_m = 1.5e-4\nvx_m_s = -1.0\n" +
                        "[[disc]]\nx_m = " + num(below) + "\ny_m = 1e-3\nradius_m = 1.5e-4\nvx_m_s = 1.0\n";
  const Scene s = scene_from_text("seam", t);
  Simulation sim = build_simulation(s);
  const Outcome o = run(sim, s.steps, 1);
  BOOST_TEST(!o.blew_up, o.what);
  BOOST_TEST(o.finite);
  const auto& idx = sim.index_of_id();
  const double x0[2] = {0.0, below}, v[2] = {-1.0, 1.0};
  for (int id = 0; id < 2; ++id) {
    const std::size_t i = static_cast<std::size_t>(idx[static_cast<std::size_t>(id)]);
    BOOST_TEST(sim.discs.x[i] >= 0.0);
    BOOST_TEST(sim.discs.x[i] < W);
    const double unwrapped = sim.discs.x[i] + sim.discs.x_image[i] * W;
    BOOST_TEST(std::fabs(unwrapped - (x0[id] + v[id] * sim.time())) < 1e-13);
  }
}

// Two discs with coincident centres are refused (exit code 2 in dem2d run) with a message naming
// both discs: in the plane, and through the periodic seam (x = 0 and x just below W are the same point).
BOOST_AUTO_TEST_CASE(coincident_centres_refused) {
  const double W = 5e-3;
  const std::string head = "[time]\ndt_fraction = 0.1\nduration_s = 1e-4\n" + material(1.2e6, 0.4, 0.1);
  const std::string in_plane = head + "[[disc]]\nx_m = 1e-3\ny_m = 0.0\nradius_m = 1.5e-4\n[[disc]]\nx_m = 1e-3\ny_m = 0.0\nradius_m = 1e-4\n";
  const std::string seam = head + "[domain]\nperiodic_width_m = " + num(W) + "\n[[disc]]\nx_m = 0.0\ny_m = 0.0\nradius_m = 1.5e-4\n" +
                           "[[disc]]\nx_m = " + num(std::nextafter(W, 0.0)) + "\ny_m = 0.0\nradius_m = 1.5e-4\n";
  for (const auto& [name, text] : {std::pair{"coincident_plane", in_plane}, std::pair{"coincident_seam", seam}}) {
    BOOST_TEST_CONTEXT(name) {
      bool refused = false;
      try {
        scene_from_text(name, text);
      } catch (const InputError& e) {
        refused = true;
        const std::string m = e.what();
        BOOST_TEST((m.find("discs 0 and 1 have coincident centres") != std::string::npos ||
                    m.find("discs 1 and 0 have coincident centres") != std::string::npos), m);
      }
      BOOST_TEST(refused);
    }
  }
}

// Every disc of every cluster breaks in the same step: four clusters (C3, C4, C5A, C7A) spinning at
// 2000 rad/s in a periodic box, with the overstress criterion at 1e-12 N of bond tension. A rigid
// rotation stretches every bond (a chord |d + omega x d dt| > |d|), so every bond is in tension at
// the first step and every disc breaks at once. Expectation: no cluster left, no bond left, one
// break event per disc, all in one step; mass and disc count unchanged; momentum unchanged to
// round-off (no wall); every number finite.
BOOST_AUTO_TEST_CASE(every_disc_of_every_cluster_breaks_in_one_step) {
  std::string t = "[time]\ndt_fraction = 0.1\nduration_s = 2e-6\n[domain]\nperiodic_width_m = 4e-3\n" + material(1.2e6, 0.4, 0.1) +
                  "[damage]\nmax_bond_tension_N = 1e-12\ndeclustering = \"rigidity\"\n";
  const char* types[] = {"C3", "C4", "C5A", "C7A"};
  for (int k = 0; k < 4; ++k)
    t += std::string("[[cluster]]\ntype = \"") + types[k] + "\"\nx_m = " + num(0.5e-3 + k * 1e-3) +
         "\ny_m = 0.0\nomega_rad_s = 2000.0\nvx_m_s = 0.1\n";
  const Scene s = scene_from_text("all_break", t);
  Simulation sim = build_simulation(s);
  const std::size_t n = sim.discs.size();
  const double mass0 = std::accumulate(sim.discs.mass.begin(), sim.discs.mass.end(), 0.0);
  double px0 = 0, py0 = 0;
  sim.observe();
  for (std::size_t i = 0; i < n; ++i) px0 += sim.discs.mass[i] * sim.vx_now(i), py0 += sim.discs.mass[i] * sim.vy_now(i);
  const Outcome o = run(sim, s.steps, 1);
  BOOST_TEST(!o.blew_up, o.what);
  BOOST_TEST(o.finite);
  BOOST_TEST(sim.clusters.alive_count() == 0u);
  BOOST_TEST(sim.bonds.size() == 0u);
  BOOST_TEST(sim.break_events.size() == n);
  for (const BreakEvent& e : sim.break_events) BOOST_TEST(e.step == sim.break_events.front().step);
  BOOST_TEST(sim.discs.size() == n);
  BOOST_TEST(std::accumulate(sim.discs.mass.begin(), sim.discs.mass.end(), 0.0) == mass0);
  double px = 0, py = 0;
  for (std::size_t i = 0; i < n; ++i) px += sim.discs.mass[i] * sim.vx_now(i), py += sim.discs.mass[i] * sim.vy_now(i);
  BOOST_TEST(std::fabs(px - px0) <= 1e-12 * std::fabs(px0));
  BOOST_TEST(std::fabs(py - py0) <= 1e-12 * std::fabs(px0));
}
