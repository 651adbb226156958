#define BOOST_TEST_MODULE integrator
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/time_step.hpp"
#include "sim/simulation.hpp"

using namespace dem2d;
namespace tt = boost::test_tools;

namespace {

const double kRho = 2650, kThick = 1e-3;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Wall floor_wall(double kn, double kt, double mu, double zeta) {
  Wall w;
  w.name = "floor";
  w.shape = WallShape::flat;
  w.nx = 0;
  w.ny = 1;
  linear_law(w.law).kn = kn;
  linear_law(w.law).kt = kt;
  linear_law(w.law).mu = mu;
  linear_law(w.law).zeta_n = zeta;
  linear_law(w.law).zeta_t = zeta;
  return w;
}

// A busy scene: discs raining into a periodic strip onto a sawtooth floor, with friction and damping.
Simulation busy_scene(std::uint32_t seed) {
  Simulation sim;
  const double R = 1e-4, P = 1e-3;
  const int teeth = 6;
  sim.settings.periodic_width = teeth * P;
  sim.settings.gy = -9.81;
  linear_law(sim.settings.disc_law).kn = 1e4;
  linear_law(sim.settings.disc_law).kt = 8e3;
  linear_law(sim.settings.disc_law).mu = 0.4;
  linear_law(sim.settings.disc_law).zeta_n = 0.2;
  linear_law(sim.settings.disc_law).zeta_t = 0.2;
  sim.settings.skin = 0.3 * R;
  Wall w;
  w.name = "saw";
  w.shape = WallShape::sawtooth;
  w.ny = 1;
  w.period = P;
  w.height = 0.5 * P;
  w.teeth = teeth;
  w.law = sim.settings.disc_law;
  sim.walls.push_back(w);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int row = 0; row < 6; ++row)
    for (int c = 0; c < 20; ++c) {
      const double r = R * (0.7 + 0.3 * u(rng));
      const double x = (c + 0.5) * sim.settings.periodic_width / 20 + 0.1 * R * (u(rng) - 0.5);
      const std::size_t i = sim.discs.add(x, 0.7e-3 + row * 2.2 * R, r, kRho, kThick);
      sim.discs.vx[i] = 0.05 * (u(rng) - 0.5);
      sim.discs.vy[i] = -0.1 - 0.1 * u(rng);
      sim.discs.omega[i] = 10 * (u(rng) - 0.5);
    }
  const double m = sim.discs.mass[0];
  sim.settings.dt = 0.1 * contact_critical_step(1e4, 8e3, 0.2, 0.2, 1 / m, 1 / m);
  return sim;
}

void require_identical(const Simulation& a, const Simulation& b) {
  BOOST_REQUIRE_EQUAL(a.discs.size(), b.discs.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.discs.size(); ++i) {
    differ += !(a.discs.id[i] == b.discs.id[i] && same_bits(a.discs.x[i], b.discs.x[i]) &&
                same_bits(a.discs.y[i], b.discs.y[i]) && same_bits(a.discs.theta[i], b.discs.theta[i]) &&
                same_bits(a.discs.vx[i], b.discs.vx[i]) && same_bits(a.discs.vy[i], b.discs.vy[i]) &&
                same_bits(a.discs.omega[i], b.discs.omega[i]) && a.discs.x_image[i] == b.discs.x_image[i] &&
                same_bits(a.discs.sliding_work[i], b.discs.sliding_work[i]));
  }
  BOOST_TEST(differ == 0u);
  BOOST_TEST(a.step_count() == b.step_count());
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kinematics)

