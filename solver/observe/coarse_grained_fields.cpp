#include "observe/coarse_grained_fields.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace dem2d {

namespace {

// One axis of the grid: n cells of size d from lo; periodic with period n d when `periodic`.
struct Axis {
  int n;
  double lo, d;
  bool periodic;
};

// The images of a coordinate that a kernel of half-width c around it can reach on the axis.
template <class F>
void for_each_image(const Axis& a, double x, double c, F f) {
  if (!a.periodic) {
    f(x);
    return;
  }
  const double period = a.n * a.d;
  const long first = static_cast<long>(std::floor((a.lo - (x + c)) / period)), last = static_cast<long>(std::ceil((a.lo + period - (x - c)) / period));
  for (long m = first; m <= last; ++m) f(x + static_cast<double>(m) * period);
}

// f(cell, fraction of the kernel centred at x inside the cell) for every cell the kernel reaches.
template <class F>
void cell_weights(const Axis& a, const CgKernel& k, double x, F f) {
  const double c = k.cutoff();
  for_each_image(a, x, c, [&](double xi) {
    const int first = std::max(0, static_cast<int>(std::floor((xi - c - a.lo) / a.d)));
    const int last = std::min(a.n - 1, static_cast<int>(std::floor((xi + c - a.lo) / a.d)));
    for (int i = first; i <= last; ++i) {
      const double w = k.integral(a.lo + (i + 1) * a.d - xi) - k.integral(a.lo + i * a.d - xi);
      if (w != 0) f(i, w);
    }
  });
}

// f(face, g(X_face - x)) for every face the kernel centred at x reaches (periodic: faces 0..n-1).
template <class F>
void face_densities(const Axis& a, const CgKernel& k, double x, F f) {
  const double c = k.cutoff();
  const int faces = a.periodic ? a.n : a.n + 1;
  for_each_image(a, x, c, [&](double xi) {
    const int first = std::max(0, static_cast<int>(std::ceil((xi - c - a.lo) / a.d)));
    const int last = std::min(faces - 1, static_cast<int>(std::floor((xi + c - a.lo) / a.d)));
    for (int i = first; i <= last; ++i) {
      const double g = k.density(a.lo + i * a.d - xi);
      if (g != 0) f(i, g);
    }
  });
}

Axis x_axis(const CgGrid& g) { return {g.nx, g.x0, g.dx, g.periodic_width > 0}; }
Axis y_axis(const CgGrid& g) { return {g.ny, g.y0, g.dy, false}; }

using Weights = std::vector<std::pair<int, double>>;

// f(cell index, weight) of a point: the kernel's integral over each cell it reaches (wy: scratch).
template <class F>
void point_weights(const CgGrid& g, const CgKernel& k, double x, double y, Weights& wy, F f) {
  wy.clear();
  cell_weights(y_axis(g), k, y, [&](int j, double w) { wy.emplace_back(j, w); });
  cell_weights(x_axis(g), k, x, [&](int i, double wx) {
    for (const auto& [j, w] : wy) f(static_cast<std::size_t>(i) + static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(j), wx * w);
  });
}

// Gauss-Legendre nodes on [0, 1], by number of points
const gsl_integration_glfixed_table& gauss_legendre(int n) {
  static std::map<int, std::unique_ptr<gsl_integration_glfixed_table, void (*)(gsl_integration_glfixed_table*)>> tables;
  auto it = tables.find(n);
  if (it == tables.end())
    it = tables.emplace(n, std::unique_ptr<gsl_integration_glfixed_table, void (*)(gsl_integration_glfixed_table*)>(
                               gsl_integration_glfixed_table_alloc(static_cast<std::size_t>(n)), gsl_integration_glfixed_table_free)).first;
  return *it->second;
}

// The parameters s in (0, 1) where the point (x + s lx) crosses a kink of the cell weights along one
// axis: where its distance from a cell face is -c, 0 or c (the kernel's integral G is smooth between;
// Lucy's density has a kink of its third derivative at 0).
void axis_breaks(const Axis& a, const CgKernel& k, double x, double lx, std::vector<double>& out) {
  if (lx == 0) return;
  const double c = k.cutoff(), lo = std::min(x, x + lx), hi = std::max(x, x + lx);
  const int faces = a.periodic ? a.n : a.n + 1;
  for_each_image(a, 0.5 * (lo + hi), 0.5 * (hi - lo) + c, [&](double mid) {
    const double shift = mid - 0.5 * (lo + hi), x0 = x + shift;
    const int first = std::max(0, static_cast<int>(std::floor((lo + shift - c - a.lo) / a.d)));
    const int last = std::min(faces - 1, static_cast<int>(std::ceil((hi + shift + c - a.lo) / a.d)));
    for (int i = first; i <= last; ++i)
      for (const double u : {-c, 0.0, c}) {
        const double s = (a.lo + i * a.d - u - x0) / lx;
        if (s > 0 && s < 1) out.push_back(s);
      }
  });
}

// f(cell, weight) of the segment from (x, y) along (lx, ly): the line integral of the kernel,
// int_0^1 phi ds. The segment is split where the cell weights have a kink (axis_breaks), and each
// piece is integrated by Gauss-Legendre with points enough for its length over the kernel width:
// exact for Lucy's polynomial up to its degree, to round-off for the Gaussian.
template <class F>
void segment_weights(const CgGrid& g, const CgKernel& k, double x, double y, double lx, double ly, Weights& scratch, std::vector<double>& breaks,
                     F f) {
  breaks.assign({0.0, 1.0});
  axis_breaks(x_axis(g), k, x, lx, breaks);
  axis_breaks(y_axis(g), k, y, ly, breaks);
  std::sort(breaks.begin(), breaks.end());
  const double length = std::hypot(lx, ly);
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double s0 = breaks[p], s1 = breaks[p + 1];
    if (!(s1 > s0)) continue;
    const int n = std::clamp(8 + static_cast<int>(std::ceil(6.0 * (s1 - s0) * length / k.width)), 8, 48);
    const gsl_integration_glfixed_table& t = gauss_legendre(n);
    for (int q = 0; q < n; ++q) {
      double s = 0, w = 0;
      gsl_integration_glfixed_point(s0, s1, static_cast<std::size_t>(q), &s, &w, &t);
      point_weights(g, k, x + s * lx, y + s * ly, scratch, [&](std::size_t cell, double v) { f(cell, w * v); });
    }
  }
}

}  // namespace

