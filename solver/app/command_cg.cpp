// dem2d cg RUN_FOLDER --width W --cells NX,NY: the coarse-grained fields of a run's written states
// (observe/coarse_grained_fields.hpp; docs/micromechanics.md, section 4), each state_<suffix>.csv
// with its contacts_<suffix>.csv, as OUT/cg_<suffix>.csv and OUT/cg_<suffix>.vti, and OUT/cg.pvd
// (ParaView's time series of the .vti files). OUT defaults to RUN_FOLDER/cg. Every state gets the
// same grid (over the union of the states' extents), so the frames line up.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "app/commands.hpp"
#include "io/contacts_csv.hpp"
#include "io/disc_state_csv.hpp"
#include "io/grid_fields.hpp"
#include "io/input_error.hpp"
#include "io/text_file.hpp"
#include "io/toml_reader.hpp"
#include "observe/coarse_grained_fields.hpp"

namespace dem2d {

namespace {

namespace fs = std::filesystem;

struct CgOptions {
  std::string run, out;
  CgKernel kernel;
  int nx = 0, ny = 0, stride = 1;
  double density = 0, thickness = 0;  // 0: from the run's scene
  bool y_range = false;
  double y_lo = 0, y_hi = 0;
};

double positive_number(const std::string& key, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !(x > 0) || !std::isfinite(x)) throw UsageError("cg: " + key + " must be a positive number, not '" + v + "'");
  return x;
}

std::pair<std::string, std::string> two(const std::string& key, const std::string& v) {
  const auto comma = v.find(',');
  if (comma == std::string::npos) throw UsageError("cg: " + key + " takes two values A,B, not '" + v + "'");
  return {v.substr(0, comma), v.substr(comma + 1)};
}

CgOptions parse(const std::vector<std::string>& args) {
  CgOptions o;
  auto value = [&](std::size_t& k) -> const std::string& {
    if (k + 1 >= args.size()) throw UsageError("cg: " + args[k] + " needs a value");
    return args[++k];
  };
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--width") o.kernel.width = positive_number(a, value(k));
    else if (a == "--cells") {
      const auto [x, y] = two(a, value(k));
      const double nx = positive_number(a, x), ny = positive_number(a, y);
      if (nx != std::floor(nx) || ny != std::floor(ny) || nx * ny > 1e8) throw UsageError("cg: --cells takes two whole numbers NX,NY (at most 1e8 cells)");
      o.nx = static_cast<int>(nx);
      o.ny = static_cast<int>(ny);
    } else if (a == "--kernel") {
      const std::string& v = value(k);
      if (v != "gauss" && v != "lucy") throw UsageError("cg: --kernel is gauss or lucy, not '" + v + "'");
      o.kernel.type = v == "gauss" ? CgKernel::gauss : CgKernel::lucy;
    } else if (a == "--stride") {
      const double s = positive_number(a, value(k));
      if (s != std::floor(s)) throw UsageError("cg: --stride takes a whole number");
      o.stride = static_cast<int>(s);
    } else if (a == "--y") {
      const auto [lo, hi] = two(a, value(k));
      char* e1 = nullptr;
      char* e2 = nullptr;
      o.y_lo = std::strtod(lo.c_str(), &e1);
      o.y_hi = std::strtod(hi.c_str(), &e2);
      if (*e1 || *e2 || lo.empty() || hi.empty() || !(o.y_hi > o.y_lo)) throw UsageError("cg: --y takes LO,HI with HI > LO (m)");
      o.y_range = true;
    } else if (a == "--density") o.density = positive_number(a, value(k));
    else if (a == "--thickness") o.thickness = positive_number(a, value(k));
    else if (a == "--out") o.out = value(k);
    else if (!a.empty() && a[0] != '-' && o.run.empty()) o.run = a;
    else throw UsageError("cg: unexpected argument '" + a + "'");
  }
  if (o.run.empty() || !(o.kernel.width > 0) || o.nx == 0) throw UsageError("cg needs RUN_FOLDER, --width W and --cells NX,NY");
  if (o.out.empty()) o.out = (fs::path(o.run) / "cg").string();
  return o;
}

