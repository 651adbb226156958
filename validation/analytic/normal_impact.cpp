// Analytic cases 1 and 2 of the solver-core issue: elastic and damped normal impacts.
//
// Linear spring-dashpot, no tension (contact/linear_spring_law.hpp): m* d'' + c d' + kn d = 0 while the
// force kn d + c d' is positive; omega0^2 = kn / m*, zeta = c / (2 sqrt(kn m*)).
//   undamped: contact duration t_c = pi / omega0, peak overlap v / omega0, restitution 1;
//   damped, the contact ends when the FORCE returns to zero (Schwager & Poschel 2007; derived
//   here):
//     omega0 t_F = 2 arccos(zeta) / sqrt(1 - zeta^2),   e = exp(-zeta omega0 t_F).
#include <cmath>

#include "analytic/impact_measures.hpp"
#include "harness/validation_case.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

double restitution_no_tension(double zeta) {
  if (zeta == 0) return 1.0;
  const double w0tf = 2.0 * std::acos(zeta) / std::sqrt(1.0 - zeta * zeta);
  return std::exp(-zeta * w0tf);
}
double duration_no_tension(double zeta, double omega0) {
  return zeta == 0 ? M_PI / omega0 : 2.0 * std::acos(zeta) / std::sqrt(1.0 - zeta * zeta) / omega0;
}

struct Outcome {
  ImpactRecord rec;
  double v_in = 0, v_out = 0;  // closing speed before, separating speed after
};

// Two discs head-on (wall = false) or one disc onto a flat wall; dt = t_c / steps_per_contact.
Outcome collide(bool wall, double zeta, int steps_per_contact) {
  Scene s = load_validation_scene(wall ? "analytic/scenes/disc_onto_flat_wall.toml" : "analytic/scenes/two_discs_head_on.toml");
  linear_law(s.settings.disc_law).zeta_n = linear_law(s.settings.disc_law).zeta_t = zeta;
  for (Wall& w : s.walls) w.law = s.settings.disc_law;
  const double m = s.density * M_PI * s.discs[0].radius * s.discs[0].radius * s.settings.thickness;
  const double m_eff = wall ? m : 0.5 * m;
  const double omega0 = std::sqrt(linear_law(s.settings.disc_law).kn / m_eff);
  set_time_step(s, (M_PI / omega0) / steps_per_contact);
  Simulation sim = build_simulation(s);
  Outcome o;
  o.v_in = wall ? -s.discs[0].vy : s.discs[0].vx - s.discs[1].vx;
  auto overlap = [&](Simulation& q) {
    if (wall) return q.discs.radius[0] - q.discs.y[0];
    const std::size_t a = static_cast<std::size_t>(q.index_of_id()[0]), b = static_cast<std::size_t>(q.index_of_id()[1]);
    return q.discs.radius[a] + q.discs.radius[b] - std::hypot(q.discs.x[b] - q.discs.x[a], q.discs.y[b] - q.discs.y[a]);
  };
  auto force = [&](Simulation& q) {
    if (wall) return q.walls[0].fy < 0 ? -q.walls[0].fy : 0.0;
    const std::size_t b = static_cast<std::size_t>(q.index_of_id()[1]);
    return q.fx(b) > 0 ? q.fx(b) : 0.0;
  };
  o.rec = record_impact(sim, s.steps * 4, overlap, force);
  // The separation speed is read once the overlap has ended, not when the force first returns to zero: a
  // normal dashpot that pulls the bodies together as they separate (no clamp at zero) acts between the two,
  // and a reading soon after the force's zero does not see it (issue 31: read 10 steps after it, such a
  // dashpot passed every restitution check). With the no-tension clamp the force is exactly zero between
  // the two instants, so the reading is the same.
  for (long k = 0; k < s.steps * 4 && overlap(sim) > 0; ++k) {
    sim.step();
    sim.observe();
  }
  if (wall) {
    o.v_out = sim.vy_now(0);
  } else {
    const std::size_t a = static_cast<std::size_t>(sim.index_of_id()[0]), b = static_cast<std::size_t>(sim.index_of_id()[1]);
    o.v_out = sim.vx_now(b) - sim.vx_now(a);
  }
  return o;
}