CgGrid cg_grid(const GranularSample& s, int nx, int ny, const CgKernel& k) {
  CgGrid g;
  g.nx = nx;
  g.ny = ny;
  double xl = std::numeric_limits<double>::infinity(), xh = -xl, yl = xl, yh = -xl;
  for (const SampleDisc& d : s.discs) {
    xl = std::min(xl, d.x - d.r);
    xh = std::max(xh, d.x + d.r);
    yl = std::min(yl, d.y);
    yh = std::max(yh, d.y);
  }
  for (const SampleLink& l : s.links)  // a wall contact's point may lie below (above) every centre
    if (l.kind == SampleLink::wall) {
      yl = std::min(yl, l.py);
      yh = std::max(yh, l.py);
    }
  const double c = k.cutoff();
  if (s.periodic_width > 0) {
    g.periodic_width = s.periodic_width;
    g.x0 = 0;
    g.dx = s.periodic_width / nx;
  } else {
    g.x0 = xl - c;
    g.dx = (xh - xl + 2 * c) / nx;
  }
  g.y0 = yl - c;
  g.dy = (yh - yl + 2 * c) / ny;
  return g;
}

std::vector<double> cell_masses(const GranularSample& s, const CgGrid& g, const CgKernel& k) {
  std::vector<double> m(g.cells(), 0.0);
  Weights scratch;
  for (const SampleDisc& d : s.discs) point_weights(g, k, d.x, d.y, scratch, [&](std::size_t c, double w) { m[c] += d.m * w; });
  return m;
}

