#include "observe/layer_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "observe/micromechanics.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

namespace {
double unwrapped_x(const Simulation& sim, std::size_t i) {
  const double W = sim.settings.periodic_width;
  return sim.discs.x[i] + (W > 0 ? sim.discs.x_image[i] * W : 0.0);
}
}  // namespace

LayerReference layer_reference(const Simulation& sim) {
  const auto& d = sim.discs;
  LayerReference ref;
  ref.x.resize(d.size());
  ref.y.resize(d.size());
  ref.theta.resize(d.size());
  ref.y_min = INFINITY;
  ref.y_max = -INFINITY;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::size_t id = static_cast<std::size_t>(d.id[i]);
    ref.x[id] = unwrapped_x(sim, i);
    ref.y[id] = d.y[i];
    ref.theta[id] = d.theta[i];
    ref.y_min = std::min(ref.y_min, d.y[i]);
    ref.y_max = std::max(ref.y_max, d.y[i]);
  }
  return ref;
}

int layer_of(double y, const LayerReference& ref, int layers) {
  const double depth = ref.y_max - ref.y_min;
  if (!(depth > 0)) return 0;
  const int k = static_cast<int>(std::floor((y - ref.y_min) / depth * layers));
  return std::clamp(k, 0, layers - 1);
}

std::vector<LayerRow> layer_profile(const Simulation& sim, const LayerReference& ref, int layers) {
  std::vector<LayerRow> rows(static_cast<std::size_t>(layers));
  const double depth = (ref.y_max - ref.y_min) / layers;
  for (int k = 0; k < layers; ++k) {
    rows[static_cast<std::size_t>(k)].y_low = ref.y_min + k * depth;
    rows[static_cast<std::size_t>(k)].y_high = ref.y_min + (k + 1) * depth;
  }
  const auto& d = sim.discs;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::size_t id = static_cast<std::size_t>(d.id[i]);
    LayerRow& r = rows[static_cast<std::size_t>(layer_of(ref.y[id], ref, layers))];
    ++r.discs;
    r.mean_dx += unwrapped_x(sim, i) - ref.x[id];
    r.mean_dy += d.y[i] - ref.y[id];
    r.mean_rotation += d.theta[i] - ref.theta[id];
  }
  for (LayerRow& r : rows)
    if (r.discs > 0) {
      const double n = static_cast<double>(r.discs);
      r.mean_dx /= n;
      r.mean_dy /= n;
      r.mean_rotation /= n;
    }
  return rows;
}

std::string layer_profile_csv(const std::vector<LayerRow>& rows, const std::vector<MicroRow>& micro, double time) {
  char b[256];
  std::snprintf(b, sizeof b, "# dem2d layer profile at time_s = %.17g: layers of equal depth by the discs' starting height\n", time);
  std::string out = b;
  if (!micro.empty())
    out += "# the displacement columns follow the discs that started in a layer; the micromechanical ones (from band_y_low_m on) "
           "measure the band [band_y_low_m, band_y_high_m] of the sample now: docs/micromechanics.md\n";
  out += "layer,y_low_m,y_high_m,discs,mean_dx_m,mean_dy_m,mean_rotation_rad";
  for (const MicroColumn& c : micro_columns())
    if (!micro.empty() && c.layer_file) out += std::string(",") + c.name;
  out += "\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const LayerRow& r = rows[k];
    std::snprintf(b, sizeof b, "%zu,%.12g,%.12g,%zu,%.12g,%.12g,%.12g", k, r.y_low, r.y_high, r.discs, r.mean_dx, r.mean_dy, r.mean_rotation);
    out += b;
    if (!micro.empty())
      for (const MicroColumn& c : micro_columns()) {
        if (!c.layer_file) continue;
        const double v = c.value(k < micro.size() ? micro[k] : MicroRow{});
        if (c.count) std::snprintf(b, sizeof b, ",%lld", static_cast<long long>(v));
        else std::snprintf(b, sizeof b, ",%.12g", v);
        out += b;
      }
    out += "\n";
  }
  return out;
}

}  // namespace dem2d
