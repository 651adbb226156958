// dem2d command line: run, bench, clusters. Exit codes: 0 ok, 1 failure, 2 bad input, 3 blow-up.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "scene/input_error.hpp"

namespace {
const char* kUsage =
    "usage:\n"
    "  dem2d run SCENE.toml --out DIR [--quiet] [--resume | --overwrite]\n"
    "                                             run a scene, write outputs into DIR; --resume continues\n"
    "                                             from DIR/checkpoint.bin, bit-identical to an uninterrupted run;\n"
    "                                             --overwrite replaces another run's outputs in DIR\n"
    "  dem2d check SCENE.toml                     check a scene file and print the derived time step\n"
    "  dem2d bench [--n N,...] [--steps S] [--state FILE] [--json FILE] [--write-state DIR]\n"
    "                                             throughput benchmark (particle-steps per second)\n"
    "  dem2d clusters [--json]                    the cluster catalogue and its declustering\n"
    "exit codes: 0 ok, 1 failure, 2 bad input (also an output folder refused), 3 numerical blow-up,\n"
    "            4 not at rest, 128 + N stopped by signal N (a checkpoint to --resume from)\n";
}

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "run") return dem2d::command_run(args);
    if (cmd == "check") return dem2d::command_check(args);
    if (cmd == "bench") return dem2d::command_bench(args);
    if (cmd == "clusters") return dem2d::command_clusters(args);
    std::fprintf(stderr, "dem2d: unknown command '%s'\n%s", cmd.c_str(), kUsage);
    return 2;
  } catch (const dem2d::InputError& e) {
    std::fprintf(stderr, "dem2d: error: %s\n", e.what());
    return 2;
  } catch (const dem2d::UsageError& e) {
    std::fprintf(stderr, "dem2d: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem2d: failed: %s\n", e.what());
    return 1;
  }
}
