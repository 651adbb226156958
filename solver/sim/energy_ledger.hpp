#pragma once
// Energy audit (docs/design.md sections 2.8 and 7: friction and damping dissipation kept separately).
//   kinetic + elastic + friction + viscous + bond breakage = initial + external work   (up to O(dt))
// kinetic uses whole-step velocities v_n = v_{n-1/2} + a_n dt / 2; elastic sums kn delta^2/2 +
// kt xi^2/2 over contacts and bonds; external work counts prescribed wall motion (trapezoidal in the
// wall force), constant loads on load-controlled walls and gravity.

namespace dem2d {

struct EnergyLedger {
  double initial = 0;         // kinetic + elastic at t = 0, J
  double friction = 0;        // frictional dissipation over extra-cluster contacts (once per contact), J;
                              // the slips booked trapezoidally in the force (contact/linear_spring_law.hpp)
  double sliding_work = 0;    // the same slips as Eq. 2, sum |ft| d_delta_s (once per contact), J; not in the audit
  double viscous = 0;         // dashpots, J
  double external = 0;        // work done on the system, J
  double bond_breakage = 0;   // elastic energy of bonds at the moment they broke, J
  // Measured at the last observation:
  double kinetic = 0, elastic = 0;

  double residual() const { return kinetic + elastic + friction + viscous + bond_breakage - initial - external; }
  double scale() const;       // the magnitude the residual is compared with
  double relative_residual() const { return residual() / scale(); }
  // Mechanical energy relative to what was put in: (|kinetic| + elastic) / scale(). Dissipation only
  // removes energy, and even at 0.95 of the stability limit the leapfrog's overshoot keeps this
  // below about 20; an unstable run grows without bound.
  double relative_growth() const { return ((kinetic < 0 ? -kinetic : kinetic) + elastic) / scale(); }
};

inline double EnergyLedger::scale() const {
  const double a = initial > 0 ? initial : -initial;
  const double b = external > 0 ? external : -external;
  const double s = a + b;
  return s > 1e-300 ? s : 1e-300;
}

}  // namespace dem2d
