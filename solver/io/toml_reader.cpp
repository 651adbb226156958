#include "io/toml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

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

TomlTable::TomlTable(const toml::value& value, std::string path, std::string file, SceneRecord* record)
    : value_(&value), path_(std::move(path)), file_(std::move(file)), record_(record) {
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
  if (record_) {
    const auto o = record_->override_of.find(full(key));
    if (o != record_->override_of.end()) throw InputError("command line (--set " + o->second + ")", 0, full(key), why);
  }
  throw InputError(file_, line_of(key), full(key), why);
}

void TomlTable::note(const std::string& key, const std::string& toml) const {
  if (record_)
    record_->note(path_, key, toml, record_->override_of.count(full(key)) ? SceneRecord::Origin::override : SceneRecord::Origin::file);
}

void TomlTable::note_default(const std::string& key, const std::string& toml) const {
  if (record_) record_->note(path_, key, toml, SceneRecord::Origin::defaulted);
}

void TomlTable::record(const std::string& key, const std::string& toml, SceneRecord::Origin origin) {
  asked_.insert(key);
  if (record_) record_->note(path_, key, toml, origin);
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
  note(key, toml_number(x));
  return x;
}

double TomlTable::number(const std::string& key, double fallback, Range range) {
  if (has(key)) return number(key, range);
  if (range.contains(fallback)) note_default(key, toml_number(fallback));
  else if (record_) record_->note(path_, key, "", SceneRecord::Origin::absent);  // a sentinel, not a value
  return fallback;
}

long TomlTable::integer(const std::string& key, long fallback, long lo, long hi) {
  if (!has(key)) {
    if (fallback >= lo && fallback <= hi) note_default(key, std::to_string(fallback));
    else if (record_) record_->note(path_, key, "", SceneRecord::Origin::absent);
    return fallback;
  }
  const toml::value& v = get(key);
  if (!v.is_integer()) refuse(key, std::string("must be an integer, not ") + type_name(v));
  const long x = static_cast<long>(v.as_integer());
  if (x < lo || x > hi) refuse(key, std::to_string(x) + " is outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  note(key, std::to_string(x));
  return x;
}

bool TomlTable::boolean(const std::string& key, bool fallback) {
  if (!has(key)) {
    note_default(key, fallback ? "true" : "false");
    return fallback;
  }
  const toml::value& v = get(key);
  if (!v.is_boolean()) refuse(key, std::string("must be true or false, not ") + type_name(v));
  note(key, v.as_boolean() ? "true" : "false");
  return v.as_boolean();
}

std::string TomlTable::text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed) {
  if (!has(key)) {
    note_default(key, toml_string(fallback));
    return fallback;
  }
  const toml::value& v = get(key);
  if (!v.is_string()) refuse(key, std::string("must be a string, not ") + type_name(v));
  const std::string s = v.as_string().str;
  if (!allowed.empty() && !allowed.count(s)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    refuse(key, "\"" + s + "\" is not one of " + list);
  }
  note(key, toml_string(s));
  return s;
}

std::string TomlTable::text(const std::string& key) {
  if (!has(key)) refuse_missing(key, "a string");
  return text(key, "");
}

std::array<double, 2> TomlTable::pair(const std::string& key, std::array<double, 2> fallback) {
  const auto text = [](std::array<double, 2> p) { return "[" + toml_number(p[0]) + ", " + toml_number(p[1]) + "]"; };
  if (!has(key)) {
    note_default(key, text(fallback));
    return fallback;
  }
  const toml::value& v = get(key);
  if (!v.is_array() || v.as_array().size() != 2) refuse(key, "must be an array of two numbers, e.g. [0.0, 1.0]");
  const std::array<double, 2> p{as_number(key, v.as_array()[0]), as_number(key, v.as_array()[1])};
  note(key, text(p));
  return p;
}

std::array<double, 2> TomlTable::pair(const std::string& key) {
  if (!has(key)) refuse_missing(key, "an array of two numbers");
  return pair(key, {0, 0});
}

std::vector<double> TomlTable::numbers(const std::string& key, Range range) {
  std::vector<double> out;
  if (!has(key)) {
    note_default(key, "[]");
    return out;
  }
  const toml::value& v = get(key);
  if (!v.is_array()) refuse(key, std::string("must be an array of numbers, not ") + type_name(v));
  std::string text;
  for (const auto& e : v.as_array()) {
    const double x = as_number(key, e);
    if (!range.contains(x)) refuse(key, fmt(x) + " is outside the allowed range " + range.describe());
    out.push_back(x);
    text += (text.empty() ? "" : ", ") + toml_number(x);
  }
  note(key, "[" + text + "]");
  return out;
}

std::optional<TomlTable> TomlTable::table(const std::string& key) {
  if (!has(key)) return std::nullopt;
  const toml::value& v = get(key);
  if (!v.is_table()) refuse(key, std::string("must be a table ([") + full(key) + "]), not " + type_name(v));
  return TomlTable(v, full(key), file_, record_);
}

TomlTable TomlTable::table_or_empty(const std::string& key) {
  static const toml::value empty(toml::table{});
  if (auto t = table(key)) return *t;
  return TomlTable(empty, full(key), file_, record_);
}