void normal_impact(CaseContext& c) {
  for (const bool wall : {false, true}) {
    const std::string who = wall ? "disc_wall" : "disc_disc";
    Scene s = load_validation_scene(wall ? "analytic/scenes/disc_onto_flat_wall.toml" : "analytic/scenes/two_discs_head_on.toml");
    const double m = s.density * M_PI * s.discs[0].radius * s.discs[0].radius * s.settings.thickness;
    const double omega0 = std::sqrt(linear_law(s.settings.disc_law).kn / (wall ? m : 0.5 * m));
    const Outcome o = collide(wall, 0.0, 50);
    const std::string src = "closed form, undamped linear spring (omega0^2 = kn/m_eff, m_eff = " + std::string(wall ? "m" : "m/2") + ")";
    const std::string tol = "issue 'solver core' case 1: within 0.5 % at dt = t_c/50";
    c.relative(who + ".duration", "contact duration " + who, o.rec.t_end - o.rec.t_start, M_PI / omega0, 5e-3, "s", src + ": t_c = pi/omega0", tol);
    c.relative(who + ".peak_overlap", "peak overlap " + who, o.rec.peak_overlap, o.v_in / omega0, 5e-3, "m", src + ": delta_max = v/omega0", tol);
    c.relative(who + ".restitution", "restitution " + who, o.v_out / o.v_in, 1.0, 5e-3, "-", src + ": e = 1", tol);
  }
}

// The dashpot acts on the half-step velocity v_{n-1/2} (the scheme's only velocity at x_n), a lag of
// dt/2 that makes the damped restitution first-order accurate in dt. The check therefore runs at 500
// steps per contact (error ~0.35 % at zeta = 0.5), and records 50 steps per contact and the observed
// order beside it.
void damped_restitution(CaseContext& c) {
  std::vector<std::vector<double>> rows;
  for (const bool wall : {false, true}) {
    const std::string who = wall ? "disc_wall" : "disc_disc";
    for (const double zeta : {0.0, 0.05, 0.2, 0.5, 0.9}) {
      const Outcome fine = collide(wall, zeta, 500), coarse = collide(wall, zeta, 50);
      const double e = fine.v_out / fine.v_in, e50 = coarse.v_out / coarse.v_in, e_ref = restitution_no_tension(zeta);
      char id[64];
      std::snprintf(id, sizeof id, "%s.zeta_%.2f", who.c_str(), zeta);
      char title[96];
      std::snprintf(title, sizeof title, "restitution %s, damping ratio %.2f, 500 steps per contact", who.c_str(), zeta);
      c.relative(id, title, e, e_ref, 1e-2, "-",
                 "closed form, no-tension linear dashpot: e = exp(-zeta w0 t_F), w0 t_F = 2 arccos(zeta)/sqrt(1-zeta^2) (Schwager & Poschel 2007)",
                 "issue 'solver core' case 2: within 1 %; dt = t_c/500 because the half-step dashpot velocity is first order");
      if (zeta > 0) {
        const double err50 = std::fabs(e50 - e_ref) / e_ref, err500 = std::fabs(e - e_ref) / e_ref;
        std::snprintf(id, sizeof id, "%s.zeta_%.2f.at_50_steps", who.c_str(), zeta);
        c.info(id, "relative error of e at 50 steps per contact", err50, "-", "the dashpot uses v at the half step: first order");
        std::snprintf(id, sizeof id, "%s.zeta_%.2f.order", who.c_str(), zeta);
        c.info(id, "observed order of the restitution error (50 -> 500 steps)", std::log10(err50 / err500), "-", "expected about 1");
      }
      Scene s = load_validation_scene(wall ? "analytic/scenes/disc_onto_flat_wall.toml" : "analytic/scenes/two_discs_head_on.toml");
      const double m = s.density * M_PI * s.discs[0].radius * s.discs[0].radius * s.settings.thickness;
      const double omega0 = std::sqrt(linear_law(s.settings.disc_law).kn / (wall ? m : 0.5 * m));
      rows.push_back({wall ? 1.0 : 0.0, zeta, e, e50, e_ref, (fine.rec.t_end - fine.rec.t_start) * omega0, duration_no_tension(zeta, omega0) * omega0});
    }
  }
  c.write_csv("restitution.csv", "wall,zeta,e_500_steps,e_50_steps,e_closed_form,w0_tF_measured,w0_tF_closed_form", rows);
  c.figure("restitution", "Restitution of the no-tension linear dashpot",
           "Coefficient of restitution against the damping ratio, disc-disc and disc-wall, at 500 (filled) and 50 (open) steps "
           "per contact; the line is the closed form e = exp(-zeta w0 t_F) for a contact that ends when the force (not the "
           "overlap) returns to zero. The 50-step points sit below the line: the dashpot's half-step velocity is a first-order lag.",
           "reports/figures/restitution.gp");
}

}  // namespace

DEM2D_VALIDATION_CASE("analytic.normal_impact", "analytic", "Elastic normal impact: duration, peak overlap, restitution", normal_impact);
DEM2D_VALIDATION_CASE("analytic.damped_restitution", "analytic", "Damped normal impact: restitution against the damping ratio", damped_restitution);

}  // namespace dem2d::validation
