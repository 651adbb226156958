#define BOOST_TEST_MODULE momentum_balance
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "../../validation/analytic/momentum_systems.hpp"

// Free systems conserve the scheme's momentum to round-off (observe/momentum.hpp: with central
// differences L_{n+1} - L_n = dt sum (x_n x F_n + tau_n), which vanishes when every pair's forces act
// through one shared contact point with arms a_i + a_j = d, contact/pair_kinematics.hpp), with and
// without dashpots (internal forces). And a rigidly rotating pair makes no dashpot force and books
// no dissipation. The systems: validation/analytic/momentum_systems.hpp.

using namespace dem2d;
using namespace dem2d::systems;

namespace {

struct Drift {
  double p = 0, L = 0;
};

Drift run_drift(Simulation& s, long steps, bool* contacts_held = nullptr, double* max_shear = nullptr) {
  const Momentum m0 = leapfrog_momentum(s.discs, 0);
  bool held = true;
  for (long k = 0; k < steps; k += 10) {
    s.advance(10);
    held = held && s.contact_count() == 2;
    if (max_shear)
      for (std::size_t b = 0; b < s.bonds.size(); ++b) *max_shear = std::max(*max_shear, std::fabs(s.bonds.ft[b] / s.bonds.fn[b]));
  }
  BOOST_REQUIRE(!s.blow_up().detected);
  if (contacts_held) *contacts_held = held;
  const Momentum m1 = leapfrog_momentum(s.discs, 0);
  // relative to the sums the round-off scales with (sum m |v|, sum |m x x v| + |I omega|)
  return {std::hypot(m1.px - m0.px, m1.py - m0.py) / m0.p_scale, std::fabs(m1.L - m0.L) / m0.L_scale};
}

}  // namespace

BOOST_AUTO_TEST_CASE(stretched_spinning_dimer_conserves_momentum) {
  for (const double zeta : {0.0, 0.3}) {
    // the discs spin at half and twice the orbit rate: the bond's shear spring works throughout
    Simulation s = spinning_dimer(0.01, zeta, 0.5, 2.0, 0.3, -0.2);
    double shear = 0;
    const Drift d = run_drift(s, 100000, nullptr, &shear);
    BOOST_TEST_MESSAGE("dimer, zeta " << zeta << ": relative drift of p " << d.p << ", of L " << d.L << ", largest |ft/fn| " << shear);
    BOOST_TEST(d.p < 1e-12);
    BOOST_TEST(d.L < 1e-12);
    BOOST_TEST(shear > 0.01);  // the shear force is not negligible
  }
}

BOOST_AUTO_TEST_CASE(spinning_pressed_contacts_conserve_momentum) {
  for (const double zeta : {0.0, 0.3}) {
    // the discs spin at three times the frame's rate, so the two contacts slide (mu = 0.1)
    Simulation s = pressed_square(0.005, 0.3, zeta, 0.1, 3.0, 0.3, -0.2);
    bool held = false;
    const Drift d = run_drift(s, 100000, &held);
    BOOST_TEST_MESSAGE("square, zeta " << zeta << ": relative drift of p " << d.p << ", of L " << d.L);
    BOOST_TEST(held);  // both contacts closed at every check
    BOOST_TEST(s.ledger.sliding_work > 0);
    BOOST_TEST(d.p < 1e-12);
    BOOST_TEST(d.L < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(rigid_rotation_makes_no_dashpot_force) {
  // Settle a damped spinning system into rigid rotation (the transient decays as e^{-zeta w t}),
  // then over 1e5 steps: no relative rate, no dissipation, an audit that does not move.
  for (int which = 0; which < 2; ++which) {
    Simulation s = which == 0 ? spinning_dimer(0.01, 0.5, 1.0, 1.0, 0.0, 0.0) : pressed_square(0.005, 0.3, 0.5, 0.4, 1.0, 0.0, 0.0);
    s.advance(20000);
    s.observe();
    const double viscous0 = s.ledger.viscous, residual0 = s.ledger.residual();
    const double energy = s.ledger.kinetic + s.ledger.elastic;
    s.advance(100000);
    s.observe();
    BOOST_REQUIRE(!s.blow_up().detected);
    double usual = 0;
    const double rate = largest_relative_rate(s, &usual);
    BOOST_TEST_MESSAGE((which == 0 ? "dimer" : "square") << ": relative rate " << rate << " (usual form " << usual
                                                           << "), dissipation " << (s.ledger.viscous - viscous0) / energy
                                                           << ", residual change " << (s.ledger.residual() - residual0) / energy);
    BOOST_TEST(rate < 1e-12);
    BOOST_TEST(usual > 1e-4);  // the usual rates would see motion here
    BOOST_TEST((s.ledger.viscous - viscous0) / energy < 1e-12);
    BOOST_TEST(std::fabs(s.ledger.residual() - residual0) / energy < 1e-9);
  }
}
