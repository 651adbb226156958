// Scene file -> checked Scene. Every key is documented in docs/scene_reference.md.
#include <toml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "boundaries/wall_motion_law.hpp"
#include "clusters/catalogue.hpp"
#include "clusters/reference_tables.hpp"
#include "core/time_step.hpp"
#include "damage/damage_criterion.hpp"
#include "io/contacts_csv.hpp"
#include "io/disc_state_csv.hpp"
#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/text_file.hpp"
#include "io/toml_reader.hpp"
#include "scene/clusters_file_reader.hpp"
#include "scene/glue.hpp"
#include "scene/sample_generation.hpp"
#include "scene/scene.hpp"
#include "scene/scene_checks.hpp"
#include "scene/scene_clusters.hpp"
#include "scene/step_presets.hpp"
#include "scene/touching.hpp"

namespace dem2d {

namespace {

constexpr std::size_t kMaxSceneBytes = 4u << 20;  // 4 MiB
// catalogue clusters scaled from their 0.3 mm discs (Table 2) to between 0.3 nm and 300 m
const Range kSizeScale = Range::closed(1e-6, 1e6);

// A preset names a dt_fraction (scene/step_presets.hpp).
double preset_fraction(TomlTable& t) {
  std::set<std::string> names;
  for (const StepPreset& p : kStepPresets) names.insert(p.name);
  const std::string name = t.text("preset", "", names);  // refuses a name outside the set
  return std::find_if(kStepPresets.begin(), kStepPresets.end(), [&](const StepPreset& p) { return name == p.name; })->dt_fraction;
}

void read_time(TomlTable& t, Scene& s) {
  const bool has_fraction = t.has("dt_fraction"), has_dt = t.has("dt_s"), has_preset = t.has("preset");
  if (has_fraction + has_dt + has_preset != 1)
    t.refuse(has_preset ? "preset" : has_dt ? "dt_s" : "dt_fraction", "give exactly one of time.preset, time.dt_fraction and time.dt_s");
  if (has_fraction) s.dt_fraction = t.number("dt_fraction", Range{0, 1, true, false});
  if (has_preset) s.dt_fraction = preset_fraction(t);
  if (has_dt) s.dt_given = t.number("dt_s", Range::positive());
  s.allow_unstable_dt = t.boolean("allow_unstable_dt", false);
  s.duration = t.number("duration_s", Range::positive());
  t.finish();
}

void read_domain(TomlTable& t, Scene& s) {
  s.settings.periodic_width = t.number("periodic_width_m", s.settings.periodic_width, Range::positive());
  const auto g = t.pair("gravity_m_s2", {s.settings.gx, s.settings.gy});
  s.settings.gx = g[0];
  s.settings.gy = g[1];
  t.finish();
}

void read_material(TomlTable& t, Scene& s) {
  s.density = t.number("density_kg_m3", Range::positive());
  s.settings.thickness = t.number("thickness_m", Range::positive());
  s.settings.disc_law = read_contact_law(t, nullptr);  // the law's own keys (contact/contact_laws.hpp)
  t.finish();
}

DiscSpec read_disc(TomlTable& t) {
  DiscSpec d;
  d.x = t.number("x_m", Range::any());
  d.y = t.number("y_m", Range::any());
  d.radius = t.number("radius_m", Range::positive());
  d.vx = t.number("vx_m_s", 0.0, Range::any());
  d.vy = t.number("vy_m_s", 0.0, Range::any());
  d.omega = t.number("omega_rad_s", 0.0, Range::any());
  d.theta = t.number("theta_rad", 0.0, Range::any());
  t.finish();
  return d;
}

Wall read_wall(TomlTable& t, const Scene& s, const DiscStateFile& state) {
  Wall w;
  w.name = t.text("name");
  // the name goes into CSV headers and metadata lines unquoted: letters, digits, '_', '-', '.'
  if (w.name.empty() || w.name.size() > 64 ||
      !std::all_of(w.name.begin(), w.name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; }))
    t.refuse("name", "a wall name is 1 to 64 characters among letters, digits, '_', '-' and '.' (it names CSV columns)");
  for (const Wall& other : s.walls)
    if (other.name == w.name) t.refuse("name", "another wall is named \"" + w.name + "\" already: wall names must be unique");
  const std::string shape = t.text("shape", "flat", {"flat", "sawtooth"});
  if (shape == "flat") {
    w.shape = WallShape::flat;
    // the wall where the run that wrote the discs file left it (its "# wall <name> x_m" metadata)
    const bool from_file = t.boolean("point_from_discs_file", false);
    std::array<double, 2> p{};
    if (from_file) {
      for (int k = 0; k < 2; ++k) {
        const std::string key = "wall " + w.name + (k ? " y_m" : " x_m");
        const auto it = state.meta.find(key);
        char* end = nullptr;
        const double v = it == state.meta.end() ? NAN : std::strtod(it->second.c_str(), &end);
        if (!std::isfinite(v) || end == it->second.c_str())
          t.refuse("point_from_discs_file", "the discs file has no finite \"# " + key + " = ...\" line (is there a [discs_file], written by a run with a wall named \"" + w.name + "\"?)");
        p[static_cast<std::size_t>(k)] = v;
      }
    } else {
      p = t.pair("point_m");
    }
    const auto nrm = t.pair("normal");
    const double len = std::hypot(nrm[0], nrm[1]);
    if (!(len > 0)) t.refuse("normal", "must be a non-zero vector");
    w.ox = p[0];
    w.oy = p[1];
    w.nx = nrm[0] / len;
    w.ny = nrm[1] / len;
  } else {
    w.shape = WallShape::sawtooth;
    if (!(s.settings.periodic_width > 0))
      t.refuse("shape", "a sawtooth wall needs a periodic domain (set domain.periodic_width_m)");
    w.oy = t.number("base_y_m", Range::any());
    w.ox = t.number("valley_x_m", 0.0, Range::any());
    const std::string facing = t.text("facing", "up", {"up", "down"});
    w.nx = 0;
    w.ny = facing == "up" ? 1.0 : -1.0;
    w.period = t.number("tooth_period_m", Range::positive());
    const double angle = t.number("face_angle_deg", Range{0, 90, true, true});
    w.height = 0.5 * w.period * std::tan(angle * M_PI / 180.0);
    const double teeth = s.settings.periodic_width / w.period;
    const double whole = std::round(teeth);
    if (whole < 1 || std::fabs(teeth - whole) > 1e-9 * teeth) {
      std::ostringstream m;
      m.precision(6);
      m << "the periodic width " << s.settings.periodic_width << " m holds " << teeth
        << " teeth of this period: not a whole number, so the wall would not be periodic. Choose tooth_period_m = "
        << s.settings.periodic_width / std::max(1.0, std::floor(teeth)) << " (" << std::max(1.0, std::floor(teeth)) << " teeth) or "
        << s.settings.periodic_width / std::ceil(teeth) << " (" << std::ceil(teeth) << " teeth)";
      t.refuse("tooth_period_m", m.str());
    }
    if (whole > 1e6)  // tooth features are numbered per tooth; far beyond any meaningful roughness
      t.refuse("tooth_period_m", "gives " + Json::number(whole) + " teeth across the periodic width; at most 1e6 are supported");
    w.teeth = static_cast<int>(whole);
    w.period = s.settings.periodic_width / whole;
    w.height = 0.5 * w.period * std::tan(angle * M_PI / 180.0);
  }
  // the motion law (boundaries/wall_motion_laws.cpp) reads its own keys
  std::set<std::string> motions;
  for (const WallMotionLaw& law : wall_motion_laws()) motions.insert(law.name);
  const std::string motion = t.text("motion", "velocity", motions);
  const WallMotionLaw& law = *std::find_if(wall_motion_laws().begin(), wall_motion_laws().end(),
                                           [&](const WallMotionLaw& l) { return motion == l.name; });
  const auto v = t.pair("velocity_m_s", {0, 0});
  w.vx = v[0];
  w.vy = v[1];
  w.motion = law.id;
  law.read(t, w);
  if (law.free_normal) {
    // the normal velocity evolves; keep only the prescribed tangential part
    const double vt = -w.vx * w.ny + w.vy * w.nx;
    w.vx = -vt * w.ny;
    w.vy = vt * w.nx;
  }
  w.law = read_contact_law(t, &s.settings.disc_law);
  const auto stiffness = [](const ContactLaw& l) { return std::visit([](const auto& law) { return law.normal_stiffness(); }, l); };
  w.servo_kn = std::max(stiffness(w.law), stiffness(s.settings.disc_law));
  w.glue_touching = t.text("glue", "none", {"none", "touching"}) == "touching";
  if (w.glue_touching && discs_touching_wall(w, s).empty())
    t.refuse("glue", "no disc touches wall \"" + w.name + "\" (an overlap, or a gap of at most " + std::to_string(kTouchingTolerance) +
                         " of the radius), so glue = \"touching\" would glue nothing");
  t.finish();
  return w;
}

// A bond joins two touching discs (given by their index in input order) with linear springs.
std::array<int, 2> read_bond(TomlTable& t, const Scene& s) {
  const auto ij = t.pair("discs");
  std::array<int, 2> b{};
  for (int k = 0; k < 2; ++k) {
    const double v = ij[static_cast<std::size_t>(k)];
    if (v != std::floor(v) || v < 0 || v >= static_cast<double>(s.discs.size()))
      t.refuse("discs", "must be two disc indices in [0, " + std::to_string(s.discs.size()) + ")");
    b[static_cast<std::size_t>(k)] = static_cast<int>(v);
  }
  if (b[0] == b[1]) t.refuse("discs", "a bond needs two different discs");
  for (std::size_t k = 0; k < s.bonds.size(); ++k)
    if (std::min(s.bonds[k][0], s.bonds[k][1]) == std::min(b[0], b[1]) && std::max(s.bonds[k][0], s.bonds[k][1]) == std::max(b[0], b[1]))
      t.refuse("discs", "discs " + std::to_string(b[0]) + " and " + std::to_string(b[1]) +
                            " are bonded already (by a cluster or an earlier [[bond]], in either order): a second spring would double the bond's stiffness");
  const DiscSpec &a = s.discs[static_cast<std::size_t>(b[0])], &c = s.discs[static_cast<std::size_t>(b[1])];
  double dx = c.x - a.x;
  if (s.settings.periodic_width > 0) dx -= s.settings.periodic_width * std::round(dx / s.settings.periodic_width);
  const double gap = std::hypot(dx, c.y - a.y) - (a.radius + c.radius);
  if (std::fabs(gap) > touching_gap(a.radius + c.radius))
    t.refuse("discs", "bonded discs must touch (gap " + std::to_string(gap) + " m); bonds are made at zero overlap");
  t.finish();
  return b;
}

// [[cluster]]: a catalogue cluster placed at a centre and angle, moving as a rigid body.
void read_cluster(TomlTable& t, Scene& s, double default_scale) {
  const std::string type = t.text("type");
  const clusters::ClusterType* ct = clusters::find_cluster_type(type);
  if (!ct || type == "Single") {
    std::string names;
    for (const auto& c : clusters::catalogue()) names += (names.empty() ? "" : ", ") + c.name;
    t.refuse("type", "\"" + type + "\" is not a cluster type; known: " + names);
  }
  const double x = t.number("x_m", Range::any()), y = t.number("y_m", Range::any());
  const double angle = t.number("angle_deg", 0.0, Range::closed(-3.6e5, 3.6e5)) * M_PI / 180.0;
  const double scale = t.number("size_scale", default_scale, kSizeScale);
  const double vx = t.number("vx_m_s", 0.0, Range::any()), vy = t.number("vy_m_s", 0.0, Range::any());
  const double om = t.number("omega_rad_s", 0.0, Range::any());
  t.finish();
  add_cluster(s, *ct, scale, Eigen::Vector2d(x, y), angle, vx, vy, om);
}

// [[sample]]: random grains without overlap in a region (scene/sample_generation.hpp).
void read_sample(TomlTable& t, Scene& s, double default_scale) {
  SampleSpec spec;
  spec.grains = t.text("grains");
  if (spec.grains != "CMIX" && !clusters::find_cluster_type(spec.grains)) {
    std::string names = "CMIX, Single";
    for (const auto& c : clusters::catalogue()) names += ", " + c.name;
    t.refuse("grains", "\"" + spec.grains + "\" is not a grain type; known: " + names);
  }
  spec.count = static_cast<int>(t.integer("count", 0, 1, 1000000));
  if (!t.has("count")) t.refuse("count", "is required (the number of grains)");
  const std::vector<double> region = t.numbers("region_m", Range::any());
  if (region.size() != 4 || !(region[2] > region[0]) || !(region[3] > region[1]))
    t.refuse("region_m", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0 (m)");
  spec.x0 = region[0];
  spec.y0 = region[1];
  spec.x1 = region[2];
  spec.y1 = region[3];
  spec.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0, 4294967295L));
  spec.size_scale = t.number("size_scale", default_scale, kSizeScale);
  spec.max_attempts = t.integer("max_attempts", 10000, 1, 100000000);
  t.finish();
  try {
    generate_sample(s, spec);
  } catch (const std::runtime_error& e) {
    t.refuse("count", e.what());
  }
}

