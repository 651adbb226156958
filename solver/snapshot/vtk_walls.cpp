#include "snapshot/vtk_walls.hpp"

#include <algorithm>
#include <cmath>

#include "sim/simulation.hpp"

namespace dem2d {
namespace {

struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(double x, double y, double r) {
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r), y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
  }
};

// The box the drawing spans: the discs, the walls' reference points and the periodic width, plus a margin.
Box drawing_box(const Simulation& sim) {
  Box b;
  for (std::size_t i = 0; i < sim.discs.size(); ++i) b.add(sim.discs.x[i], sim.discs.y[i], sim.discs.radius[i]);
  for (const Wall& w : sim.walls) {
    b.add(w.ox, w.oy, 0.0);
    if (w.shape == WallShape::sawtooth) b.add(w.ox, w.oy + w.ny * w.height, 0.0);
  }
  const double W = sim.settings.periodic_width;
  if (W > 0) b.add(0, b.y0, 0), b.add(W, b.y1, 0);
  if (!std::isfinite(b.x0)) b = Box{-1, -1, 1, 1};
  const double m = 0.05 * std::max(b.x1 - b.x0, b.y1 - b.y0) + 1e-12;
  b.x0 -= m, b.y0 -= m, b.x1 += m, b.y1 += m;
  return b;
}

}  // namespace

std::string vtk_walls(const Simulation& sim, double time_s, VtkEncoding encoding) {
  const double W = sim.settings.periodic_width;
  const Box box = drawing_box(sim);
  VtkPolyData l;
  VtkArray &kind = l.cell_array("kind", VtkArray::int32), &wall = l.cell_array("wall", VtkArray::int32);
  for (std::size_t k = 0; k < sim.walls.size(); ++k) {
    const Wall& w = sim.walls[k];
    if (w.shape == WallShape::sawtooth) {
      // valleys at ox + n P, tips at ox + (n + 1/2) P, height H towards the facing normal
      const double P = w.period;
      const double first = w.ox + std::floor((0.0 - w.ox) / P) * P;
      const double last = W > 0 ? W : box.x1;
      const long teeth = std::max(1L, static_cast<long>(std::ceil((last - first) / P - 1e-9)));
      for (long n = 0; n < teeth; ++n) {
        l.point(first + static_cast<double>(n) * P, w.oy);
        l.point(first + (static_cast<double>(n) + 0.5) * P, w.oy + w.ny * w.height);
      }
      l.point(first + static_cast<double>(teeth) * P, w.oy);
    } else {
      // the line through the reference point, across the box: its extent along the tangent
      const double tx = -w.ny, ty = w.nx;
      double s0 = INFINITY, s1 = -INFINITY;
      for (const double cx : {box.x0, box.x1})
        for (const double cy : {box.y0, box.y1}) {
          const double s = (cx - w.ox) * tx + (cy - w.oy) * ty;
          s0 = std::min(s0, s), s1 = std::max(s1, s);
        }
      if (W > 0 && std::abs(w.ny) > 0.999999) s0 = (0 - w.ox) * tx, s1 = (W - w.ox) * tx;  // a horizontal wall: the cell
      l.point(w.ox + s0 * tx, w.oy + s0 * ty);
      l.point(w.ox + s1 * tx, w.oy + s1 * ty);
    }
    l.end_cell();
    kind.values.push_back(0);
    wall.values.push_back(static_cast<double>(k));
  }
  if (W > 0)
    for (const double x : {0.0, W}) {
      l.segment(x, box.y0, x, box.y1);
      kind.values.push_back(1);
      wall.values.push_back(-1);
    }
  return vtk_polydata_xml(l, time_s, encoding);
}

}  // namespace dem2d
