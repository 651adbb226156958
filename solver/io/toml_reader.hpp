#pragma once
// Typed, checked access to one TOML table of a scene file. Every refusal names the file, the line,
// the full key and the reason (InputError). finish() refuses keys that were never asked for, with a
// "did you mean" suggestion.
#include <toml.hpp>

#include <array>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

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
  TomlTable(const toml::value& value, std::string path, std::string file);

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
  std::vector<TomlTable> tables(const std::string& key);                        // array of tables

  [[noreturn]] void refuse(const std::string& key, const std::string& why) const;
  // A required key is absent: names a misspelt key of the table if there is one, else the table.
  [[noreturn]] void refuse_missing(const std::string& key, const std::string& what) const;
  // Refuses every key not read so far (call after reading all keys).
  void finish() const;

 private:
  const toml::value& get(const std::string& key) const;
  double as_number(const std::string& key, const toml::value& v) const;
  const toml::value* value_;
  std::string path_, file_;
  mutable std::set<std::string> used_, asked_;
};

// Parses TOML text read from `path`; a syntax error, or nesting deeper than 64 levels (which would
// exhaust the parser's stack), throws InputError naming the file and line.
toml::value parse_toml(const std::string& text, const std::string& path);

}  // namespace dem2d
