#include "io/json.hpp"

#include <cmath>
#include <cstdio>

namespace dem2d {

std::string Json::quote(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (c < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += static_cast<char>(c);
        }
    }
  }
  return o + "\"";
}

std::string Json::number(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void Json::prefix(const std::string& key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    out_ += "\n" + std::string(2 * first_.size(), ' ');
  }
  if (!key.empty()) out_ += quote(key) + ": ";
}

Json& Json::begin_object(const std::string& key) { prefix(key); out_ += "{"; first_.push_back(true); return *this; }
Json& Json::end_object() { first_.pop_back(); out_ += "\n" + std::string(2 * first_.size(), ' ') + "}"; if (first_.empty()) out_ += "\n"; return *this; }
Json& Json::begin_array(const std::string& key) { prefix(key); out_ += "["; first_.push_back(true); return *this; }
Json& Json::end_array() { first_.pop_back(); out_ += "\n" + std::string(2 * first_.size(), ' ') + "]"; if (first_.empty()) out_ += "\n"; return *this; }
Json& Json::field(const std::string& key, double v) { prefix(key); out_ += number(v); return *this; }
Json& Json::field(const std::string& key, long long v) { prefix(key); out_ += std::to_string(v); return *this; }
Json& Json::field(const std::string& key, bool v) { prefix(key); out_ += v ? "true" : "false"; return *this; }
Json& Json::field(const std::string& key, const std::string& v) { prefix(key); out_ += quote(v); return *this; }
Json& Json::null_field(const std::string& key) { prefix(key); out_ += "null"; return *this; }

}  // namespace dem2d