// Each criterion of damage/damage_criteria.cpp is on when the table gives one of its keys.
void read_damage(TomlTable& t, Scene& s) {
  DamageSettings& d = s.damage;
  std::string all_keys;
  for (const DamageCriterion& c : damage_criteria()) {
    for (const CriterionKey& k : c.keys) {
      all_keys += (all_keys.empty() ? "" : " / ") + std::string(k.key);
      if (!t.has(k.key)) continue;
      d.*c.enabled = true;
      d.*k.field = t.number(k.key, Range::positive());
    }
  }
  const std::string mode = t.text("declustering", "table", {"table", "rigidity"});
  d.mode = clusters::parse_decluster_mode(mode);
  // Eq. 1's V_i (damage/sliding_work_criterion.cpp): the disc's pi r^2 t, or the sphere of its radius
  d.volume = parse_disc_volume(t.text("volume", "disc", {"disc", "sphere"}));
  if (!d.enabled()) t.refuse(damage_criteria().front().keys.front().key, "a [damage] table needs a criterion: one of " + all_keys);
  t.finish();
}

void read_output(TomlTable& t, Scene& s) {
  s.output_interval = t.integer("interval_steps", 0, 1, 1000000000);
  s.state_times = t.numbers("state_times_s", Range::non_negative());
  s.vtk_interval = t.integer("vtk_interval_steps", 0, 0, 1000000000);
  s.vtk_ascii = t.text("vtk_format", "binary", {"binary", "ascii"}) == "ascii";
  s.layers = static_cast<int>(t.integer("layers", 0, 0, 10000));
  s.settings.energy_audit = t.boolean("energy_audit", s.settings.energy_audit);
  s.checkpoint_interval = t.integer("checkpoint_interval_steps", 0, 1, 1000000000000L);
  s.contacts_output = t.boolean("contacts", true);
  t.finish();
}

