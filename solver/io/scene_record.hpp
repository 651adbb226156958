#pragma once
// The scene as read: every key the loader resolved, in reading order, with the value it used (the
// file's, a --set override's, or the default it applied). A run writes it as scene.toml into its
// folder (docs/scene_reference.md, "Output folder"), so a run folder describes itself: loading that
// file again gives the same scene.
#include <map>
#include <string>
#include <vector>

namespace dem2d {

struct SceneRecord {
  // absent: an optional key whose default is "none" (no value could say it): a comment line
  enum class Origin { file, defaulted, derived, override, absent };
  struct Entry {
    std::string table;  // dotted table path, "" for the root; array elements as "wall[1]"
    std::string key;
    std::string toml;   // the value as TOML text
    Origin origin = Origin::file;
  };
  std::vector<Entry> entries;
  std::vector<std::string> overrides;  // the --set arguments, as given
  std::map<std::string, std::string> override_of;  // full key ("wall[1].velocity_m_s") -> its --set argument
  std::map<std::string, std::string> derived_notes;  // comment lines ("dt_s", "steps", ...), by name

  // Adds or replaces table.key (a key read twice keeps its first position).
  void note(const std::string& table, const std::string& key, const std::string& toml, Origin origin);
  // The TOML text of the whole record, headed by `comment` lines (each without '#').
  std::string to_toml(const std::vector<std::string>& comment) const;
};

// TOML literals: numbers that read back to the same double, quoted strings, arrays.
std::string toml_number(double v);
std::string toml_string(const std::string& s);
std::string toml_key(const std::string& key);  // bare when it may be, else quoted

}  // namespace dem2d
