#include "scene/scene_checks.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "boundaries/wall_motion_law.hpp"
#include "contact/neighbour_list.hpp"
#include "core/time_step.hpp"
#include "io/input_error.hpp"

namespace dem2d {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Where a refused item was written, found only once a check has failed (the scene is re-read; it
// parsed a moment ago). Disc i is the i-th [[disc]] table, or else a row of the [discs_file].
struct Where {
  std::string file;
  long line = 0;
};
Where key_where(const Scene& s, const std::string& table, const std::string& key) {
  try {
    const toml::value root = toml::parse(s.file);
    const toml::value& t = root.at(table);
    return {s.file, static_cast<long>(t.at(key).location().line())};
  } catch (const std::exception&) {
    return {s.file, 0};
  }
}
Where disc_where(const Scene& s, std::size_t i) {
  try {
    const toml::value root = toml::parse(s.file);
    std::size_t tables = 0;
    if (root.contains("disc")) {
      const auto& a = root.at("disc").as_array();
      if (i < a.size()) return {s.file, static_cast<long>(a[i].location().line())};
      tables = a.size();
    }
    if (!root.contains("discs_file")) return {s.file, 0};
    const std::string rel = toml::find<std::string>(root, "discs_file", "path");
    const std::string csv = (std::filesystem::path(s.file).parent_path() / rel).string();
    std::ifstream in(csv);
    std::string text;
    long ln = 0;
    bool header = false;
    std::size_t row = tables;
    while (std::getline(in, text)) {
      ++ln;
      const auto b = text.find_first_not_of(" \t\r");
      if (b == std::string::npos || text[0] == '#') continue;  // as read_disc_state skips them
      if (!header) { header = true; continue; }
      if (row++ == i) return {csv, ln};
    }
  } catch (const std::exception&) {
  }
  return {s.file, 0};
}
[[noreturn]] void refuse_disc(const Scene& s, std::size_t i, const std::string& key, const std::string& why) {
  const Where w = disc_where(s, i);
  throw InputError(w.file, w.line, key, why);
}
}  // namespace

void check_scene_geometry(const Scene& s) {
  const double W = s.settings.periodic_width;
  for (std::size_t i = 0; i < s.discs.size(); ++i) {
    const DiscSpec& d = s.discs[i];
    if (W > 0 && (d.x < 0 || d.x >= W))
      refuse_disc(s, i, "disc " + std::to_string(i) + " x",
                       "x = " + num(d.x) + " m is outside the periodic domain [0, " + num(W) + ")");
    if (W > 0 && 4.0 * d.radius > W)
      throw InputError(s.file, key_where(s, "domain", "periodic_width_m").line, "domain.periodic_width_m",
                       "the periodic width must be at least two diameters of the largest disc (disc " + std::to_string(i) + ")");
  }
  // Initial overlaps, through the same neighbour search the solver uses.
  Discs discs;
  for (const DiscSpec& d : s.discs) {
    const std::size_t i = discs.add(d.x, d.y, d.radius, s.density, s.settings.thickness);
    discs.cluster[i] = d.cluster;
  }
  BondedPairs bonded;  // a bond's discs touch by construction; every other pair must not overlap too much
  {
    std::vector<std::int32_t> a, b;
    for (const auto& bd : s.bonds) {
      a.push_back(bd[0]);
      b.push_back(bd[1]);
    }
    bonded.build(discs.size(), a, b);
  }
  NeighbourList nl;
  nl.configure(W, 0.0, false);
  nl.rebuild(discs, bonded);
  for (std::size_t i = 0; i < discs.size(); ++i) {
    for (std::int32_t k = nl.start()[i]; k < nl.start()[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(nl.partner()[static_cast<std::size_t>(k)]);
      double dx = discs.x[j] - discs.x[i];
      if (W > 0) dx -= W * std::round(dx / W);
      const double dy = discs.y[j] - discs.y[i];
      const double dist = std::hypot(dx, dy);
      if (dist < 1e-12 * (discs.radius[i] + discs.radius[j]))
        refuse_disc(s, i, "disc " + std::to_string(i), "discs " + std::to_string(i) + " and " + std::to_string(j) + " have coincident centres");
      const double overlap = discs.radius[i] + discs.radius[j] - dist;
      if (overlap > s.settings.max_overlap_fraction * std::min(discs.radius[i], discs.radius[j]))
        refuse_disc(s, i, "disc " + std::to_string(i),
                         "discs " + std::to_string(i) + " and " + std::to_string(j) + " overlap by " + num(overlap) +
                             " m, more than checks.max_overlap_fraction = " + num(s.settings.max_overlap_fraction) + " of the smaller radius");
    }
  }
  for (const Wall& w : s.walls) {
    for (std::size_t i = 0; i < s.discs.size(); ++i) {
      const DiscSpec& d = s.discs[i];
      WallTouch t[4];
      const bool flat = w.shape == WallShape::flat;
      const double side = flat ? (d.x - w.ox) * w.nx + (d.y - w.oy) * w.ny : 0.0;
      const int n = wall_touches(w, W, d.x, d.y, d.radius, t, 4);
      double worst = 0;
      for (int q = 0; q < n; ++q) worst = std::max(worst, d.radius - t[q].dist);
      const bool behind_saw = !flat && (d.y - w.oy) * w.ny < 0;
      if ((flat && side <= 0) || behind_saw || worst > s.settings.max_overlap_fraction * d.radius)
        refuse_disc(s, i, "wall " + w.name,
                         "disc " + std::to_string(i) + " starts inside or behind the wall (overlap " + num(worst) + " m)");
    }
  }
}

double scene_critical_step(const Scene& s) {
  double rmin = 1e300;
  for (const auto& d : s.discs) rmin = std::min(rmin, d.radius);
  const double m_min = s.density * M_PI * rmin * rmin * s.settings.thickness;
  double dt = std::numeric_limits<double>::infinity();
  auto step_of = [](const ContactLaw& law, double inv_m_i, double inv_m_j) {
    return std::visit([&](const auto& l) { return l.critical_step(inv_m_i, inv_m_j); }, law);
  };
  if (s.discs.size() >= 2) dt = std::min(dt, step_of(s.settings.disc_law, 1 / m_min, 1 / m_min));
  if (!s.bonds.empty()) dt = std::min(dt, s.bond_law.critical_step(1 / m_min, 1 / m_min));
  for (const Wall& w : s.walls) {
    const double inv_w = motion_law(w.motion).force_driven ? 1.0 / w.mass : 0.0;
    dt = std::min(dt, step_of(w.law, 1 / m_min, inv_w));
  }
  return dt;
}

void derive_time_step(Scene& s, long time_line) {
  auto line_of = [&](const char* key) {  // the key's own line, else the [time] table's
    const long l = key_where(s, "time", key).line;
    return l > 0 ? l : time_line;
  };
  s.dt_crit = scene_critical_step(s);
  if (!std::isfinite(s.dt_crit)) {
    // a single free disc: no contact can form; any step integrates free flight exactly
    s.dt_crit = s.duration;
  }
  if (s.dt_fraction > 0) {
    s.settings.dt = s.dt_fraction * s.dt_crit;
  } else {
    s.settings.dt = s.dt_given;
    if (s.settings.dt > s.dt_crit && !s.allow_unstable_dt)
      throw InputError(s.file, line_of("dt_s"), "time.dt_s",
                       "dt_s = " + num(s.settings.dt) + " s is above the critical step " + num(s.dt_crit) +
                           " s of the stiffest, lightest contact (set time.allow_unstable_dt = true only for stability studies)");
  }
  const double steps = std::ceil(s.duration / s.settings.dt - 1e-9);
  if (steps > 1e12) throw InputError(s.file, line_of("duration_s"), "time.duration_s", "needs " + num(steps) + " steps: more than 1e12");
  s.steps = static_cast<long>(std::max(1.0, steps));
  if (s.output_interval == 0) s.output_interval = std::max(1L, s.steps / 1000);
  // checkpoints are taken at output rows: round up to a multiple of the output interval
  // (default: every 20 rows, but not more often than every 10000 steps: a checkpoint and its fsync cost
  // milliseconds, a small scene's step microseconds)
  const long every = s.checkpoint_interval > 0 ? s.checkpoint_interval : std::max(20 * s.output_interval, 10000L);
  s.checkpoint_interval = ((every + s.output_interval - 1) / s.output_interval) * s.output_interval;
}

}  // namespace dem2d