// [probes]: the discs whose kinematics and forces probes.csv gives every interval_steps steps.
void read_probes(TomlTable& t, Scene& s) {
  const std::vector<double> ids = t.numbers("discs", Range::closed(0, static_cast<double>(s.discs.size()) - 1));
  if (ids.empty()) t.refuse("discs", "a [probes] table needs the indices of the discs to probe");
  for (const double v : ids) {
    if (v != static_cast<double>(static_cast<int>(v))) t.refuse("discs", "disc indices are whole numbers");
    if (std::find(s.probe_discs.begin(), s.probe_discs.end(), static_cast<int>(v)) != s.probe_discs.end())
      t.refuse("discs", "disc " + std::to_string(static_cast<int>(v)) + " is listed twice");
    s.probe_discs.push_back(static_cast<int>(v));
  }
  s.probe_interval = t.integer("interval_steps", 1, 1, 1000000000);
  t.finish();
}

// Each requested state time is written at the first step with time >= t - dt/2, as state_t<%.6e>.csv:
// two times within one step, or with one file name, would give one file.
void check_state_times(TomlTable& t, const Scene& s) {
  std::vector<double> times = s.state_times;
  std::sort(times.begin(), times.end());
  char a[64], b[64];
  for (std::size_t k = 1; k < times.size(); ++k) {
    std::snprintf(a, sizeof a, "%.6e", times[k - 1]);
    std::snprintf(b, sizeof b, "%.6e", times[k]);
    if (times[k] - times[k - 1] < s.settings.dt || std::string(a) == b)
      t.refuse("state_times_s", std::string("the times ") + a + " s and " + b + " s fall within one time step (dt = " + Json::number(s.settings.dt) +
                                    " s) or one file name: they would write one state");
  }
}

