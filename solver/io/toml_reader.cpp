#include "io/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/input_error.hpp"

namespace dem2d {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    prev.swap(cur);
  }
  return prev[b.size()];
}
const char* type_name(const toml::value& v) {
  if (v.is_table()) return "a table";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_integer()) return "an integer";
  if (v.is_floating()) return "a number";
  return "a date/time";
}
}  // namespace

std::string Range::describe() const {
  std::string s = (lo_open ? "(" : "[") + (std::isinf(lo) ? std::string("-inf") : fmt(lo)) + ", " +
                  (std::isinf(hi) ? std::string("inf") : fmt(hi)) + (hi_open ? ")" : "]");
  return s;
}

bool Range::contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

TomlTable::TomlTable(const toml::value& value, std::string path, std::string file)
    : value_(&value), path_(std::move(path)), file_(std::move(file)) {
  if (!value.is_table()) throw InputError(file_, static_cast<long>(value.location().line()), path_, std::string("must be a table, not ") + type_name(value));
}

bool TomlTable::has(const std::string& key) const {
  asked_.insert(key);
  return value_->as_table().count(key) > 0;
}

// The root table has no line of its own (toml11 reports 1): refusals of missing top-level tables
// name no line rather than an unrelated first line.
long TomlTable::line() const { return path_.empty() ? 0 : static_cast<long>(value_->location().line()); }

long TomlTable::line_of(const std::string& key) const {
  return has(key) ? static_cast<long>(value_->as_table().at(key).location().line()) : line();
}

void TomlTable::refuse_missing(const std::string& key, const std::string& what) const {
  // a key of the table that is nobody's and looks like a misspelling of the missing one
  for (const auto& kv : value_->as_table()) {
    if (asked_.count(kv.first)) continue;
    const std::size_t d = edit_distance(kv.first, key);
    if (d > 0 && d <= std::max<std::size_t>(2, key.size() / 3))
      throw InputError(file_, static_cast<long>(kv.second.location().line()), full(kv.first),
                       "unknown key; did you mean '" + key + "'? ('" + full(key) + "' is required: " + what + ")");
  }
  refuse(key, "is required (" + what + ")");
}

void TomlTable::refuse(const std::string& key, const std::string& why) const {
  throw InputError(file_, line_of(key), full(key), why);
}

const toml::value& TomlTable::get(const std::string& key) const {
  used_.insert(key);
  return value_->as_table().at(key);
}

double TomlTable::as_number(const std::string& key, const toml::value& v) const {
  double x;
  if (v.is_floating()) x = v.as_floating();
  else if (v.is_integer()) x = static_cast<double>(v.as_integer());
  else refuse(key, std::string("must be a number, not ") + type_name(v));
  if (!std::isfinite(x)) refuse(key, "must be a finite number, not " + fmt(x));
  // toml11 reads a literal beyond the double range (1e309) as the largest double
  if (std::fabs(x) == std::numeric_limits<double>::max()) refuse(key, "is beyond the range of a double (a literal such as 1e309)");
  return x;
}

double TomlTable::number(const std::string& key, Range range) {
  if (!has(key)) refuse_missing(key, "a number in " + range.describe());
  const double x = as_number(key, get(key));
  if (!range.contains(x)) refuse(key, fmt(x) + " is outside the allowed range " + range.describe());
  return x;
}

double TomlTable::number(const std::string& key, double fallback, Range range) {
  return has(key) ? number(key, range) : fallback;
}

long TomlTable::integer(const std::string& key, long fallback, long lo, long hi) {
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_integer()) refuse(key, std::string("must be an integer, not ") + type_name(v));
  const long x = static_cast<long>(v.as_integer());
  if (x < lo || x > hi) refuse(key, std::to_string(x) + " is outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool TomlTable::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_boolean()) refuse(key, std::string("must be true or false, not ") + type_name(v));
  return v.as_boolean();
}

std::string TomlTable::text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed) {
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_string()) refuse(key, std::string("must be a string, not ") + type_name(v));
  const std::string s = v.as_string().str;
  if (!allowed.empty() && !allowed.count(s)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    refuse(key, "\"" + s + "\" is not one of " + list);
  }
  return s;
}

std::string TomlTable::text(const std::string& key) {
  if (!has(key)) refuse_missing(key, "a string");
  return text(key, "");
}

