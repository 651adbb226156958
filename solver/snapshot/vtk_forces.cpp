#include "snapshot/vtk_forces.hpp"

#include <cmath>
#include <utility>
#include <variant>

#include "io/vtk_lines.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

std::string vtk_force_chains(const Simulation& sim, double time_s) {
  const Discs& d = sim.discs;
  const double width = sim.settings.periodic_width;
  VtkLines l;
  auto add = [&](int kind, int id_i, int id_j, int wall, double fn, double ft, double x0, double y0, double x1, double y1) {
    l.segment(x0, y0, x1, y1);
    l.array("kind", true).values.push_back(kind);
    l.array("id_i", true).values.push_back(id_i);
    l.array("id_j", true).values.push_back(id_j);
    l.array("wall", true).values.push_back(wall);
    l.array("fn").values.push_back(fn);
    l.array("ft").values.push_back(ft);
    l.array("force").values.push_back(std::hypot(fn, ft));
  };
  auto image_dx = [&](std::size_t i, std::size_t j) {
    double dx = d.x[j] - d.x[i];
    if (width > 0) dx -= width * std::round(dx / width);
    return dx;
  };
  const auto& start = sim.neighbours().start();
  const auto& partner = sim.neighbours().partner();
  const auto& xi = sim.neighbours().history();
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(partner[static_cast<std::size_t>(k)]);
      const double dx = image_dx(i, j), dy = d.y[j] - d.y[i];
      const double overlap = d.radius[i] + d.radius[j] - std::hypot(dx, dy);
      if (overlap <= 0) continue;
      const double x = xi[static_cast<std::size_t>(k)];
      const auto [fn, ft] = std::visit([&](const auto& l) { return std::pair(l.normal_spring_force(overlap), l.tangential_spring_force(x)); },
                                       sim.settings.disc_law);
      add(0, d.id[i], d.id[j], -1, fn, ft, d.x[i], d.y[i], d.x[i] + dx, d.y[i] + dy);
    }
  const Bonds& b = sim.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(b.i[k]), j = static_cast<std::size_t>(b.j[k]);
    add(1, d.id[i], d.id[j], -1, b.fn[k], std::abs(b.ft[k]), d.x[i], d.y[i], d.x[i] + image_dx(i, j), d.y[j]);
  }
  constexpr int kMaxTouches = 4;
  WallTouch touch[kMaxTouches];
  for (std::size_t w = 0; w < sim.walls.size(); ++w)
    for (std::size_t i = 0; i < d.size(); ++i) {
      const int n = wall_touches(sim.walls[w], width, d.x[i], d.y[i], d.radius[i], touch, kMaxTouches);
      for (int q = 0; q < n; ++q)
        add(2, d.id[i], -1, static_cast<int>(w), std::visit([&](const auto& l) { return l.normal_spring_force(d.radius[i] - touch[q].dist); }, sim.walls[w].law), 0.0, d.x[i], d.y[i], touch[q].px,
            touch[q].py);
    }
  if (l.offsets.empty())  // the arrays exist in every frame, so that ParaView keeps them across time
    for (const char* name : {"kind", "id_i", "id_j", "wall"}) l.array(name, true);
  for (const char* name : {"fn", "ft", "force"}) l.array(name);
  return vtk_lines_polydata(l, time_s);
}

}  // namespace dem2d
