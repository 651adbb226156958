#include "scene/sample_generation.hpp"

#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "clusters/catalogue.hpp"
#include "scene/scene_clusters.hpp"

namespace dem2d {

namespace {

// The grain types of the sample, in placement order.
std::vector<const clusters::ClusterType*> grain_list(const SampleSpec& spec, gsl_rng* rng) {
  std::vector<const clusters::ClusterType*> list;
  if (spec.grains == "CMIX") {
    // paper section IV: 50 C3 and 75 each of C4, C5A, C6A, C6B, C6C, C7A per 500 clusters
    const std::pair<const char*, int> mix[] = {{"C3", 50}, {"C4", 75}, {"C5A", 75}, {"C6A", 75}, {"C6B", 75}, {"C6C", 75}, {"C7A", 75}};
    int placed = 0;
    for (std::size_t k = 0; k < 7; ++k) {
      const int n = k + 1 < 7 ? static_cast<int>(std::lround(spec.count * mix[k].second / 500.0)) : spec.count - placed;
      for (int i = 0; i < n; ++i) list.push_back(clusters::find_cluster_type(mix[k].first));
      placed += n;
    }
    for (std::size_t i = list.size(); i > 1; --i) std::swap(list[i - 1], list[gsl_rng_uniform_int(rng, i)]);  // Fisher-Yates
  } else {
    const clusters::ClusterType* t = clusters::find_cluster_type(spec.grains);
    if (!t) throw std::runtime_error("unknown grain type \"" + spec.grains + "\"");
    list.assign(static_cast<std::size_t>(spec.count), t);
  }
  return list;
}

// Discs already placed, hashed by cell, for the overlap test.
class DiscHash {
 public:
  DiscHash(double cell, double width) : cell_(cell), width_(width) {}
  void insert(double x, double y, double r) {
    const std::size_t i = xs_.size();
    xs_.push_back(x);
    ys_.push_back(y);
    rs_.push_back(r);
    cells_[key(cx(x), cy(y))].push_back(i);
  }
  bool overlaps(double x, double y, double r) const {
    const long x0 = cx(x), y0 = cy(y);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        long kx = x0 + dx;
        if (width_ > 0) {
          const long n = std::max(1L, static_cast<long>(std::floor(width_ / cell_)));
          kx = ((kx % n) + n) % n;
        }
        const auto it = cells_.find(key(kx, y0 + dy));
        if (it == cells_.end()) continue;
        for (const std::size_t i : it->second) {
          double ddx = xs_[i] - x;
          if (width_ > 0) ddx -= width_ * std::round(ddx / width_);
          const double ddy = ys_[i] - y, rr = rs_[i] + r;
          if (ddx * ddx + ddy * ddy < rr * rr) return true;
        }
      }
    return false;
  }

 private:
  long cx(double x) const {
    long k = static_cast<long>(std::floor(x / cell_));
    if (width_ > 0) {
      const long n = std::max(1L, static_cast<long>(std::floor(width_ / cell_)));
      k = ((k % n) + n) % n;
    }
    return k;
  }
  long cy(double y) const { return static_cast<long>(std::floor(y / cell_)); }
  static long long key(long a, long b) { return (static_cast<long long>(a) << 32) ^ static_cast<long long>(b & 0xffffffff); }
  double cell_, width_;
  std::vector<double> xs_, ys_, rs_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace

void generate_sample(Scene& s, const SampleSpec& spec) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), spec.seed);
  const auto list = grain_list(spec, rng.get());
  const bool periodic = s.settings.periodic_width > 0 && spec.x0 <= 0 && spec.x1 >= s.settings.periodic_width;
  double dmax = 0.3e-3 * spec.size_scale;
  for (const DiscSpec& d : s.discs) dmax = std::max(dmax, 2 * d.radius);
  // the cell must be at least the largest disc-pair reach; periodic cells must tile the width
  double cell = dmax;
  if (periodic) cell = s.settings.periodic_width / std::max(1.0, std::floor(s.settings.periodic_width / dmax));
  DiscHash placed(cell, periodic ? s.settings.periodic_width : 0.0);
  for (const DiscSpec& d : s.discs) placed.insert(d.x, d.y, d.radius);
  const clusters::ClusterType& single = clusters::single_disc_type();
  for (std::size_t g = 0; g < list.size(); ++g) {
    const clusters::ClusterType& type = *list[g];
    const bool is_single = &type == &single || type.name == "Single";
    const double r = 0.5 * type.disc_diameter_m * spec.size_scale;
    bool done = false;
    for (long attempt = 0; attempt < spec.max_attempts && !done; ++attempt) {
      const Eigen::Vector2d c(spec.x0 + (spec.x1 - spec.x0) * gsl_rng_uniform(rng.get()),
                              spec.y0 + (spec.y1 - spec.y0) * gsl_rng_uniform(rng.get()));
      const double angle = 2 * M_PI * gsl_rng_uniform(rng.get());
      const auto centres = is_single ? std::vector<Eigen::Vector2d>{c} : clusters::place(type, spec.size_scale, c, angle);
      bool ok = true;
      for (const auto& p : centres) {
        const bool inside_y = p.y() - r >= spec.y0 && p.y() + r <= spec.y1;
        const bool inside_x = periodic || (p.x() - r >= spec.x0 && p.x() + r <= spec.x1);
        if (!inside_y || !inside_x || placed.overlaps(periodic ? std::fmod(std::fmod(p.x(), s.settings.periodic_width) + s.settings.periodic_width, s.settings.periodic_width) : p.x(), p.y(), r)) {
          ok = false;
          break;
        }
      }
      if (!ok) continue;
      if (is_single) {
        DiscSpec d;
        d.radius = r;
        d.x = periodic ? std::fmod(std::fmod(c.x(), s.settings.periodic_width) + s.settings.periodic_width, s.settings.periodic_width) : c.x();
        d.y = c.y();
        d.theta = angle;
        s.discs.push_back(d);
      } else {
        add_cluster(s, type, spec.size_scale, c, angle, 0, 0, 0);
      }
      for (const auto& p : centres)
        placed.insert(periodic ? std::fmod(std::fmod(p.x(), s.settings.periodic_width) + s.settings.periodic_width, s.settings.periodic_width) : p.x(), p.y(), r);
      done = true;
    }
    if (!done)
      throw std::runtime_error("could not place grain " + std::to_string(g + 1) + " of " + std::to_string(list.size()) + " (" + type.name +
                               ") without overlap in " + std::to_string(spec.max_attempts) +
                               " attempts: make the region larger or the count smaller");
  }
}

}  // namespace dem2d
