#include "analytic/impact_measures.hpp"

#include <cmath>
#include <vector>

namespace dem2d::validation {

ImpactRecord record_impact(Simulation& sim, long max_steps, const std::function<double(Simulation&)>& overlap,
                           const std::function<double(Simulation&)>& force,
                           const std::function<void(Simulation&)>& per_step) {
  ImpactRecord r;
  bool in_contact = false;
  double prev_t = sim.time(), prev_f = 0;
  std::vector<double> ts, ds;
  for (long k = 0; k < max_steps; ++k) {
    sim.step();
    sim.observe();
    if (per_step) per_step(sim);
    const double t = sim.time(), d = overlap(sim), f = d > 0 ? force(sim) : 0.0;
    if (!in_contact && f > 0) {
      // the contact began when the overlap, linear in time across the crossing, passed zero
      in_contact = true;
      const double d_prev = ds.empty() ? 0.0 : ds.back();
      r.t_start = prev_t + (t - prev_t) * (0.0 - d_prev) / (d - d_prev);
      ds.clear();
    }
    if (in_contact) {
      ts.push_back(t);
      ds.push_back(d);
      r.peak_force = std::max(r.peak_force, f);
      if (f <= 0) {
        // linear interpolation of the force to zero between the last two samples
        r.t_end = prev_t + (t - prev_t) * prev_f / (prev_f - f);
        r.ended = true;
        break;
      }
    } else {
      ds.assign(1, d);
    }
    prev_t = t;
    prev_f = f;
  }
  // peak overlap: parabola through the largest sample and its neighbours
  std::size_t m = 0;
  for (std::size_t k = 1; k < ds.size(); ++k)
    if (ds[k] > ds[m]) m = k;
  if (m > 0 && m + 1 < ds.size()) {
    const double a = ds[m - 1], b = ds[m], c = ds[m + 1];
    const double denom = a - 2 * b + c;
    r.peak_overlap = denom != 0 ? b - 0.125 * (a - c) * (a - c) / denom : b;
  } else if (!ds.empty()) {
    r.peak_overlap = ds[m];
  }
  return r;
}

}  // namespace dem2d::validation
