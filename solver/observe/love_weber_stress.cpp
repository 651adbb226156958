#include "observe/love_weber_stress.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem2d {

namespace {

// One link's force on body j, its branch vector, and the heights of its branch segment's ends.
struct Term {
  double fx, fy, lx, ly, y0, y1;
};

Term term(const GranularSample& s, const SampleLink& l) {
  const SampleDisc& dj = s.discs[static_cast<std::size_t>(l.j)];
  Term t{l.fx(), l.fy(), 0, 0, 0, dj.y};
  if (l.kind == SampleLink::wall) {
    t.lx = dj.x - l.px;
    if (s.periodic_width > 0) t.lx -= s.periodic_width * std::round(t.lx / s.periodic_width);
    t.ly = dj.y - l.py;
    t.y0 = l.py;
  } else {
    t.lx = s.branch_x(l.i, l.j);
    t.ly = s.branch_y(l.i, l.j);
    t.y0 = s.discs[static_cast<std::size_t>(l.i)].y;
  }
  return t;
}

void add(StressTensor& m, const Term& t, double w) {
  m.xx += w * t.fx * t.lx;
  m.xy += w * t.fx * t.ly;
  m.yx += w * t.fy * t.lx;
  m.yy += w * t.fy * t.ly;
}

void scale(StressTensor& m, double f) {
  m.xx *= f;
  m.xy *= f;
  m.yx *= f;
  m.yy *= f;
}

// sum m v' v' over the discs of each group (group[k] = -1: none), v' about the group's
// mass-weighted mean velocity, kg m^2/s^2
std::vector<StressTensor> kinetic_sums(const GranularSample& s, const std::vector<int>& group, std::size_t groups) {
  std::vector<double> m(groups, 0.0), px(groups, 0.0), py(groups, 0.0);
  for (std::size_t k = 0; k < s.discs.size(); ++k)
    if (group[k] >= 0) {
      const SampleDisc& d = s.discs[k];
      const std::size_t g = static_cast<std::size_t>(group[k]);
      m[g] += d.m;
      px[g] += d.m * d.vx;
      py[g] += d.m * d.vy;
    }
  std::vector<StressTensor> out(groups);
  for (std::size_t k = 0; k < s.discs.size(); ++k)
    if (group[k] >= 0) {
      const SampleDisc& d = s.discs[k];
      const std::size_t g = static_cast<std::size_t>(group[k]);
      const double wx = d.vx - px[g] / m[g], wy = d.vy - py[g] / m[g];
      out[g].xx += d.m * wx * wx;
      out[g].xy += d.m * wx * wy;
      out[g].yy += d.m * wy * wy;
    }
  for (StressTensor& k : out) k.yx = k.xy;
  return out;
}

std::vector<StressTensor> band_kinetic_sums(const GranularSample& s, const std::vector<Band>& bands) {
  std::vector<int> group(s.discs.size());
  for (std::size_t k = 0; k < s.discs.size(); ++k) group[k] = band_holding(bands, s.discs[k].y);
  return kinetic_sums(s, group, bands.size());
}

// the discs' extent along x (true) or y: max(c + r) - min(c - r), 0 without discs
double extent(const GranularSample& s, bool along_x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SampleDisc& d : s.discs) {
    const double c = along_x ? d.x : d.y;
    lo = std::min(lo, c - d.r);
    hi = std::max(hi, c + d.r);
  }
  return hi > lo ? hi - lo : 0.0;
}

}  // namespace

double StressTensor::q() const {
  const double a = 0.5 * (xx - yy), b = 0.5 * (xy + yx);
  return std::sqrt(a * a + b * b);
}

double sample_width(const GranularSample& s) { return s.periodic_width > 0 ? s.periodic_width : extent(s, true); }

double sample_height(const GranularSample& s) {
  // each wall's vertical force on the discs and its moment about y = 0: sum f_y, sum f_y y
  std::vector<double> fy(s.walls.size(), 0.0), fyy(s.walls.size(), 0.0);
  for (const SampleLink& l : s.links)
    if (l.kind == SampleLink::wall) {
      fy[static_cast<std::size_t>(l.wall_index)] += l.fy();
      fyy[static_cast<std::size_t>(l.wall_index)] += l.fy() * l.py;
    }
  // the glue holds each glued disc against the rest of its forces, at its centre
  std::vector<double> glue(s.discs.size(), 0.0);
  for (const SampleLink& l : s.links) {
    if (s.discs[static_cast<std::size_t>(l.j)].glued_to >= 0) glue[static_cast<std::size_t>(l.j)] -= l.fy();
    if (l.i >= 0 && s.discs[static_cast<std::size_t>(l.i)].glued_to >= 0) glue[static_cast<std::size_t>(l.i)] += l.fy();
  }
  for (std::size_t k = 0; k < s.discs.size(); ++k)
    if (s.discs[k].glued_to >= 0) {
      fy[static_cast<std::size_t>(s.discs[k].glued_to)] += glue[k];
      fyy[static_cast<std::size_t>(s.discs[k].glued_to)] += glue[k] * s.discs[k].y;
    }
  double up = 0, up_y = 0, down = 0, down_y = 0;
  for (std::size_t w = 0; w < fy.size(); ++w) {
    if (fy[w] > 0) {
      up += fy[w];
      up_y += fyy[w];
    } else if (fy[w] < 0) {
      down += fy[w];
      down_y += fyy[w];
    }
  }
  if (up > 0 && down < 0) {
    const double h = down_y / down - up_y / up;
    if (h > 0) return h;
  }
  return extent(s, false);
}

SampleStress sample_stress(const GranularSample& s) {
  SampleStress out;
  out.width = sample_width(s);
  out.height = sample_height(s);
  for (const SampleLink& l : s.links) add(out.contact, term(s, l), 1.0);
  out.kinetic = kinetic_sums(s, std::vector<int>(s.discs.size(), 0), 1)[0];
  const double v = out.width * out.height * s.thickness;
  const double inv = v > 0 ? 1.0 / v : 0.0;
  scale(out.contact, inv);
  scale(out.kinetic, inv);
  return out;
}

std::vector<SampleStress> band_stress(const GranularSample& s, const std::vector<Band>& bands) {
  std::vector<SampleStress> out(bands.size());
  const double width = sample_width(s);
  for (const SampleLink& l : s.links) {
    const Term t = term(s, l);
    const auto [first, last] = bands_reached(bands, t.y0, t.y1);
    for (std::size_t b = first; b < last; ++b) {
      const double w = bands[b].fraction(t.y0, t.y1);
      if (w > 0) add(out[b].contact, t, w);
    }
  }
  const std::vector<StressTensor> kinetic = band_kinetic_sums(s, bands);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    SampleStress& o = out[b];
    o.width = width;
    o.height = bands[b].hi - bands[b].lo;
    o.kinetic = kinetic[b];
    const double v = o.width * o.height * s.thickness;
    const double inv = v > 0 ? 1.0 / v : 0.0;
    scale(o.contact, inv);
    scale(o.kinetic, inv);
  }
  return out;
}

}  // namespace dem2d
