#include "run/summary_json.hpp"

#include "io/json.hpp"

namespace dem2d {

std::string summary_json(const Scene& s, const RunReport& r) {
  const bool blew_up = r.end.kind == RunEnd::blow_up;
  Json j;
  j.begin_object();
  j.field("scene", s.file).field("name", s.name).field("status", r.end.status());
  if (blew_up) {
    j.field("blow_up_step", r.blow_up_step).field("blow_up_reason", r.blow_up_reason);
    if (r.last) j.field("last_good_step", static_cast<long long>(r.last->step_count()));
    else j.null_field("last_good_step");  // the initial state failed the blow-up rule
  }
  j.field("discs", s.discs.size()).field("steps_requested", s.steps);
  if (r.last) j.field("steps_done", static_cast<long long>(r.last->step_count()));
  j.field("dt_s", s.settings.dt).field("dt_crit_s", s.dt_crit).field("dt_over_dt_crit", s.settings.dt / s.dt_crit);
  if (r.last) j.field("time_s", r.last->time()).field("neighbour_rebuilds", static_cast<long long>(r.last->rebuilds()));
  if (s.rest.enabled) {
    j.begin_object("stop_at_rest").field("reached", r.at_rest);
    j.field("unbalanced_force_ratio", r.rest.unbalanced_force_ratio).field("max_unbalanced_force_ratio", s.rest.max_unbalanced_force_ratio);
    j.field("kinetic_energy_ratio", r.rest.kinetic_energy_ratio).field("max_kinetic_energy_ratio", s.rest.max_kinetic_energy_ratio);
    j.field("servo_force_error", r.rest.servo_force_error).field("max_servo_force_error", s.rest.max_servo_force_error);
    j.end_object();
  }
  if (r.last) {
    const Simulation& fin = *r.last;
    j.begin_object("energy_J");
    j.field("audit", fin.settings.energy_audit);
    j.field("initial", fin.ledger.initial).field("kinetic", fin.ledger.kinetic).field("elastic", fin.ledger.elastic);
    if (fin.settings.energy_audit) j.field("friction_dissipated", fin.ledger.friction).field("viscous_dissipated", fin.ledger.viscous);
    j.field("sliding_work", fin.ledger.sliding_work);
    j.field("external_work", fin.ledger.external);
    if (fin.settings.energy_audit) j.field("residual_relative", fin.ledger.relative_residual());
    j.end_object();
    j.begin_array("walls");
    for (const Wall& w : fin.walls) {
      j.begin_object().field("name", w.name).field("fx_N", w.fx).field("fy_N", w.fy);
      j.field("dx_m", w.dx_total).field("dy_m", w.dy_total).end_object();
    }
    j.end_array();
  }
  j.field("cpu_s", r.cpu_s).field("wall_s", r.wall_s);
  const double particle_steps = r.last ? static_cast<double>(s.discs.size()) * static_cast<double>(r.last->step_count()) : 0.0;
  j.field("particle_steps_per_s", r.cpu_s > 0 ? particle_steps / r.cpu_s : 0.0);
  j.begin_array("state_times_not_reached_s");
  for (const double t : r.states_not_reached) j.field("", t);
  j.end_array();
  j.begin_array("files");
  for (const auto& f : r.files) j.begin_object().field("path", f).end_object();
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace dem2d
