// dem2d command line: run, check, bench, clusters, cg, --version (usage texts and the one list of exit codes: app/usage.cpp).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/usage.hpp"
#include "app/version.hpp"
#include "io/input_error.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args = dem2d::split_equals(std::vector<std::string>(argv + 1, argv + argc));
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(dem2d::usage_all(), args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::fputs(dem2d::version_text().c_str(), stdout);
    return 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  const char* usage = dem2d::usage_of(cmd);
  if (usage && dem2d::asks_for_help(args)) {
    std::fputs(usage, stdout);
    return 0;
  }
  try {
    if (cmd == "run") return dem2d::command_run(args);
    if (cmd == "check") return dem2d::command_check(args);
    if (cmd == "bench") return dem2d::command_bench(args);
    if (cmd == "clusters") return dem2d::command_clusters(args);
    if (cmd == "cg") return dem2d::command_cg(args);
    std::fprintf(stderr, "dem2d: unknown command '%s'\n%s", cmd.c_str(), dem2d::usage_all());
    return 2;
  } catch (const dem2d::InputError& e) {
    std::fprintf(stderr, "dem2d: error: %s\n", e.what());
    return 2;
  } catch (const dem2d::UsageError& e) {
    std::fprintf(stderr, "dem2d: %s\n%s", e.what(), usage ? usage : dem2d::usage_all());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem2d: failed: %s\n", e.what());
    return 1;
  }
}