// The material's density and thickness: from the run folder's scene.toml, else the scene run.json
// names (as given, then relative to the run folder's parent); --density and --thickness win.
void read_material(CgOptions& o) {
  if (o.density > 0 && o.thickness > 0) return;
  std::vector<fs::path> tried = {fs::path(o.run) / "scene.toml"};
  const fs::path run_json = fs::path(o.run) / "run.json";
  if (fs::exists(run_json)) {
    const std::string text = read_text_file(run_json.string(), 1u << 24);
    const auto key = text.find("\"scene\"");
    const auto q1 = key == std::string::npos ? key : text.find('"', text.find(':', key) + 1);
    const auto q2 = q1 == std::string::npos ? q1 : text.find('"', q1 + 1);
    if (q2 != std::string::npos) {
      const fs::path scene = text.substr(q1 + 1, q2 - q1 - 1);
      tried.push_back(scene);
      tried.push_back(fs::path(o.run).parent_path() / scene);
    }
  }
  for (const fs::path& p : tried) {
    if (!fs::is_regular_file(p)) continue;
    toml::value root;
    try {
      root = toml::parse(p.string());
    } catch (const std::exception& e) {
      throw InputError(p.string(), 0, "", std::string("is not a readable TOML file: ") + e.what());
    }
    TomlTable t(root, "", p.string());
    auto material = t.table("material");
    if (!material) t.refuse_missing("material", "a [material] table");
    if (!(o.density > 0)) o.density = material->number("density_kg_m3", Range::positive());
    if (!(o.thickness > 0)) o.thickness = material->number("thickness_m", 1e-3, Range::positive());
    return;
  }
  throw InputError(o.run, 0, "", "no scene found for the discs' density and thickness (scene.toml, or the scene run.json names); give --density and --thickness");
}

struct WrittenState {
  std::string suffix;
  double time = 0;
  GranularSample sample;
};

// state_<suffix>.csv of the run folder with their contacts files, in time order.
std::vector<WrittenState> read_states(const CgOptions& o) {
  std::vector<std::pair<double, fs::path>> found;
  for (const auto& e : fs::directory_iterator(o.run)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("state_", 0) != 0 || e.path().extension() != ".csv") continue;
    const DiscStateFile st = read_disc_state(e.path().string());
    const auto t = st.meta.find("time_s");
    found.emplace_back(t == st.meta.end() ? 0.0 : std::strtod(t->second.c_str(), nullptr), e.path());
  }
  if (found.empty()) throw InputError(o.run, 0, "", "holds no written disc state (state_*.csv)");
  std::sort(found.begin(), found.end());
  std::vector<WrittenState> out;
  for (std::size_t k = 0; k < found.size(); k += static_cast<std::size_t>(o.stride)) {
    const fs::path& path = found[k].second;
    const std::string suffix = path.stem().string().substr(6);
    const DiscStateFile st = read_disc_state(path.string());
    const auto w = st.meta.find("periodic_width_m");
    const double width = w == st.meta.end() ? 0.0 : std::strtod(w->second.c_str(), nullptr);
    const fs::path contacts = path.parent_path() / ("contacts_" + suffix + ".csv");
    ContactsFile links;
    if (fs::exists(contacts)) links = read_contacts_csv(contacts.string());
    else std::fprintf(stderr, "dem2d cg: %s has no contacts file beside it: its contact stress is zero\n", path.string().c_str());
    out.push_back({suffix, found[k].first, granular_sample(st, links, o.density, o.thickness, width)});
  }
  return out;
}

// One grid for all states: the default grid of each (observe/coarse_grained_fields.hpp), united.
CgGrid common_grid(const CgOptions& o, const std::vector<WrittenState>& states) {
  CgGrid g = cg_grid(states.front().sample, o.nx, o.ny, o.kernel);
  double x_hi = g.x0 + g.nx * g.dx, y_hi = g.y0 + g.ny * g.dy;
  for (const WrittenState& s : states) {
    const CgGrid h = cg_grid(s.sample, o.nx, o.ny, o.kernel);
    g.x0 = std::min(g.x0, h.x0);
    g.y0 = std::min(g.y0, h.y0);
    x_hi = std::max(x_hi, h.x0 + h.nx * h.dx);
    y_hi = std::max(y_hi, h.y0 + h.ny * h.dy);
  }
  if (o.y_range) {
    g.y0 = o.y_lo;
    y_hi = o.y_hi;
  }
  g.dx = (x_hi - g.x0) / g.nx;
  g.dy = (y_hi - g.y0) / g.ny;
  return g;
}

