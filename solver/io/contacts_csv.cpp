#include "io/contacts_csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "io/text_file.hpp"
#include "io/input_error.hpp"

namespace dem2d {

namespace {
enum Col { kind, id_i, id_j, wall, feature, slot, x, y, nx, ny, overlap, fn, ft, sliding, xi, rest_length, vx, vy, omega, fx, fy, torque, kCols };
const char* const kNames[kCols] = {"kind", "id_i", "id_j", "wall", "feature", "slot", "x", "y", "nx", "ny", "overlap", "fn", "ft",
                                   "sliding", "xi", "rest_length", "vx", "vy", "omega", "fx", "fy", "torque"};
constexpr std::size_t kMaxBytes = 1u << 30;

// The columns each kind fills (the rest stay empty).
std::set<int> used(const std::string& k) {
  if (k == "disc") return {id_i, vx, vy, omega, fx, fy, torque};
  if (k == "near") return {id_i, id_j, xi};
  if (k == "contact") return {id_i, id_j, x, y, nx, ny, overlap, fn, ft, sliding, xi};
  if (k == "wall") return {id_i, wall, feature, slot, x, y, nx, ny, overlap, fn, ft, sliding, xi};
  if (k == "bond") return {id_i, id_j, x, y, nx, ny, overlap, fn, ft, xi, rest_length};
  return {};
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  for (auto& c : out) c = trim(c);
  return out;
}
}  // namespace

std::string contacts_csv_text(const ContactsFile& f) {
  std::string out = "# dem2d contacts: one row per disc-disc contact, disc-wall contact and bond of the disc state beside this file,\n"
                    "# and the solver's rows a bit-identical continuation needs (kind disc: memory order, half-step velocities,\n"
                    "# forces of the written step; kind near: neighbour-list pairs not touching). Columns: docs/scene_reference.md\n"
                    "# units: x y overlap xi rest_length m, fn ft fx fy N, torque N m, vx vy m/s, omega rad/s\n";
  for (const auto& kv : f.meta) out += "# " + kv.first + " = " + kv.second + "\n";
  for (int c = 0; c < kCols; ++c) out += std::string(c ? "," : "") + kNames[c];
  out += "\n";
  char b[64];
  for (const ContactRow& r : f.rows) {
    const std::set<int> u = used(r.kind);
    const double num[kCols] = {0, 0, 0, 0, 0, 0, r.x, r.y, r.nx, r.ny, r.overlap, r.fn, r.ft, 0, r.xi, r.rest_length, r.vx, r.vy, r.omega, r.fx, r.fy, r.torque};
    std::string line = r.kind;
    for (int c = 1; c < kCols; ++c) {
      line += ',';
      if (!u.count(c)) continue;
      if (c == id_i) line += std::to_string(r.id_i);
      else if (c == id_j) line += std::to_string(r.id_j);
      else if (c == wall) line += r.wall;
      else if (c == feature) line += std::to_string(r.feature);
      else if (c == slot) line += std::to_string(r.slot);
      else if (c == sliding) line += std::to_string(r.sliding);
      else {
        std::snprintf(b, sizeof b, "%.17g", num[c]);
        line += b;
      }
    }
    out += line + "\n";
  }
  return out;
}

ContactsFile read_contacts_csv(const std::string& path) {
  ContactsFile f;
  f.path = path;
  std::istringstream in(read_text_file(path, kMaxBytes));
  std::string line;
  long ln = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++ln;
    if (trim(line).empty()) continue;
    if (line[0] == '#') {
      const auto eq = line.find('=');
      if (eq != std::string::npos) f.meta[trim(line.substr(1, eq - 1))] = trim(line.substr(eq + 1));
      continue;
    }
    const auto cells = split(line);
    if (!header) {
      if (cells.size() != kCols) throw InputError(path, ln, "", "the header has " + std::to_string(cells.size()) + " columns; expected " + std::to_string(kCols));
      for (int c = 0; c < kCols; ++c)
        if (cells[static_cast<std::size_t>(c)] != kNames[c])
          throw InputError(path, ln, cells[static_cast<std::size_t>(c)], "column " + std::to_string(c + 1) + " of the header must be '" + kNames[c] + "'");
      header = true;
      continue;
    }
    if (cells.size() != kCols) throw InputError(path, ln, "", "the row has " + std::to_string(cells.size()) + " values; the header has " + std::to_string(kCols));
    ContactRow r;
    r.line = ln;
    r.kind = cells[kind];
    const std::set<int> u = used(r.kind);
    if (u.empty()) throw InputError(path, ln, "kind", "'" + r.kind + "' is not a kind (disc, contact, near, wall, bond)");
    double v[kCols] = {};
    for (int c = 1; c < kCols; ++c) {
      const std::string& cell = cells[static_cast<std::size_t>(c)];
      if (!u.count(c)) {
        if (!cell.empty()) throw InputError(path, ln, kNames[c], "must be empty in a " + r.kind + " row");
        continue;
      }
      if (c == wall) {
        if (cell.empty()) throw InputError(path, ln, kNames[c], "a wall row names its wall");
        r.wall = cell;
        continue;
      }
      char* end = nullptr;
      v[c] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') throw InputError(path, ln, kNames[c], "'" + cell + "' is not a number");
      if (!std::isfinite(v[c])) throw InputError(path, ln, kNames[c], "must be finite, not " + cell);
      const bool integer = c == id_i || c == id_j || c == feature || c == slot || c == sliding;
      if (integer && (v[c] != std::floor(v[c]) || v[c] < 0 || v[c] > 2147483647.0))
        throw InputError(path, ln, kNames[c], "must be a non-negative integer, not " + cell);
    }
    r.id_i = static_cast<int>(v[id_i]);
    r.id_j = static_cast<int>(v[id_j]);
    r.feature = static_cast<int>(v[feature]);
    r.slot = static_cast<int>(v[slot]);
    r.sliding = static_cast<int>(v[sliding]);
    r.x = v[x]; r.y = v[y]; r.nx = v[nx]; r.ny = v[ny]; r.overlap = v[overlap]; r.fn = v[fn]; r.ft = v[ft];
    r.xi = v[xi]; r.rest_length = v[rest_length];
    r.vx = v[vx]; r.vy = v[vy]; r.omega = v[omega]; r.fx = v[fx]; r.fy = v[fy]; r.torque = v[torque];
    f.rows.push_back(r);
  }
  if (!header) throw InputError(path, ln, "", "no header line (kind,id_i,...) found: the file is empty or truncated");
  return f;
}

}  // namespace dem2d
