#include "snapshot/vtk_discs.hpp"

#include "sim/simulation.hpp"

namespace dem2d {

std::string vtk_discs(const Simulation& sim, double time_s, VtkEncoding encoding) {
  const Discs& d = sim.discs;
  const auto& index = sim.index_of_id();
  VtkPolyData p;
  p.cells = VtkPolyData::verts;
  VtkArray &id = p.point_array("id", VtkArray::int32), &radius = p.point_array("radius"), &theta = p.point_array("theta");
  VtkArray &velocity = p.point_array("velocity", VtkArray::float64, 3), &omega = p.point_array("omega");
  VtkArray &force = p.point_array("force", VtkArray::float64, 3), &torque = p.point_array("torque");
  VtkArray &cluster = p.point_array("cluster", VtkArray::int32), &work = p.point_array("sliding_work");
  for (std::size_t k = 0; k < d.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(index[k]);
    p.point(d.x[i], d.y[i]);
    p.end_cell();
    id.values.push_back(d.id[i]);
    radius.values.push_back(d.radius[i]);
    theta.values.push_back(d.theta[i]);
    velocity.values.insert(velocity.values.end(), {sim.vx_now(i), sim.vy_now(i), 0.0});
    omega.values.push_back(sim.omega_now(i));
    force.values.insert(force.values.end(), {sim.fx(i), sim.fy(i), 0.0});
    torque.values.push_back(sim.torque(i));
    cluster.values.push_back(d.cluster[i]);
    work.values.push_back(d.sliding_work[i]);
  }
  return vtk_polydata_xml(p, time_s, encoding);
}

}  // namespace dem2d
