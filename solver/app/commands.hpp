#pragma once
// The dem2d sub-commands; each returns the process exit code.
#include <stdexcept>
#include <string>
#include <vector>

namespace dem2d {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int command_run(const std::vector<std::string>& args);
int command_check(const std::vector<std::string>& args);
int command_bench(const std::vector<std::string>& args);
int command_clusters(const std::vector<std::string>& args);
int command_cg(const std::vector<std::string>& args);

}  // namespace dem2d
