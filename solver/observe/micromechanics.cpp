#include "observe/micromechanics.hpp"

#include <algorithm>
#include <cmath>

#include "observe/solid_fraction.hpp"

namespace dem2d {

Micromechanics micromechanics(const GranularSample& s, int layers) {
  Micromechanics m;
  m.sample.stress = sample_stress(s);
  m.sample.network = contact_network(s);
  double area = 0;
  for (const SampleDisc& d : s.discs) area += M_PI * d.r * d.r;
  const double box = m.sample.stress.width * m.sample.stress.height;
  m.sample.solid_fraction = box > 0 ? area / box : 0.0;
  double y_min = INFINITY, y_max = -INFINITY;
  for (const SampleDisc& d : s.discs) {
    y_min = std::min(y_min, d.y);
    y_max = std::max(y_max, d.y);
  }
  const std::vector<Band> bands = layer_bands(y_min, y_max, layers);
  if (bands.empty()) return m;
  const std::vector<SampleStress> stress = band_stress(s, bands);
  const std::vector<ContactNetwork> network = band_networks(s, bands);
  const std::vector<double> solid = band_solid_fractions(s, bands);
  m.bands.resize(bands.size());
  for (std::size_t b = 0; b < bands.size(); ++b) m.bands[b] = {bands[b], stress[b], network[b], solid[b]};
  return m;
}

const std::vector<MicroColumn>& micro_columns() {
  using R = const MicroRow&;
  static const std::vector<MicroColumn> list = {
      // name                     value                                                      count  sample layer  series
      {"band_y_low_m", [](R r) { return r.band.lo; }, false, false, true, false},
      {"band_y_high_m", [](R r) { return r.band.hi; }, false, false, true, false},
      {"stress_xx_Pa", [](R r) { return r.stress.total().xx; }, false, true, true, true},
      {"stress_xy_Pa", [](R r) { return r.stress.total().xy; }, false, true, true, true},
      {"stress_yx_Pa", [](R r) { return r.stress.total().yx; }, false, true, true, true},
      {"stress_yy_Pa", [](R r) { return r.stress.total().yy; }, false, true, true, true},
      {"stress_kinetic_xx_Pa", [](R r) { return r.stress.kinetic.xx; }, false, true, true, false},
      {"stress_kinetic_xy_Pa", [](R r) { return r.stress.kinetic.xy; }, false, true, true, false},
      {"stress_kinetic_yy_Pa", [](R r) { return r.stress.kinetic.yy; }, false, true, true, false},
      {"mean_stress_p_Pa", [](R r) { return r.stress.total().p(); }, false, true, true, false},
      {"deviatoric_stress_q_Pa", [](R r) { return r.stress.total().q(); }, false, true, true, false},
      {"stress_ratio_q_p", [](R r) { const StressTensor t = r.stress.total(); return t.p() != 0 ? t.q() / t.p() : 0.0; }, false, true, true, false},
      {"sample_width_m", [](R r) { return r.stress.width; }, false, true, false, false},
      {"sample_height_m", [](R r) { return r.stress.height; }, false, true, false, false},
      {"solid_fraction", [](R r) { return r.solid_fraction; }, false, true, true, true},
      {"coordination", [](R r) { return r.network.coordination(); }, false, true, true, true},
      {"coordination_mechanical", [](R r) { return r.network.coordination_mechanical(); }, false, true, true, true},
      {"rattler_fraction", [](R r) { return r.network.rattler_fraction(); }, false, true, true, false},
      {"bonds", [](R r) { return static_cast<double>(r.network.bonds); }, true, true, true, false},
      {"sliding_fraction", [](R r) { return r.network.sliding_fraction(); }, false, true, true, true},
      {"fabric_xx", [](R r) { return r.network.fabric.xx; }, false, true, true, false},
      {"fabric_xy", [](R r) { return r.network.fabric.xy; }, false, true, true, false},
      {"fabric_yy", [](R r) { return r.network.fabric.yy; }, false, true, true, false},
      {"fabric_anisotropy", [](R r) { return r.network.fabric.anisotropy(); }, false, true, true, true},
      {"fabric_direction_deg", [](R r) { return r.network.fabric.direction_deg(); }, false, true, true, true},
  };
  return list;
}

}  // namespace dem2d