// m = density pi r^2 t and I = m r^2 / 2 of every disc, and their total, must be positive and finite
// (density_kg_m3 = 1e308 would overflow them).
void check_masses(TomlTable& top, const Scene& s) {
  double total = 0;
  for (std::size_t k = 0; k < s.discs.size(); ++k) {
    const double r = s.discs[k].radius, m = s.density * M_PI * r * r * s.settings.thickness, inertia = 0.5 * m * r * r;
    total += m;
    if (!(m > 0 && inertia > 0 && std::isfinite(inertia) && std::isfinite(total)))
      top.table("material")->refuse("density_kg_m3", "gives disc " + std::to_string(k) + " (radius " + Json::number(r) +
                                                         " m) a mass or moment of inertia that is zero or beyond the range of a double, or a total mass beyond it");
  }
}

// The neighbour grid's cells are at least 2 r_max + skin wide and cover the discs' extent: refuse an
// extent whose cell count overflows (discs 1e15 m apart), before any grid is allocated.
void check_grid_extent(TomlTable& top, const Scene& s) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, rmax = 0;
  for (const DiscSpec& d : s.discs) {
    x0 = std::min(x0, d.x), x1 = std::max(x1, d.x), y0 = std::min(y0, d.y), y1 = std::max(y1, d.y);
    rmax = std::max(rmax, d.radius);
  }
  const double cell = 2 * rmax + s.settings.skin, width = s.settings.periodic_width > 0 ? s.settings.periodic_width : x1 - x0;
  const double cells = (width / cell + 1) * ((y1 - y0) / cell + 1);
  if (!(cells <= 1e9))
    top.refuse("disc", "the discs span " + Json::number(width) + " m x " + Json::number(y1 - y0) + " m: " + Json::number(cells) +
                           " cells of the neighbour grid (cells of 2 r_max + skin = " + Json::number(cell) + " m); at most 1e9 are supported");
}