BOOST_AUTO_TEST_CASE(free_flight_is_exact) {
  Simulation sim;
  sim.settings.dt = 1e-5;
  sim.settings.skin = 5e-5;
  const double x0 = 1e-3, y0 = 2e-3, vx = 0.37, vy = -0.21, om = 3.0;
  sim.discs.add(x0, y0, 1e-4, kRho, kThick);
  sim.discs.vx[0] = vx;
  sim.discs.vy[0] = vy;
  sim.discs.omega[0] = om;
  sim.initialise();
  for (int n : {1, 10, 1000, 20000}) {
    sim.advance(n - sim.step_count());
    const double t = n * sim.settings.dt;
    BOOST_TEST(sim.discs.x[0] == x0 + vx * t, tt::tolerance(1e-12));
    BOOST_TEST(sim.discs.y[0] == y0 + vy * t, tt::tolerance(1e-12));
    BOOST_TEST(sim.discs.theta[0] == om * t, tt::tolerance(1e-12));
    BOOST_TEST(same_bits(sim.discs.vx[0], vx));  // no force: the velocity never changes
    BOOST_TEST(same_bits(sim.discs.vy[0], vy));
    sim.observe();
    BOOST_TEST(same_bits(sim.vx_now(0), vx));
    BOOST_TEST(sim.time() == t, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(free_flight_across_the_periodic_seam) {
  Simulation sim;
  const double W = 2e-3;
  sim.settings.dt = 1e-5;
  sim.settings.periodic_width = W;
  sim.settings.skin = 5e-5;
  const double x0 = 1.9e-3, vx = 0.5;
  sim.discs.add(x0, 1e-3, 1e-4, kRho, kThick);
  sim.discs.vx[0] = vx;
  sim.initialise();
  sim.advance(3000);  // travels 15 mm
  const double unwrapped = sim.discs.x[0] + sim.discs.x_image[0] * W;
  BOOST_TEST(unwrapped == x0 + vx * 3000 * 1e-5, tt::tolerance(1e-12));
  BOOST_TEST(sim.discs.x[0] >= 0.0);
  BOOST_TEST(sim.discs.x[0] < W);
  BOOST_TEST(sim.discs.x_image[0] == 8);  // 1.9 mm + 15 mm = 8 widths + 0.9 mm
}

BOOST_AUTO_TEST_CASE(constant_acceleration_is_exact_at_whole_steps) {
  Simulation sim;
  const double dt = 1e-4, gx = 1.5, gy = -9.81;
  sim.settings.dt = dt;
  sim.settings.gx = gx;
  sim.settings.gy = gy;
  sim.settings.skin = 5e-5;
  sim.settings.energy_check_interval = 0;
  const double x0 = 0.01, y0 = 1.0, vx0 = -0.2, vy0 = 3.0;
  sim.discs.add(x0, y0, 1e-4, kRho, kThick);
  sim.discs.vx[0] = vx0;
  sim.discs.vy[0] = vy0;
  sim.initialise();
  for (int n : {1, 2, 3, 10, 100, 1000, 5000}) {
    sim.advance(n - sim.step_count());
    const double t = n * dt;
    const double xe = x0 + vx0 * t + 0.5 * gx * t * t, ye = y0 + vy0 * t + 0.5 * gy * t * t;
    // round-off only: a few ulps of the coordinate per step
    BOOST_TEST(std::fabs(sim.discs.x[0] - xe) <= 1e-15 * n * 1.0);
    BOOST_TEST(std::fabs(sim.discs.y[0] - ye) <= 1e-15 * n * 1.0);
    sim.observe();
    BOOST_TEST(sim.vx_now(0) == vx0 + gx * t, tt::tolerance(1e-11));
    BOOST_TEST(sim.vy_now(0) == vy0 + gy * t, tt::tolerance(1e-11));
    // the stored velocity is the half-step one, v(t - dt/2)
    BOOST_TEST(std::fabs(sim.discs.vy[0] - (vy0 + gy * (t - 0.5 * dt))) < 1e-11);
  }
  // the ledger: kinetic - gravity work is constant (exact for constant acceleration)
  sim.observe();
  BOOST_TEST(std::fabs(sim.ledger.residual()) <= 1e-10 * sim.ledger.scale());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(energy)

// A disc on a flat floor under a body force, permanently in contact (its overlap oscillates between
// 0.05 and 1.95 times the static one, 0.2 R), undamped: K (leapfrog form) + elastic - work of the
// body force is an exact invariant of the scheme.
BOOST_AUTO_TEST_CASE(linear_spring_oscillator_conserves_energy) {
  for (double frac : {0.05, 0.3, 0.9}) {
    BOOST_TEST_CONTEXT("dt / dt_crit " << frac) {
      Simulation sim;
      const double R = 1e-3, kn = 1e3;
      sim.settings.skin = 0.5 * R;
      sim.settings.energy_check_interval = 0;
      // The floor sits at y = -R so that the centre oscillates about y ~ 0: the rounding of
      // y += v dt is then relative to the amplitude, not to R. The amplitude is made large (0.19 R)
      // because the overlap R - (y + R) is rounded relative to R at every step.
      Wall floor = floor_wall(kn, 0.8 * kn, 0.5, 0.0);
      floor.oy = -R;
      sim.walls.push_back(floor);
      sim.discs.add(0.0, 0.0, R, kRho, kThick);
      const double m = sim.discs.mass[0];
      const double de = 0.2 * R;  // static overlap
      const double g = de * kn / m;
      sim.settings.gy = -g;
      sim.discs.y[0] = -0.05 * de;
      const double e_osc = 0.5 * kn * (0.95 * de) * (0.95 * de);  // oscillation energy
      const double omega = std::sqrt(kn / m);
      sim.settings.dt = frac * critical_step(omega, 0.0);
      sim.initialise();
      double worst = 0, dmin = 1e300, dmax = -1e300;
      for (int block = 0; block < 100; ++block) {
        sim.advance(1000);
        sim.observe();
        const double invariant = sim.ledger.kinetic + sim.ledger.elastic - sim.ledger.external;
        worst = std::max(worst, std::fabs(invariant - sim.ledger.initial) / e_osc);
        const double delta = -sim.discs.y[0];
        dmin = std::min(dmin, delta);
        dmax = std::max(dmax, delta);
      }
      BOOST_TEST(sim.step_count() == 100000);
      BOOST_TEST(dmin > 0.0);  // never lost contact
      BOOST_TEST(dmax < 2 * de);
      BOOST_TEST(sim.ledger.friction == 0.0);
      BOOST_TEST(sim.ledger.viscous == 0.0);
      BOOST_TEST_MESSAGE("dt/dt_crit " << frac << ": worst relative energy error " << worst);
      BOOST_TEST(worst < 1e-12);
      BOOST_TEST(std::fabs(sim.ledger.residual()) < 1e-12 * e_osc);
      BOOST_TEST(!sim.blow_up().detected);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(reproducibility)

BOOST_AUTO_TEST_CASE(observing_never_changes_the_trajectory) {
  for (bool sort : {true, false}) {
    Simulation a = busy_scene(5), b = busy_scene(5);
    a.settings.sort_discs = b.settings.sort_discs = sort;
    a.initialise();
    b.initialise();
    const int steps = 20000;
    for (int n = 0; n < steps; ++n) {
      a.observe();
      a.step();
    }
    a.observe();
    BOOST_REQUIRE(b.advance(steps));
    BOOST_TEST(!a.blow_up().detected);
    BOOST_TEST(a.rebuilds() > 1);  // the discs moved enough to rebuild the list
    BOOST_TEST(a.rebuilds() == b.rebuilds());
    require_identical(a, b);
    b.observe();
    BOOST_TEST(same_bits(a.ledger.kinetic, b.ledger.kinetic));
    BOOST_TEST(same_bits(a.ledger.elastic, b.ledger.elastic));
    BOOST_TEST(same_bits(a.ledger.friction, b.ledger.friction));
    BOOST_TEST(same_bits(a.ledger.viscous, b.ledger.viscous));
    BOOST_TEST(same_bits(a.ledger.external, b.ledger.external));
    BOOST_TEST(a.ledger.friction > 0.0);  // the scene did exercise sliding
  }
}

BOOST_AUTO_TEST_CASE(observing_sometimes_never_changes_the_trajectory) {
  Simulation a = busy_scene(9), b = busy_scene(9);
  a.initialise();
  b.initialise();
  for (int n = 0; n < 15000; ++n) {
    if (n % 7 == 0 || n % 1000 == 3) a.observe();
    a.step();
  }
  BOOST_REQUIRE(b.advance(15000));
  a.advance(0);
  require_identical(a, b);
}

BOOST_AUTO_TEST_CASE(identical_runs_are_bit_identical) {
  Simulation a = busy_scene(17), b = busy_scene(17);
  a.initialise();
  b.initialise();
  BOOST_REQUIRE(a.advance(12000));
  BOOST_REQUIRE(b.advance(12000));
  require_identical(a, b);
  a.observe();
  b.observe();
  BOOST_TEST(same_bits(a.ledger.residual(), b.ledger.residual()));
  BOOST_TEST(same_bits(a.walls[0].fy, b.walls[0].fy));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(critical_step_formula)

BOOST_AUTO_TEST_CASE(undamped_is_two_over_omega) {
  for (double w : {1.0, 3.7, 1e5, 2.2e7}) BOOST_TEST(critical_step(w, 0.0) == 2.0 / w, tt::tolerance(1e-15));
  BOOST_TEST(std::isinf(critical_step(0.0, 0.3)));
}

BOOST_AUTO_TEST_CASE(damped_is_the_jury_bound) {
  for (double w : {1.0, 1e4})
    for (double z : {0.0, 0.05, 0.3, 0.7, 1.0})
      BOOST_TEST(critical_step(w, z) == 2.0 * (std::sqrt(1 + z * z) - z) / w, tt::tolerance(1e-14));
  // damping shortens the step
  BOOST_TEST(critical_step(1.0, 0.5) < critical_step(1.0, 0.1));
}

BOOST_AUTO_TEST_CASE(bound_is_where_the_scheme_loses_stability) {
  // roots of z^2 + (W^2 + 2 zeta W - 2) z + (1 - 2 zeta W), W = omega h
  auto spectral_radius = [](double W, double z) {
    const double b = W * W + 2 * z * W - 2, c = 1 - 2 * z * W;
    const std::complex<double> disc = std::sqrt(std::complex<double>(b * b - 4 * c));
    return std::max(std::abs((-b + disc) / 2.0), std::abs((-b - disc) / 2.0));
  };
  for (double z : {0.0, 0.1, 0.4, 0.9}) {
    const double Wc = critical_step(1.0, z);
    BOOST_TEST_CONTEXT("zeta " << z) {
      BOOST_TEST(spectral_radius(0.999 * Wc, z) <= 1.0 + 1e-12);
      BOOST_TEST(spectral_radius(1.001 * Wc, z) > 1.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(contact_step_uses_both_modes) {
  const double kn = 1e6, kt = 8e5, m = 1e-6;
  const double inv = 2 / m;
  const double expect = std::min(critical_step(std::sqrt(kn * inv), 0.1), critical_step(std::sqrt(3 * kt * inv), std::sqrt(3.0) * 0.2));
  BOOST_TEST(contact_critical_step(kn, kt, 0.1, 0.2, 1 / m, 1 / m) == expect, tt::tolerance(1e-14));
  // a wall: inverse mass zero on one side
  BOOST_TEST(contact_critical_step(kn, 0.0, 0.0, 0.0, 1 / m, 0.0) == 2 / std::sqrt(kn / m), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(simulated_oscillator_stable_below_the_bound) {
  // undamped disc on a floor: bounded just below dt_crit
  Simulation sim;
  const double R = 1e-3, kn = 1e3, g = 1000.0;
  sim.settings.gy = -g;
  sim.settings.skin = 0.5 * R;
  sim.settings.energy_check_interval = 0;
  sim.walls.push_back(floor_wall(kn, 0.0, 0.0, 0.0));
  sim.discs.add(0.0, R, R, kRho, kThick);
  const double m = sim.discs.mass[0], de = m * g / kn;
  sim.discs.y[0] = R - 0.5 * de;
  sim.settings.dt = 0.995 * critical_step(std::sqrt(kn / m), 0.0);
  sim.initialise();
  double dmax = 0;
  for (int n = 0; n < 20000; ++n) {
    sim.step();
    sim.advance(0);
    dmax = std::max(dmax, std::fabs(R - sim.discs.y[0] - de));
  }
  BOOST_TEST(dmax < 0.5 * de * 20);  // bounded (the leapfrog overshoot near the limit is finite)
}

BOOST_AUTO_TEST_SUITE_END()