std::vector<TomlTable> TomlTable::tables(const std::string& key) {
  std::vector<TomlTable> out;
  if (!has(key)) return out;
  const toml::value& v = get(key);
  if (!v.is_array()) refuse(key, std::string("must be an array of tables ([[") + full(key) + "]]), not " + type_name(v));
  std::size_t k = 0;
  for (const auto& e : v.as_array()) {
    if (!e.is_table()) refuse(key, std::string("must be an array of tables ([[") + full(key) + "]]), element is " + type_name(e));
    out.emplace_back(e, full(key) + "[" + std::to_string(k++) + "]", file_, record_);
  }
  return out;
}

namespace {
// The keys of a table in the order the file gives them (toml11's tables are unordered).
std::vector<std::pair<std::string, const toml::value*>> in_file_order(const toml::value& table) {
  std::vector<std::pair<std::string, const toml::value*>> out;
  for (const auto& [k, e] : table.as_table()) out.emplace_back(k, &e);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    const auto la = a.second->location(), lb = b.second->location();
    return std::make_tuple(la.line(), la.column(), a.first) < std::make_tuple(lb.line(), lb.column(), b.first);
  });
  return out;
}

// A free-form value as TOML text; throws the reason for a value it cannot hold.
std::string free_value(const toml::value& v) {
  if (v.is_string()) return toml_string(v.as_string().str);
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  if (v.is_integer()) return std::to_string(v.as_integer());
  if (v.is_floating()) return toml_number(v.as_floating());
  if (v.is_array()) {
    std::string s;
    for (const auto& e : v.as_array()) s += (s.empty() ? "" : ", ") + free_value(e);
    return "[" + s + "]";
  }
  if (v.is_table()) {
    std::string s;
    for (const auto& [k, e] : in_file_order(v)) s += (s.empty() ? "" : ", ") + toml_key(k) + " = " + free_value(*e);
    return "{" + s + "}";
  }
  throw std::invalid_argument(std::string("a date/time, which a case factor cannot be (give it as a string), not ") + type_name(v));
}
}  // namespace

std::vector<std::pair<std::string, std::string>> TomlTable::free_form() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, v] : in_file_order(*value_)) {
    asked_.insert(k);
    used_.insert(k);
    std::string text;
    try {
      text = free_value(*v);
    } catch (const std::invalid_argument& e) {
      refuse(k, e.what());
    }
    note(k, text);
    out.emplace_back(k, text);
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
  if (record_ && record_->override_of.count(full(worst_key)))
    throw InputError("command line (--set " + record_->override_of.at(full(worst_key)) + ")", 0, full(worst_key), why);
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


namespace {
// "wall[1]" -> ("wall", 1); "time" -> ("time", -1)
std::pair<std::string, long> segment(const std::string& seg) {
  const std::size_t b = seg.find('[');
  if (b == std::string::npos) return {seg, -1};
  if (seg.back() != ']' || b == 0) return {"", -2};
  const std::string idx = seg.substr(b + 1, seg.size() - b - 2);
  if (idx.empty() || idx.size() > 9 || !std::all_of(idx.begin(), idx.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return {"", -2};
  return {seg.substr(0, b), std::stol(idx)};
}
}  // namespace

void apply_overrides(toml::value& root, const std::vector<std::string>& sets, SceneRecord& record) {
  for (const std::string& arg : sets) {
    const std::string where = "command line (--set " + arg + ")";
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
      throw InputError(where, 0, "", "give --set TABLE.KEY=VALUE, the value in TOML (a number, \"text\", true, [1.0, 2.0])");
    const std::string path = arg.substr(0, eq), value_text = arg.substr(eq + 1);
    std::vector<std::string> segs;
    for (std::size_t a = 0, b; a <= path.size(); a = b + 1) {
      b = path.find('.', a);
      if (b == std::string::npos) b = path.size();
      segs.push_back(path.substr(a, b - a));
    }
    if (segs.size() < 2)
      throw InputError(where, 0, path, "name the table and the key, e.g. time.dt_fraction=0.05 (a scene has no keys outside its tables)");
    toml::value parsed;
    try {
      parsed = parse_toml("v = " + value_text + "\n", where).as_table().at("v");
    } catch (const InputError& e) {
      throw InputError(where, 0, path, "the value '" + value_text + "' is not a TOML value (strings need double quotes: key=\"text\")");
    }
    toml::value* t = &root;
    std::string full;
    for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
      const auto [name, index] = segment(segs[k]);
      if (name.empty() || index == -2) throw InputError(where, 0, path, "'" + segs[k] + "' is not a table name (an array element is name[index])");
      full += (full.empty() ? "" : ".") + segs[k];
      auto& tab = t->as_table();
      if (index < 0) {
        if (!tab.count(name)) tab[name] = toml::value(toml::table{});
        if (!tab.at(name).is_table()) throw InputError(where, 0, path, "'" + full + "' is not a table of the scene");
        t = &tab.at(name);
      } else {
        if (!tab.count(name) || !tab.at(name).is_array())
          throw InputError(where, 0, path, "the scene has no [[" + name + "]] tables to index");
        auto& arr = tab.at(name).as_array();
        if (static_cast<std::size_t>(index) >= arr.size() || !arr[static_cast<std::size_t>(index)].is_table())
          throw InputError(where, 0, path, "the scene has " + std::to_string(arr.size()) + " [[" + name + "]] tables (indices from 0)");
        t = &arr[static_cast<std::size_t>(index)];
      }
    }
    const std::string& key = segs.back();
    if (key.empty() || segment(key).second != -1) throw InputError(where, 0, path, "'" + key + "' is not a key name");
    t->as_table()[key] = parsed;
    record.overrides.push_back(arg);
    record.override_of[full + "." + key] = arg;
  }
}

}  // namespace dem2d