void read_stop(TomlTable& t, Scene& s) {
  RestCriterion& r = s.rest;
  r.enabled = t.boolean("at_rest", false);
  r.max_unbalanced_force_ratio = t.number("max_unbalanced_force_ratio", r.max_unbalanced_force_ratio, Range::positive());
  r.max_kinetic_energy_ratio = t.number("max_kinetic_energy_ratio", r.max_kinetic_energy_ratio, Range::positive());
  r.max_servo_force_error = t.number("max_servo_force_error", r.max_servo_force_error, Range::positive());
  r.min_time = t.number("min_time_s", 0.0, Range::non_negative());
  t.finish();
}

void read_checks(TomlTable& t, Scene& s) {
  s.settings.max_overlap_fraction = t.number("max_overlap_fraction", s.settings.max_overlap_fraction, Range{0, 1, true, false});
  s.settings.max_energy_growth = t.number("max_energy_growth", s.settings.max_energy_growth, Range{1.0, 1e300, false, false});
  s.settings.energy_check_interval = static_cast<int>(t.integer("energy_check_interval_steps", s.settings.energy_check_interval, 0, 1000000000));
  t.finish();
}

void read_neighbours(TomlTable& t, Scene& s, double rmin) {
  s.settings.skin = t.number("skin_m", s.settings.skin, Range::positive());
  if (s.settings.skin == 0 && rmin > 0) {
    s.settings.skin = 0.5 * rmin;
    t.record("skin_m", toml_number(s.settings.skin));
  }
  s.settings.sort_discs = t.boolean("sort_discs", s.settings.sort_discs);
  t.finish();
}

