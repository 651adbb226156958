#pragma once
// Typed, checked access to one TOML table of a scene file. Every refusal names the file, the line,
// the full key and the reason (InputError); a value set on the command line (--set) is named by its
// argument instead. finish() refuses keys that were never asked for, with a "did you mean"
// suggestion. With a SceneRecord, every key read is noted with the value used, defaults included.
#include <toml.hpp>

#include <array>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/scene_record.hpp"

namespace dem2d {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range any() { return {}; }
  std::string describe() const;
  bool contains(double v) const;
};

class TomlTable {
 public:
  // `value` must be a table; `path` is its dotted name ("" for the root), `file` the scene file.
  TomlTable(const toml::value& value, std::string path, std::string file, SceneRecord* record = nullptr);

  bool has(const std::string& key) const;
  long line() const;  // line of the table (best effort)
  long line_of(const std::string& key) const;
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

  double number(const std::string& key, Range range);                           // required
  double number(const std::string& key, double fallback, Range range);          // optional
  long integer(const std::string& key, long fallback, long lo, long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed = {});
  std::string text(const std::string& key);                                    // required
  std::array<double, 2> pair(const std::string& key, std::array<double, 2> fallback);
  std::array<double, 2> pair(const std::string& key);                           // required
  std::vector<double> numbers(const std::string& key, Range range);            // optional list
  std::optional<TomlTable> table(const std::string& key);                       // optional sub-table
  // An optional sub-table whose absence means all its defaults: an empty table when absent, so that
  // its defaults are read (and recorded) as for a table without keys.
  TomlTable table_or_empty(const std::string& key);
  std::vector<TomlTable> tables(const std::string& key);                        // array of tables
  // Every key of a free-form table ([case]): each value a string, number, boolean, array or inline
  // table (no date/time), as TOML text; all keys count as read.
  std::vector<std::pair<std::string, std::string>> free_form();
  // Records `key` with a value the loader derived or resolved (a default computed from the scene, a
  // path made absolute), replacing what was noted when the key was read.
  void record(const std::string& key, const std::string& toml, SceneRecord::Origin origin = SceneRecord::Origin::derived);

  [[noreturn]] void refuse(const std::string& key, const std::string& why) const;
  // A required key is absent: names a misspelt key of the table if there is one, else the table.
  [[noreturn]] void refuse_missing(const std::string& key, const std::string& what) const;
  // Refuses every key not read so far (call after reading all keys).
  void finish() const;

 private:
  const toml::value& get(const std::string& key) const;
  double as_number(const std::string& key, const toml::value& v) const;
  void note(const std::string& key, const std::string& toml) const;     // a key given (file or --set)
  void note_default(const std::string& key, const std::string& toml) const;
  const toml::value* value_;
  std::string path_, file_;
  SceneRecord* record_ = nullptr;
  mutable std::set<std::string> used_, asked_;
};

// Parses TOML text read from `path`; a syntax error, or nesting deeper than 64 levels (which would
// exhaust the parser's stack), throws InputError naming the file and line.
toml::value parse_toml(const std::string& text, const std::string& path);

// Applies command-line overrides "table.key=value" (dem2d run --set; the value is TOML, e.g.
// time.dt_fraction=0.05, wall[1].velocity_m_s=[0.05, 0.0], damage.volume="sphere"): a missing table
// is created, an array element is named by its index. A malformed argument throws InputError naming it.
// Each applied override is listed in record.overrides and record.override_of.
void apply_overrides(toml::value& root, const std::vector<std::string>& sets, SceneRecord& record);

}  // namespace dem2d
