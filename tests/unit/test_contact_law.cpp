#define BOOST_TEST_MODULE contact_law
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "contact/contact_laws.hpp"
#include "io/input_error.hpp"
#include "io/toml_reader.hpp"

using namespace dem2d;
namespace tt = boost::test_tools;

namespace {
LinearSpringLaw law_of(double kn, double kt, double mu) {
  LinearSpringLaw l;
  l.kn = kn;
  l.kt = kt;
  l.mu = mu;
  return l;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(normal)

BOOST_AUTO_TEST_CASE(loading_is_linear_spring) {
  const LinearSpringLaw law = law_of(1.2e6, 1e6, 0.4);
  for (double delta : {1e-9, 1e-7, 3.3e-6, 1e-4}) {
    double xi = 0;
    const ContactForce f = law.force_with_dashpots(delta, 0.0, 0.0, 1e-7, 50.0, 20.0, xi);
    BOOST_TEST(f.fn == law.kn * delta, tt::tolerance(1e-12));
    BOOST_TEST(f.ft == 0.0);
    BOOST_TEST(f.viscous_work == 0.0);
    BOOST_TEST(f.friction_work == 0.0);
    BOOST_TEST(xi == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(loading_with_damping_adds_dashpot) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  double xi = 0;
  const double delta = 2e-6, ddot = 0.3, cn = 4.0, dt = 1e-7;
  const ContactForce f = law.force_with_dashpots(delta, ddot, 0.0, dt, cn, 0.0, xi);
  BOOST_TEST(f.fn == law.kn * delta + cn * ddot, tt::tolerance(1e-12));
  BOOST_TEST(f.viscous_work == cn * ddot * ddot * dt, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(unloading_with_damping_reduces_force) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  double xi = 0;
  const double delta = 2e-6, ddot = -0.1, cn = 4.0, dt = 1e-7;  // kn delta = 2 N, cn ddot = -0.4 N
  const ContactForce f = law.force_with_dashpots(delta, ddot, 0.0, dt, cn, 0.0, xi);
  BOOST_TEST(f.fn == law.kn * delta + cn * ddot, tt::tolerance(1e-12));
  BOOST_TEST(f.fn < law.kn * delta);
  BOOST_TEST(f.fn > 0.0);
  BOOST_TEST(f.viscous_work == cn * ddot * ddot * dt, tt::tolerance(1e-12));
  BOOST_TEST(f.viscous_work >= 0.0);
}

BOOST_AUTO_TEST_CASE(no_tension_clamp) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  // A fast-separating contact with a strong dashpot: kn delta + cn ddot is very negative.
  for (double cn : {10.0, 1e3, 1e6}) {
    for (double ddot : {-0.01, -1.0, -100.0}) {
      double xi = 0;
      const double delta = 1e-6, dt = 1e-7;
      if (law.kn * delta + cn * ddot >= 0) continue;
      const ContactForce f = law.force_with_dashpots(delta, ddot, 0.0, dt, cn, 5.0, xi);
      BOOST_TEST(f.fn == 0.0);  // exactly zero, never negative
      BOOST_TEST(!std::signbit(f.fn));
      BOOST_TEST(f.viscous_work >= 0.0);
      // the dashpot removes exactly the stored spring work it cancels: -kn delta ddot dt
      BOOST_TEST(f.viscous_work == -law.kn * delta * ddot * dt, tt::tolerance(1e-12));
      // no normal force -> no friction capacity
      BOOST_TEST(f.ft == 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(no_tension_with_tangential_motion_gives_zero_ft) {
  const LinearSpringLaw law = law_of(1e6, 8e5, 0.5);
  double xi = 3e-7;
  const ContactForce f = law.force_with_dashpots(1e-6, -10.0, 0.2, 1e-7, 1e3, 5.0, xi);
  BOOST_TEST(f.fn == 0.0);
  BOOST_TEST(f.ft == 0.0);
  BOOST_TEST(f.friction_work == 0.0);  // mu * 0 * slip
  // the audit books the stored tangential spring as dissipated: (0 + kt xi_old) / 2 * slip
  BOOST_TEST(f.friction_dissipation == 0.5 * law.kt * 3e-7 * (3e-7 + 0.2 * 1e-7), tt::tolerance(1e-12));
  BOOST_TEST(f.viscous_work >= 0.0);
}

BOOST_AUTO_TEST_CASE(viscous_work_non_negative_sweep) {
  const LinearSpringLaw law = law_of(2e6, 1.5e6, 0.3);
  for (double ddot : {-5.0, -0.5, -0.01, 0.0, 0.01, 0.5, 5.0})
    for (double vt : {-2.0, -0.01, 0.0, 0.01, 2.0})
      for (double cn : {0.0, 1.0, 100.0})
        for (double ct : {0.0, 1.0, 100.0}) {
          double xi = 1e-8;
          const ContactForce f = law.force_with_dashpots(1e-6, ddot, vt, 1e-7, cn, ct, xi);
          BOOST_TEST(f.fn >= 0.0);
          BOOST_TEST(f.viscous_work >= 0.0);
          BOOST_TEST(f.friction_work >= 0.0);
          BOOST_TEST(std::fabs(f.ft) <= law.mu * f.fn * (1 + 1e-15));
        }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(tangential)

BOOST_AUTO_TEST_CASE(sticking_accumulates_history) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  const double delta = 1e-5, dt = 1e-7, vt = 0.01;  // fn = 10 N, limit 5 N
  double xi = 0;
  double xi_expected = 0;
  for (int n = 0; n < 20; ++n) {
    const ContactForce f = law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, 0.0, xi);
    xi_expected += vt * dt;
    BOOST_TEST(xi == xi_expected, tt::tolerance(1e-12));
    BOOST_TEST(std::fabs(f.ft) <= law.mu * f.fn);
    BOOST_TEST(f.ft == -law.kt * xi, tt::tolerance(1e-12));
    BOOST_TEST(f.friction_work == 0.0);  // no sliding work while sticking
  }
  BOOST_TEST(xi == 20 * vt * dt, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(sticking_with_dashpot) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  const double delta = 1e-5, dt = 1e-7, vt = 0.02, ct = 3.0;
  double xi = 1e-7;
  const ContactForce f = law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, ct, xi);
  BOOST_TEST(xi == 1e-7 + vt * dt, tt::tolerance(1e-12));
  BOOST_TEST(f.ft == -law.kt * xi - ct * vt, tt::tolerance(1e-12));
  BOOST_TEST(f.friction_work == 0.0);
  BOOST_TEST(f.viscous_work == ct * vt * vt * dt, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(sticking_dashpot_clipped_to_coulomb) {
  // spring within the limit, spring + dashpot above it: clipped, no friction work, dissipative
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  const double delta = 1e-5, dt = 1e-7, vt = 1.0, ct = 100.0;  // limit 5 N; spring ~ -0.1 N; dashpot -100 N
  double xi = 0;
  const ContactForce f = law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, ct, xi);
  BOOST_TEST(f.ft == -law.mu * f.fn, tt::tolerance(1e-12));
  BOOST_TEST(xi == vt * dt, tt::tolerance(1e-12));  // not reset: the spring itself is within the limit
  BOOST_TEST(f.friction_work == 0.0);
  BOOST_TEST(f.viscous_work >= 0.0);
}

BOOST_AUTO_TEST_CASE(sliding_positive) {
  const LinearSpringLaw law = law_of(1e6, 8e5, 0.4);
  const double delta = 1e-5, dt = 1e-6, vt = 0.5;  // fn = 10 N, limit 4 N; kt * trial xi = 4.4 N
  double xi = 5e-6;
  const double xi_trial = xi + vt * dt;
  BOOST_REQUIRE(law.kt * xi_trial > law.mu * law.kn * delta);
  const ContactForce f = law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, 7.0, xi);
  const double limit = law.mu * f.fn;
  BOOST_TEST(f.fn == law.kn * delta, tt::tolerance(1e-12));
  BOOST_TEST(std::fabs(f.ft) == limit, tt::tolerance(1e-12));
  BOOST_TEST(f.ft < 0.0);  // opposes the positive tangential displacement
  BOOST_TEST(xi == limit / law.kt, tt::tolerance(1e-12));
  BOOST_TEST(f.friction_work == limit * std::fabs(xi_trial - limit / law.kt), tt::tolerance(1e-12));
  BOOST_TEST(f.friction_work > 0.0);
  BOOST_TEST(f.viscous_work == 0.0);  // the tangential dashpot is off while sliding; no normal rate
}

BOOST_AUTO_TEST_CASE(sliding_negative) {
  const LinearSpringLaw law = law_of(1e6, 8e5, 0.4);
  const double delta = 1e-5, dt = 1e-6, vt = -2.0;  // kt * trial xi = -5.6 N, limit 4 N
  double xi = -5e-6;
  const double xi_trial = xi + vt * dt;
  const ContactForce f = law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, 0.0, xi);
  const double limit = law.mu * f.fn;
  BOOST_TEST(f.ft == limit, tt::tolerance(1e-12));  // positive: opposes the negative displacement
  BOOST_TEST(xi == -limit / law.kt, tt::tolerance(1e-12));
  BOOST_TEST(f.friction_work == limit * std::fabs(xi_trial - (-limit / law.kt)), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(continued_sliding_work_is_mu_fn_times_slip) {
  // Once at the limit, each further step slides by |vt| dt: dW = mu fn |vt| dt.
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.3);
  const double delta = 1e-5, dt = 1e-7, vt = 0.7;
  double xi = 0;
  double total = 0;
  for (int n = 0; n < 200; ++n) total += law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, 0.0, xi).friction_work;
  const double limit = law.mu * law.kn * delta;
  BOOST_TEST(xi == limit / law.kt, tt::tolerance(1e-12));
  // total slip = total tangential displacement - the elastic part stored in the spring
  BOOST_TEST(total == limit * (200 * vt * dt - limit / law.kt), tt::tolerance(1e-9));
  const ContactForce f = law.force_with_dashpots(delta, 0.0, vt, dt, 0.0, 0.0, xi);
  BOOST_TEST(f.friction_work == limit * vt * dt, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(sign_convention_ft_opposes_displacement) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.5);
  for (double vt : {-0.1, 0.1}) {
    double xi = 0;
    const ContactForce f = law.force_with_dashpots(1e-5, 0.0, vt, 1e-7, 0.0, 0.0, xi);
    BOOST_TEST(f.ft * xi < 0.0);
    BOOST_TEST(f.ft * vt < 0.0);
  }
  // reversing the motion unloads the spring
  double xi = 2e-7;
  const ContactForce f = law.force_with_dashpots(1e-5, 0.0, -0.5, 1e-7, 0.0, 0.0, xi);
  BOOST_TEST(xi == 2e-7 - 0.5e-7, tt::tolerance(1e-12));
  BOOST_TEST(f.ft < 0.0);
}

BOOST_AUTO_TEST_CASE(mu_zero_is_frictionless) {
  const LinearSpringLaw law = law_of(1e6, 1e6, 0.0);
  for (double vt : {-1.0, 0.0, 1e-3, 1.0}) {
    double xi = 0;
    const ContactForce f = law.force_with_dashpots(1e-5, 0.0, vt, 1e-7, 0.0, 10.0, xi);
    BOOST_TEST(f.ft == 0.0);
    BOOST_TEST(xi == 0.0);
    BOOST_TEST(f.friction_work == 0.0);
    BOOST_TEST(f.fn == law.kn * 1e-5, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(elastic_energy_and_dashpot_helpers) {
  const LinearSpringLaw law = law_of(2e6, 1e6, 0.3);
  BOOST_TEST(law.elastic_energy(1e-5, 2e-6) == 0.5 * 2e6 * 1e-10 + 0.5 * 1e6 * 4e-12, tt::tolerance(1e-12));
  BOOST_TEST(dashpot(0.2, 1e6, 1e-3) == 2 * 0.2 * std::sqrt(1e3), tt::tolerance(1e-12));
  BOOST_TEST(dashpot(0.0, 1e6, 1e-3) == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

// The registry (contact/contact_laws.hpp): a scene names its law with contact_law; the law reads
// its own keys; a wall's table falls back on the material's law.
BOOST_AUTO_TEST_SUITE(registry)

namespace {
ContactLaw read_table(const std::string& toml_text, const std::string& table, const ContactLaw* fallback) {
  const toml::value root = parse_toml(toml_text, "scene.toml");
  TomlTable t(toml::find(root, table), table, "scene.toml");
  ContactLaw law = read_contact_law(t, fallback);
  t.finish();
  return law;
}
const std::string kMaterial = "[material]\nkn_N_m = 2e6\nkt_N_m = 1.5e6\nfriction = 0.3\ndamping_ratio = 0.1\n";
}  // namespace

BOOST_AUTO_TEST_CASE(the_linear_law_is_registered_and_the_default) {
  BOOST_TEST(contact_law_names() == std::vector<std::string>{"linear"}, tt::per_element());
  const ContactLaw law = read_table(kMaterial, "material", nullptr);
  BOOST_TEST(contact_law_name(law) == "linear");
  const LinearSpringLaw& l = linear_law(law);
  BOOST_TEST(l.kn == 2e6);
  BOOST_TEST(l.kt == 1.5e6);
  BOOST_TEST(l.mu == 0.3);
  BOOST_TEST(l.zeta_n == 0.1);
  BOOST_TEST(l.zeta_t == 0.1);  // tangential_damping_ratio defaults to damping_ratio
  BOOST_TEST(contact_law_name(read_table(kMaterial + "contact_law = \"linear\"\n", "material", nullptr)) == "linear");
}

BOOST_AUTO_TEST_CASE(an_unknown_law_is_refused_by_name) {
  try {
    read_table(kMaterial + "contact_law = \"hertz\"\n", "material", nullptr);
    BOOST_FAIL("an unknown contact law was accepted");
  } catch (const InputError& e) {
    BOOST_TEST(e.key() == "material.contact_law");
    BOOST_TEST(e.line() == 6);
    BOOST_TEST(e.why().find("\"linear\"") != std::string::npos);  // the registered names are listed
  }
}

BOOST_AUTO_TEST_CASE(a_missing_parameter_is_refused_without_a_fallback) {
  try {
    read_table("[material]\nkn_N_m = 2e6\nfriction = 0.3\ndamping_ratio = 0.1\n", "material", nullptr);
    BOOST_FAIL("a law without kt_N_m was accepted");
  } catch (const InputError& e) {
    BOOST_TEST(e.key().find("kt_N_m") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(a_wall_keeps_the_material_values_it_does_not_give) {
  const ContactLaw material = read_table(kMaterial + "tangential_damping_ratio = 0.4\n", "material", nullptr);
  const ContactLaw wall = read_table("[wall]\nkt_N_m = 9e5\n", "wall", &material);
  const LinearSpringLaw& w = linear_law(wall);
  BOOST_TEST(w.kn == 2e6);
  BOOST_TEST(w.kt == 9e5);
  BOOST_TEST(w.mu == 0.3);
  BOOST_TEST(w.zeta_n == 0.1);
  BOOST_TEST(w.zeta_t == 0.4);
  // a damping_ratio of the wall's own sets both of its ratios
  BOOST_TEST(linear_law(read_table("[wall]\ndamping_ratio = 0.2\n", "wall", &material)).zeta_t == 0.2);
}

BOOST_AUTO_TEST_CASE(the_pass_form_is_the_law_with_its_dashpots) {
  // force(pass, ..., sqrt(m_eff)) is force_with_dashpots with c = (2 zeta sqrt(k)) sqrt(m_eff): the
  // same operations, so the two agree to the last bit
  LinearSpringLaw law = law_of(1.2e6, 1e6, 0.4);
  law.zeta_n = 0.1;
  law.zeta_t = 0.05;
  const double ms = std::sqrt(2.3e-6);
  for (double vt : {-0.3, 0.01, 2.0}) {
    double xa = 1e-7, xb = 1e-7;
    const ContactForce a = law.force(law.pass(), 2e-6, 0.02, vt, 1e-7, ms, xa);
    const ContactForce b = law.force_with_dashpots(2e-6, 0.02, vt, 1e-7, dashpot_per_root_mass(0.1, 1.2e6) * ms, dashpot_per_root_mass(0.05, 1e6) * ms, xb);
    BOOST_TEST(a.fn == b.fn);
    BOOST_TEST(a.ft == b.ft);
    BOOST_TEST(xa == xb);
    BOOST_TEST(a.friction_work == b.friction_work);
    BOOST_TEST(a.viscous_work == b.viscous_work);
  }
}

BOOST_AUTO_TEST_SUITE_END()
