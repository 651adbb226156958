#include "io/disc_state_csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "io/text_file.hpp"
#include "io/input_error.hpp"

namespace dem2d {

namespace {
const char* const kColumns[] = {"id", "x", "y", "theta", "vx", "vy", "omega", "radius", "cluster", "sliding_work", "x_image"};
constexpr int kNumColumns = 11;
constexpr std::size_t kMaxStateBytes = 256u << 20;  // 256 MiB, about two million discs

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') { out.push_back(cur); cur.clear(); }
    else if (c != '\r') cur += c;
  }
  out.push_back(cur);
  return out;
}
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}
}  // namespace

DiscStateFile read_disc_state(const std::string& path) {
  const std::string text = read_text_file(path, kMaxStateBytes);
  DiscStateFile f;
  std::istringstream in(text);
  std::string line;
  long ln = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    if (line[0] == '#') {
      const auto eq = line.find('=');
      if (eq != std::string::npos) f.meta[trim(line.substr(1, eq - 1))] = trim(line.substr(eq + 1));
      continue;
    }
    const auto cells = split(line);
    if (!have_header) {
      if (static_cast<int>(cells.size()) != kNumColumns)
        throw InputError(path, ln, "", "the header has " + std::to_string(cells.size()) + " columns; expected " + std::to_string(kNumColumns) +
                                           ": id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image");
      for (int c = 0; c < kNumColumns; ++c)
        if (trim(cells[static_cast<std::size_t>(c)]) != kColumns[c])
          throw InputError(path, ln, trim(cells[static_cast<std::size_t>(c)]),
                           "column " + std::to_string(c + 1) + " of the header must be '" + kColumns[c] + "'");
      have_header = true;
      continue;
    }
    if (static_cast<int>(cells.size()) != kNumColumns)
      throw InputError(path, ln, "", "the row has " + std::to_string(cells.size()) + " values; the header has " + std::to_string(kNumColumns));
    double v[kNumColumns];
    for (int c = 0; c < kNumColumns; ++c) {
      const std::string cell = trim(cells[static_cast<std::size_t>(c)]);
      char* end = nullptr;
      v[c] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') throw InputError(path, ln, kColumns[c], "'" + cell + "' is not a number");
      if (!std::isfinite(v[c])) throw InputError(path, ln, kColumns[c], "must be finite, not " + cell);
    }
    if (v[0] != static_cast<double>(f.discs.size()))
      throw InputError(path, ln, "id", "ids must run 0, 1, 2, ... in order; expected " + std::to_string(f.discs.size()));
    if (!(v[7] > 0)) throw InputError(path, ln, "radius", "must be positive");
    if (v[9] < 0) throw InputError(path, ln, "sliding_work", "must be non-negative");
    // (range-checked before the casts to int below, which are undefined beyond the int range)
    if (v[8] != std::floor(v[8]) || v[8] < -1 || v[8] > 2147483647.0)
      throw InputError(path, ln, "cluster", "must be -1 or a cluster index");
    if (v[10] != std::floor(v[10]) || std::fabs(v[10]) > 1e9)  // seam crossings add to it: far from the int limit
      throw InputError(path, ln, "x_image", "must be an integer (within +-1e9)");
    DiscSpec d;
    d.x = v[1]; d.y = v[2]; d.theta = v[3]; d.vx = v[4]; d.vy = v[5]; d.omega = v[6]; d.radius = v[7];
    d.cluster = static_cast<int>(v[8]);
    d.sliding_work = v[9];
    d.x_image = static_cast<int>(v[10]);
    f.discs.push_back(d);
  }
  if (!have_header) throw InputError(path, ln, "", "no header line (id,x,y,...) found: the file is empty or truncated");
  if (f.discs.empty()) throw InputError(path, ln, "", "the file has a header but no discs");
  return f;
}

std::string disc_state_csv(const std::vector<DiscSpec>& discs, double sliding_work_total_J, const std::map<std::string, std::string>& meta) {
  std::string out = "# dem2d disc state\n# units: x y m, theta rad, vx vy m/s, omega rad/s, radius m, sliding_work J; velocities at whole steps\n";
  for (const auto& kv : meta) out += "# " + kv.first + " = " + kv.second + "\n";
  char total[64];  // the ledger's total (Eq. 2, once per contact), which [discs_file] sliding_work = "keep" continues
  std::snprintf(total, sizeof total, "# sliding_work_total_J = %.17g\n", sliding_work_total_J);
  out += total;
  out += "id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image\n";
  char buf[512];
  for (std::size_t id = 0; id < discs.size(); ++id) {
    const DiscSpec& d = discs[id];
    std::snprintf(buf, sizeof buf, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%d\n", id, d.x, d.y, d.theta, d.vx, d.vy,
                  d.omega, d.radius, d.cluster, d.sliding_work, d.x_image);
    out += buf;
  }
  return out;
}

}  // namespace dem2d
