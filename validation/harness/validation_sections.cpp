#include "harness/validation_sections.hpp"

namespace dem2d::validation {

const std::vector<Section>& report_sections() {
  static const std::vector<Section> s = {
      {"analytic", "Analytic verification of the solver core",
       "Closed-form two-body and single-disc problems for the linear spring-dashpot contact with a Coulomb slider, the "
       "central-difference integrator, the walls and the periodic seam. Each check states its closed form and where its "
       "tolerance comes from (the solver-core issue, or the discretisation error of the scheme). The formulas are derived in "
       "the case sources under validation/analytic/."},
      {"clusters", "Clusters, damage and declustering",
       "Clusters of 3-7 discs joined by linear-elastic bonds (paper section I.A), the sliding-work damage criterion of Eq. 1 "
       "(W_i >= W0 V_i), an overstress criterion on bond forces, and declustering by the paper's Table 1 (mode table) or by "
       "maximal rigid sub-assemblies (mode rigidity). References: Table 1 as data (reference_data/), closed forms for "
       "sliding work, conservation laws. Lees' degree of angularity of every type (one view, corners at the convex hull's "
       "discs, conventions in solver/clusters/angularity.hpp) is set beside the paper's 513, 532, 702 for C3, C4, C5A, "
       "whose source (the paper's ref. [3]) is not available to us."},
      {"stability", "Stability of the explicit scheme",
       "The measured stability boundary of the central-difference scheme in (dt / dt_crit, damping ratio), for an isolated "
       "contact and for a dense packing of bonded clusters, against the closed-form bound omega dt < 2 (sqrt(1 + zeta^2) - zeta) "
       "of leapfrog with the dashpot at the half-step velocity (derived in validation/stability/leapfrog_modes.hpp). The "
       "boundary is bisected with a growth test of the kinetic energy (validation/stability/growth_test.hpp)."},
      {"micromechanics", "Micromechanics: stress tensor, contact network, coarse-grained fields",
       "The assembly-level measures a run writes (docs/micromechanics.md): the Love-Weber stress tensor (compression "
       "positive), coordination, fabric and solid fraction, and the coarse-grained fields of dem2d cg, each against a "
       "closed form or a balance law: static equilibrium against the platen force, a lattice's elastic stress, a column "
       "under gravity, the kinetic pressure of a gas, mass conservation of the coarse-grained fields. The derivations are "
       "in the case sources under validation/micromechanics/."},
  };
  return s;
}

}  // namespace dem2d::validation
