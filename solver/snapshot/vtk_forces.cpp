#include "snapshot/vtk_forces.hpp"

#include <cmath>

#include "io/contacts_csv.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

std::string vtk_force_chains(const Simulation& sim, double time_s, VtkEncoding encoding) {
  const Discs& d = sim.discs;
  const auto& index = sim.index_of_id();
  const double width = sim.settings.periodic_width;
  VtkPolyData p;
  VtkArray &kind = p.cell_array("kind", VtkArray::int32), &id_i = p.cell_array("id_i", VtkArray::int32);
  VtkArray &id_j = p.cell_array("id_j", VtkArray::int32), &wall = p.cell_array("wall", VtkArray::int32);
  VtkArray &normal = p.cell_array("normal", VtkArray::float64, 3), &point = p.cell_array("point", VtkArray::float64, 3);
  VtkArray &fn = p.cell_array("fn"), &ft = p.cell_array("ft"), &force = p.cell_array("force");
  VtkArray &overlap = p.cell_array("overlap"), &sliding = p.cell_array("sliding", VtkArray::int32);
  for (const ContactRow& r : sim.contacts().rows) {
    const int k = r.kind == "contact" ? 0 : r.kind == "bond" ? 1 : r.kind == "wall" ? 2 : -1;
    if (k < 0) continue;  // the continuation's rows (disc, near)
    const std::size_t i = static_cast<std::size_t>(index[static_cast<std::size_t>(r.id_i)]);
    int wall_index = -1;
    if (k == 2) {
      for (std::size_t w = 0; w < sim.walls.size(); ++w)
        if (sim.walls[w].name == r.wall) wall_index = static_cast<int>(w);
      p.segment(d.x[i], d.y[i], r.x, r.y);
    } else {
      const std::size_t j = static_cast<std::size_t>(index[static_cast<std::size_t>(r.id_j)]);
      double dx = d.x[j] - d.x[i];
      if (width > 0) dx -= width * std::round(dx / width);
      p.segment(d.x[i], d.y[i], d.x[i] + dx, d.y[j]);
    }
    kind.values.push_back(k);
    id_i.values.push_back(r.id_i);
    id_j.values.push_back(k == 2 ? -1 : r.id_j);
    wall.values.push_back(wall_index);
    normal.values.insert(normal.values.end(), {r.nx, r.ny, 0.0});
    point.values.insert(point.values.end(), {r.x, r.y, 0.0});
    fn.values.push_back(r.fn);
    ft.values.push_back(r.ft);
    force.values.push_back(std::hypot(r.fn, r.ft));
    overlap.values.push_back(r.overlap);
    sliding.values.push_back(r.sliding);
  }
  return vtk_polydata_xml(p, time_s, encoding);
}

}  // namespace dem2d