// The ledger's total sliding work of the run that wrote a discs file (sliding_work = "keep"). A file
// without the "# sliding_work_total_J" line is accepted only when no disc has sliding work.
template <class Refuse>
double sliding_work_total(const DiscStateFile& state, const std::string& file, Refuse refuse) {
  const auto it = state.meta.find("sliding_work_total_J");
  if (it == state.meta.end()) {
    for (const DiscSpec& d : state.discs)
      if (d.sliding_work > 0)
        refuse(file + " has discs with sliding work but no \"# sliding_work_total_J = ...\" line (the total the time series continues): "
                      "give discs_file.sliding_work = \"reset\", or write the file again with this version");
    return 0.0;
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v) || v < 0)
    refuse(file + ": \"# sliding_work_total_J = " + it->second + "\" is not a non-negative number");
  return v;
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  toml::value root = parse_toml(read_text_file(path, kMaxSceneBytes), path);
  Scene s;
  s.file = path;
  s.input_files.push_back(path);
  apply_overrides(root, overrides, s.record);
  TomlTable top(root, "", path, &s.record);
  {
    TomlTable t = top.table_or_empty("scene");
    s.name = t.text("name", std::filesystem::path(path).stem().string());
    t.text("description", "");
    t.finish();
  }
  // [case]: the factors of the case the scene is (a campaign's design), free-form; the solver only
  // records them (scene.toml in the run folder)
  if (auto c = top.table("case")) c->free_form();
  auto time = top.table("time");
  if (!time) top.refuse("time", "the [time] table is required (dt_fraction or dt_s, and duration_s)");
  read_time(*time, s);
  {
    TomlTable d = top.table_or_empty("domain");
    read_domain(d, s);
  }
  auto mat = top.table("material");
  if (!mat) top.refuse("material", "the [material] table is required");
  read_material(*mat, s);

  for (auto& d : top.tables("disc")) s.discs.push_back(read_disc(d));
  DiscStateFile state;
  long contacts_line = 0;
  int contacts_discs = 0;
  if (auto f = top.table("discs_file")) {
    const std::string rel = f->text("path");
    const std::string clusters_rel = f->text("clusters_path", "");
    const std::string contacts_rel = f->text("contacts_path", "");
    const bool keep_work = f->text("sliding_work", "keep", {"keep", "reset"}) == "keep";
    f->finish();
    const auto dir = std::filesystem::path(path).parent_path();
    const auto full = (dir / rel).string();
    // the record names the files as read, from anywhere (a run folder's scene.toml)
    const auto absolute = [&](const std::string& key, const std::string& r) {
      if (!r.empty()) f->record(key, toml_string(std::filesystem::absolute(dir / r).lexically_normal().string()), SceneRecord::Origin::file);
    };
    absolute("path", rel);
    absolute("clusters_path", clusters_rel);
    absolute("contacts_path", contacts_rel);
    auto asked_by = [&](const InputError& e, const std::string& key) {  // say which scene asked for the file
      return InputError(e.file(), e.line(), e.key(), e.why() + " (read for " + path + ":" + std::to_string(f->line_of(key)) + ", discs_file." + key + ")");
    };
    try {
      state = read_disc_state(full);
      s.input_files.push_back(full);
    } catch (const InputError& e) {
      throw asked_by(e, "path");
    }
    const int first = static_cast<int>(s.discs.size());
    if (keep_work) {
      s.initial_sliding_work = sliding_work_total(state, full, [&](const std::string& why) { f->refuse("sliding_work", why); });
    } else {
      for (DiscSpec& d : state.discs) d.sliding_work = 0;
    }
    s.discs.insert(s.discs.end(), state.discs.begin(), state.discs.end());
    if (!contacts_rel.empty()) {
      try {
        s.contacts = read_contacts_csv((dir / contacts_rel).string());
        s.input_files.push_back((dir / contacts_rel).string());  // a checkpoint names it when it changes
      } catch (const InputError& e) {
        throw asked_by(e, "contacts_path");
      }
      const auto a = state.meta.find("step"), b = s.contacts.meta.find("step");
      if (a != state.meta.end() && b != s.contacts.meta.end() && a->second != b->second)
        f->refuse("contacts_path", s.contacts.path + " was written at step " + b->second + ", the discs file at step " + a->second +
                                       ": give the contacts file written beside the discs file");
      s.has_contacts = true;
      contacts_line = f->line_of("contacts_path");
      contacts_discs = static_cast<int>(state.discs.size());
    }
    if (!clusters_rel.empty()) {
      try {
        read_clusters_file((dir / clusters_rel).string(), first, static_cast<int>(state.discs.size()), s);
        s.input_files.push_back((dir / clusters_rel).string());
      } catch (const InputError& e) {
        throw asked_by(e, "clusters_path");
      }
    } else {
      for (std::size_t k = 0; k < state.discs.size(); ++k)
        if (state.discs[k].cluster >= 0)
          f->refuse("path", full + ": disc " + std::to_string(k) + " belongs to cluster " + std::to_string(state.discs[k].cluster) +
                                ", but no discs_file.clusters_path gives the clusters and their bonds (runs write clusters_final.toml beside state_final.csv)");
    }
  }
  double default_scale = 1.0;
  if (auto cs = top.table("clusters")) {
    default_scale = cs->number("size_scale", 1.0, kSizeScale);
    cs->finish();
  }
  for (auto& c : top.tables("cluster")) read_cluster(c, s, default_scale);
  for (auto& g : top.tables("sample")) read_sample(g, s, default_scale);
  if (s.discs.empty()) top.refuse("disc", "the scene has no discs: give [[disc]], [[cluster]] or [[sample]] tables or a [discs_file]");
  if (s.has_contacts && static_cast<int>(s.discs.size()) != contacts_discs)
    throw InputError(path, contacts_line, "discs_file.contacts_path",
                     "a contact history continues the discs file's own discs: the scene may have no other discs ([[disc]], [[cluster]], [[sample]])");
  check_masses(top, s);
  for (auto& w : top.tables("wall")) s.walls.push_back(read_wall(w, s, state));
  // the bonds' springs: the material's when its contact law is the linear one, else [bond_material] whole
  const LinearSpringLaw* linear = std::get_if<LinearSpringLaw>(&s.settings.disc_law);
  if (linear) s.bond_law = *linear;
  if (auto bm = top.table("bond_material")) {
    s.bond_law = LinearSpringLaw::read(*bm, linear);
    bm->finish();
  } else if (!linear && (!s.bonds.empty() || !top.tables("bond").empty())) {
    top.refuse("bond_material", "bonds are linear springs: with material.contact_law = \"" + contact_law_name(s.settings.disc_law) +
                                    "\" they need a [bond_material] table with their stiffnesses");
  }
  for (auto& b : top.tables("bond")) s.bonds.push_back(read_bond(b, s));
  if (auto d = top.table("damage")) read_damage(*d, s);
  if (s.damage.enabled() && s.clusters.empty()) top.refuse("damage", "damage needs clusters ([[cluster]] tables)");
  if (s.damage.enabled() && s.damage.mode == clusters::DeclusterMode::table) s.input_files.push_back(clusters::default_table1_path());

  TomlTable output = top.table_or_empty("output");
  read_output(output, s);
  if (auto p = top.table("probes")) read_probes(*p, s);
  TomlTable checks = top.table_or_empty("checks"), stop = top.table_or_empty("stop");
  read_checks(checks, s);
  read_stop(stop, s);
  double rmin = 1e300;
  for (const auto& d : s.discs) rmin = std::min(rmin, d.radius);
  {
    TomlTable nb = top.table_or_empty("neighbours");
    read_neighbours(nb, s, rmin);
  }
  check_grid_extent(top, s);
  top.finish();

  check_scene_geometry(s);
  derive_time_step(s, top.line_of("time"));
  check_state_times(output, s);
  // what the step rule derived: explicit in the record, so that scene.toml reads back the same run
  const long given_interval = output.integer("interval_steps", 0, 1, 1000000000);
  const long given_checkpoint = output.integer("checkpoint_interval_steps", 0, 1, 1000000000000L);
  if (given_interval != s.output_interval) output.record("interval_steps", std::to_string(s.output_interval));
  if (given_checkpoint != s.checkpoint_interval) output.record("checkpoint_interval_steps", std::to_string(s.checkpoint_interval));
  s.record.derived_notes["dt_s"] = toml_number(s.settings.dt);
  s.record.derived_notes["dt_crit_s"] = toml_number(s.dt_crit);
  s.record.derived_notes["steps"] = std::to_string(s.steps);
  return s;
}

}  // namespace dem2d