std::array<double, 2> TomlTable::pair(const std::string& key, std::array<double, 2> fallback) {
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_array() || v.as_array().size() != 2) refuse(key, "must be an array of two numbers, e.g. [0.0, 1.0]");
  return {as_number(key, v.as_array()[0]), as_number(key, v.as_array()[1])};
}

std::array<double, 2> TomlTable::pair(const std::string& key) {
  if (!has(key)) refuse_missing(key, "an array of two numbers");
  return pair(key, {0, 0});
}

std::vector<double> TomlTable::numbers(const std::string& key, Range range) {
  std::vector<double> out;
  if (!has(key)) return out;
  const toml::value& v = get(key);
  if (!v.is_array()) refuse(key, std::string("must be an array of numbers, not ") + type_name(v));
  for (const auto& e : v.as_array()) {
    const double x = as_number(key, e);
    if (!range.contains(x)) refuse(key, fmt(x) + " is outside the allowed range " + range.describe());
    out.push_back(x);
  }
  return out;
}

std::optional<TomlTable> TomlTable::table(const std::string& key) {
  if (!has(key)) return std::nullopt;
  const toml::value& v = get(key);
  if (!v.is_table()) refuse(key, std::string("must be a table ([") + full(key) + "]), not " + type_name(v));
  return TomlTable(v, full(key), file_);
}

std::vector<TomlTable> TomlTable::tables(const std::string& key) {
  std::vector<TomlTable> out;
  if (!has(key)) return out;
  const toml::value& v = get(key);
  if (!v.is_array()) refuse(key, std::string("must be an array of tables ([[") + full(key) + "]]), not " + type_name(v));
  std::size_t k = 0;
  for (const auto& e : v.as_array()) {
    if (!e.is_table()) refuse(key, std::string("must be an array of tables ([[") + full(key) + "]]), element is " + type_name(e));
    out.emplace_back(e, full(key) + "[" + std::to_string(k++) + "]", file_);
  }
  return out;
}

void TomlTable::finish() const {
  // Report the unknown key that comes first in the file.
  const toml::value* worst = nullptr;
  std::string worst_key;
  for (const auto& kv : value_->as_table()) {
    if (used_.count(kv.first)) continue;
    if (!worst || kv.second.location().line() < worst->location().line()) {
      worst = &kv.second;
      worst_key = kv.first;
    }
  }
  if (!worst) return;
  std::string why = "unknown key";
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& k : asked_) {
    const std::size_t d = edit_distance(worst_key, k);
    if (d < best_d) { best_d = d; best = k; }
  }
  if (!best.empty() && !used_.count(best) && best_d <= std::max<std::size_t>(2, best.size() / 3)) why += "; did you mean '" + best + "'?";
  std::string known;
  for (const auto& k : asked_) known += (known.empty() ? "" : ", ") + k;
  why += " (known keys here: " + known + ")";
  throw InputError(file_, static_cast<long>(worst->location().line()), full(worst_key), why);
}

// The TOML parser recurses into nested arrays and inline tables without a limit; refuse deep
// nesting before it can exhaust the stack. Brackets inside strings and comments do not count.
static void refuse_deep_nesting(const std::string& text, const std::string& path) {
  constexpr int kMaxDepth = 64;
  int depth = 0;
  long line = 1;
  char quote = 0;  // '"' or '\'' while inside a one-line string
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      comment = false;
      quote = 0;
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == '\\' && quote == '"') ++i;
      else if (c == quote) quote = 0;
      continue;
    }
    if (c == '#') comment = true;
    else if (c == '"' || c == '\'') quote = c;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth)
        throw InputError(path, line, "", "not valid TOML for dem2d: arrays or inline tables nested more than " + std::to_string(kMaxDepth) + " deep");
    } else if (c == ']' || c == '}') {
      depth = depth > 0 ? depth - 1 : 0;
    }
  }
}

toml::value parse_toml(const std::string& text, const std::string& path) {
  refuse_deep_nesting(text, path);
  try {
    std::istringstream in(text);
    return toml::parse(in, path);
  } catch (const toml::syntax_error& e) {
    throw InputError(path, static_cast<long>(e.location().line()), "", std::string("not valid TOML:\n") + e.what());
  } catch (const std::exception& e) {
    throw InputError(path, 0, "", std::string("not valid TOML: ") + e.what());
  }
}

}  // namespace dem2d
