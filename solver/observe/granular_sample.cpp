#include "observe/granular_sample.hpp"

#include <cmath>

#include "io/input_error.hpp"
#include "sim/simulation.hpp"

namespace dem2d {

double GranularSample::branch_x(int a, int b) const {
  double dx = discs[static_cast<std::size_t>(b)].x - discs[static_cast<std::size_t>(a)].x;
  if (periodic_width > 0) dx -= periodic_width * std::round(dx / periodic_width);
  return dx;
}

void add_links(GranularSample& s, const ContactsFile& f) {
  const auto disc = [&](const ContactRow& r, int id, const char* key) {
    if (id < 0 || static_cast<std::size_t>(id) >= s.discs.size())
      throw InputError(f.path, r.line, key, "disc id " + std::to_string(id) + " is not a disc of the disc state (" + std::to_string(s.discs.size()) + " discs)");
    return id;
  };
  for (const ContactRow& r : f.rows) {
    SampleLink l;
    if (r.kind == "contact") l.kind = SampleLink::contact;
    else if (r.kind == "bond") l.kind = SampleLink::bond;
    else if (r.kind == "wall") l.kind = SampleLink::wall;
    else continue;
    if (l.kind == SampleLink::wall) {
      l.j = disc(r, r.id_i, "id_i");
      std::size_t w = 0;
      while (w < s.walls.size() && s.walls[w] != r.wall) ++w;
      if (w == s.walls.size()) s.walls.push_back(r.wall);
      l.wall_index = static_cast<int>(w);
    } else {
      l.i = disc(r, r.id_i, "id_i");
      l.j = disc(r, r.id_j, "id_j");
    }
    l.px = r.x;
    l.py = r.y;
    l.nx = r.nx;
    l.ny = r.ny;
    l.fn = r.fn;
    l.ft = r.ft;
    l.sliding = r.sliding != 0;
    s.links.push_back(l);
  }
}

GranularSample granular_sample(const DiscStateFile& state, const ContactsFile& contacts, double density, double thickness,
                               double periodic_width) {
  GranularSample s;
  s.periodic_width = periodic_width;
  s.thickness = thickness;
  s.discs.reserve(state.discs.size());
  for (const DiscSpec& d : state.discs) s.discs.push_back(SampleDisc{d.x, d.y, d.radius, density * M_PI * d.radius * d.radius * thickness, d.vx, d.vy, -1});
  add_links(s, contacts);
  return s;
}

GranularSample granular_sample(const Simulation& sim) {
  GranularSample s;
  const Discs& d = sim.discs;
  const auto& index = sim.index_of_id();
  s.periodic_width = sim.settings.periodic_width;
  s.thickness = sim.settings.thickness;
  s.gx = sim.settings.gx;
  s.gy = sim.settings.gy;
  s.discs.resize(d.size());
  for (std::size_t id = 0; id < d.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(index[id]);
    s.discs[id] = SampleDisc{d.x[i], d.y[i], d.radius[i], d.mass[i], sim.vx_now(i), sim.vy_now(i), -1};
  }
  for (std::size_t w = 0; w < sim.walls.size(); ++w) {
    s.walls.push_back(sim.walls[w].name);
    for (const std::int32_t id : sim.walls[w].glued_ids) s.discs[static_cast<std::size_t>(id)].glued_to = static_cast<int>(w);
  }
  add_links(s, sim.contacts());
  return s;
}

}  // namespace dem2d