GridFields as_grid_fields(const CgFields& f, const std::string& run, const std::string& suffix, double time) {
  GridFields g;
  g.nx = f.grid.nx;
  g.ny = f.grid.ny;
  g.x0 = f.grid.x0;
  g.y0 = f.grid.y0;
  g.dx = f.grid.dx;
  g.dy = f.grid.dy;
  char b[256];
  std::snprintf(b, sizeof b, "dem2d cg: state_%s.csv of %s, time_s = %.17g", suffix.c_str(), run.c_str(), time);
  g.comments.push_back(b);
  std::snprintf(b, sizeof b, "kernel = %s, width_m = %.17g (the standard deviation per axis), cutoff_m = %.17g; cell averages; docs/micromechanics.md",
                f.kernel.name(), f.kernel.width, f.kernel.cutoff());
  g.comments.push_back(b);
  std::snprintf(b, sizeof b, "periodic_width_m = %.17g", f.grid.periodic_width);
  g.comments.push_back(b);
  std::vector<double> sxx(f.density.size()), sxy(sxx.size()), syx(sxx.size()), syy(sxx.size());
  for (std::size_t c = 0; c < sxx.size(); ++c) {
    sxx[c] = f.contact_xx[c] + f.kinetic_xx[c];
    sxy[c] = f.contact_xy[c] + f.kinetic_xy[c];
    syx[c] = f.contact_yx[c] + f.kinetic_xy[c];
    syy[c] = f.contact_yy[c] + f.kinetic_yy[c];
  }
  g.scalar("density_kg_m3", f.density);
  g.vector("velocity_m_s", {"velocity_x_m_s", "velocity_y_m_s"}, f.velocity_x, f.velocity_y);
  g.scalar("solid_fraction", f.solid_fraction);
  g.tensor("stress_Pa", {"stress_xx_Pa", "stress_xy_Pa", "stress_yx_Pa", "stress_yy_Pa"}, sxx, sxy, syx, syy);
  g.tensor("stress_contact_Pa", {"stress_contact_xx_Pa", "stress_contact_xy_Pa", "stress_contact_yx_Pa", "stress_contact_yy_Pa"}, f.contact_xx,
           f.contact_xy, f.contact_yx, f.contact_yy);
  g.tensor("stress_kinetic_Pa", {"stress_kinetic_xx_Pa", "stress_kinetic_xy_Pa", "stress_kinetic_yx_Pa", "stress_kinetic_yy_Pa"}, f.kinetic_xx,
           f.kinetic_xy, f.kinetic_xy, f.kinetic_yy);
  g.vector("wall_force_N_m3", {"wall_force_x_N_m3", "wall_force_y_N_m3"}, f.wall_fx, f.wall_fy);
  return g;
}

}  // namespace

int command_cg(const std::vector<std::string>& args) {
  CgOptions o = parse(args);
  if (!fs::is_directory(o.run)) throw InputError(o.run, 0, "", "is not a run folder (no such directory)");
  read_material(o);
  const std::vector<WrittenState> states = read_states(o);
  const CgGrid grid = common_grid(o, states);
  fs::create_directories(o.out);
  std::vector<std::pair<double, std::string>> frames;
  for (const WrittenState& s : states) {
    const GridFields g = as_grid_fields(coarse_grain(s.sample, grid, o.kernel), o.run, s.suffix, s.time);
    write_file_atomic((fs::path(o.out) / ("cg_" + s.suffix + ".csv")).string(), grid_fields_csv(g));
    write_file_atomic((fs::path(o.out) / ("cg_" + s.suffix + ".vti")).string(), grid_fields_vti(g, s.time));
    frames.emplace_back(s.time, "cg_" + s.suffix + ".vti");
  }
  write_file_atomic((fs::path(o.out) / "cg.pvd").string(), grid_fields_collection(frames));
  std::fprintf(stderr, "dem2d cg: %zu states, %d x %d cells, %s kernel of width %g m: %s\n", states.size(), o.nx, o.ny, o.kernel.name(), o.kernel.width,
               o.out.c_str());
  return 0;
}

}  // namespace dem2d
