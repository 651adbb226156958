#include "harness/validation_sections.hpp"

namespace dem2d::validation {

const std::vector<Section>& report_sections() {
  static const std::vector<Section> s = {
      {"analytic", "Analytic verification of the solver core",
       "Closed-form two-body and single-disc problems for the linear spring-dashpot contact with a Coulomb slider, the "
       "central-difference integrator, the walls and the periodic seam. Each check states its closed form and where its "
       "tolerance comes from (the solver-core issue, or the discretisation error of the scheme). The formulas are derived in "
       "the case sources under validation/analytic/ and in ../shared/reference/analytic_benchmarks.md."},
  };
  return s;
}

}  // namespace dem2d::validation