CgFields coarse_grain(const GranularSample& s, const CgGrid& g, const CgKernel& k) {
  CgFields f;
  f.grid = g;
  f.kernel = k;
  const std::size_t n = g.cells();
  std::vector<double> mass(n, 0.0), jx(n, 0.0), jy(n, 0.0), mvxx(n, 0.0), mvxy(n, 0.0), mvyy(n, 0.0), area(n, 0.0);
  for (auto* v : {&f.contact_xx, &f.contact_xy, &f.contact_yx, &f.contact_yy, &f.wall_fx, &f.wall_fy}) v->assign(n, 0.0);
  Weights scratch;
  std::vector<double> breaks;
  for (const SampleDisc& d : s.discs)
    point_weights(g, k, d.x, d.y, scratch, [&](std::size_t c, double w) {
      const double mw = d.m * w;
      mass[c] += mw;
      jx[c] += mw * d.vx;
      jy[c] += mw * d.vy;
      mvxx[c] += mw * d.vx * d.vx;
      mvxy[c] += mw * d.vx * d.vy;
      mvyy[c] += mw * d.vy * d.vy;
      area[c] += M_PI * d.r * d.r * w;
    });
  for (const SampleLink& l : s.links) {
    const SampleDisc& dj = s.discs[static_cast<std::size_t>(l.j)];
    const double fx = l.fx(), fy = l.fy();
    double x0, y0, lx, ly;
    if (l.kind == SampleLink::wall) {
      x0 = l.px;
      y0 = l.py;
      lx = dj.x - l.px;
      if (s.periodic_width > 0) lx -= s.periodic_width * std::round(lx / s.periodic_width);
      ly = dj.y - l.py;
      point_weights(g, k, l.px, l.py, scratch, [&](std::size_t c, double w) {
        f.wall_fx[c] += fx * w;
        f.wall_fy[c] += fy * w;
      });
    } else {
      const SampleDisc& di = s.discs[static_cast<std::size_t>(l.i)];
      x0 = di.x;
      y0 = di.y;
      lx = s.branch_x(l.i, l.j);
      ly = s.branch_y(l.i, l.j);
    }
    segment_weights(g, k, x0, y0, lx, ly, scratch, breaks, [&](std::size_t c, double w) {
      f.contact_xx[c] += w * fx * lx;
      f.contact_xy[c] += w * fx * ly;
      f.contact_yx[c] += w * fy * lx;
      f.contact_yy[c] += w * fy * ly;
    });
  }
  const double cell_volume = g.dx * g.dy * s.thickness, inv = 1.0 / cell_volume;
  for (auto* v : {&f.density, &f.velocity_x, &f.velocity_y, &f.solid_fraction, &f.kinetic_xx, &f.kinetic_xy, &f.kinetic_yy}) v->assign(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    f.density[c] = mass[c] * inv;
    f.solid_fraction[c] = area[c] / (g.dx * g.dy);
    if (mass[c] > 0) {
      const double vx = jx[c] / mass[c], vy = jy[c] / mass[c];
      f.velocity_x[c] = vx;
      f.velocity_y[c] = vy;
      // sum m (v - V)(v - V) w = sum m v v w - M V V
      f.kinetic_xx[c] = (mvxx[c] - mass[c] * vx * vx) * inv;
      f.kinetic_xy[c] = (mvxy[c] - mass[c] * vx * vy) * inv;
      f.kinetic_yy[c] = (mvyy[c] - mass[c] * vy * vy) * inv;
    }
    for (auto* v : {&f.contact_xx, &f.contact_xy, &f.contact_yx, &f.contact_yy, &f.wall_fx, &f.wall_fy}) (*v)[c] *= inv;
  }
  return f;
}

CgFaceFluxes mass_fluxes(const GranularSample& s, const CgGrid& g, const CgKernel& k) {
  CgFaceFluxes out;
  const int fx = g.nx + 1;
  out.x.assign(static_cast<std::size_t>(fx) * static_cast<std::size_t>(g.ny), 0.0);
  out.y.assign(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny + 1), 0.0);
  Weights wx, wy;
  for (const SampleDisc& d : s.discs) {
    wx.clear();
    wy.clear();
    cell_weights(x_axis(g), k, d.x, [&](int i, double w) { wx.emplace_back(i, w); });
    cell_weights(y_axis(g), k, d.y, [&](int j, double w) { wy.emplace_back(j, w); });
    face_densities(x_axis(g), k, d.x, [&](int i, double gx) {
      for (const auto& [j, w] : wy) out.x[static_cast<std::size_t>(i) + static_cast<std::size_t>(fx) * static_cast<std::size_t>(j)] += d.m * d.vx * gx * w;
    });
    face_densities(y_axis(g), k, d.y, [&](int j, double gy) {
      for (const auto& [i, w] : wx) out.y[static_cast<std::size_t>(i) + static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(j)] += d.m * d.vy * gy * w;
    });
  }
  if (g.periodic_width > 0)
    for (int j = 0; j < g.ny; ++j)
      out.x[static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(fx) * static_cast<std::size_t>(j)] =
          out.x[static_cast<std::size_t>(fx) * static_cast<std::size_t>(j)];
  return out;
}

}  // namespace dem2d
