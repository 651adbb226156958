#pragma once
// The command line's usage texts and its argument normalisation (one place for both).
#include <string>
#include <vector>

namespace dem2d {

// The usage of every command (the text of `dem2d --help`).
const char* usage_all();
// The usage of one command (`dem2d CMD --help`), or nullptr for an unknown command.
const char* usage_of(const std::string& command);
// "--key=value" becomes "--key", "value" (every command takes its options both ways).
std::vector<std::string> split_equals(const std::vector<std::string>& args);
// True when args hold --help or -h.
bool asks_for_help(const std::vector<std::string>& args);

}  // namespace dem2d
