#include "io/scene_record.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace dem2d {

std::string toml_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[40];
  const auto r = std::to_chars(b, b + sizeof b, v);  // the shortest text that reads back to v
  std::string s(b, r.ptr);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) {
    if (s.find_first_of(".n") == std::string::npos) s += ".0";  // a float, never read as an integer
    return s;
  }
  // the exponent without '+' and leading zeros: 1e+07 -> 1e7, 2e-04 -> 2e-4
  std::size_t d = e + 1;
  std::string exponent;
  if (s[d] == '-') exponent = "-";
  if (s[d] == '+' || s[d] == '-') ++d;
  while (d + 1 < s.size() && s[d] == '0') ++d;
  return s.substr(0, e) + "e" + exponent + s.substr(d);
  return s;
}

std::string toml_string(const std::string& s) {
  std::string o = "\"";
  for (const unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char e[8];
          std::snprintf(e, sizeof e, "\\u%04x", c);
          o += e;
        } else {
          o += static_cast<char>(c);
        }
    }
  }
  return o + "\"";
}

std::string toml_key(const std::string& key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return bare ? key : toml_string(key);
}

void SceneRecord::note(const std::string& table, const std::string& key, const std::string& toml, Origin origin) {
  for (Entry& e : entries)
    if (e.table == table && e.key == key) {
      e.toml = toml;
      e.origin = origin;
      return;
    }
  entries.push_back({table, key, toml, origin});
}

namespace {

// "wall[1]" -> ("wall", true); "time" -> ("time", false)
std::pair<std::string, bool> header_of(const std::string& table) {
  std::string name;
  bool element = false;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i] == '[') {
      element = true;
      i = table.find(']', i);
      if (i == std::string::npos) break;
      continue;
    }
    name += table[i];
  }
  return {name, element && table.back() == ']'};
}

const char* origin_comment(SceneRecord::Origin o) {
  switch (o) {
    case SceneRecord::Origin::defaulted: return "  # default";
    case SceneRecord::Origin::derived: return "  # derived";
    case SceneRecord::Origin::override: return "  # --set";
    default: return "";
  }
}

}  // namespace

std::string SceneRecord::to_toml(const std::vector<std::string>& comment) const {
  std::string out;
  for (const std::string& c : comment) out += "#" + (c.empty() ? "" : " " + c) + "\n";
  for (const std::string& o : overrides) out += "# --set " + o + "\n";
  for (const auto& [name, text] : derived_notes) out += "# " + name + " = " + text + "\n";
  std::vector<std::string> tables;
  for (const Entry& e : entries)
    if (std::find(tables.begin(), tables.end(), e.table) == tables.end()) tables.push_back(e.table);
  // root keys first: after a [table] header they would belong to it
  std::stable_partition(tables.begin(), tables.end(), [](const std::string& t) { return t.empty(); });
  for (const std::string& t : tables) {
    if (!t.empty()) {
      const auto [name, element] = header_of(t);
      out += element ? "\n[[" + name + "]]\n" : "\n[" + name + "]\n";
    }
    for (const Entry& e : entries) {
      if (e.table != t) continue;
      if (e.origin == Origin::absent) out += "# " + toml_key(e.key) + ": not given (its default is none)\n";
      else out += toml_key(e.key) + " = " + e.toml + origin_comment(e.origin) + "\n";
    }
  }
  return out;
}

}  // namespace dem2d
