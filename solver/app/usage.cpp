#include "app/usage.hpp"

#include <algorithm>
#include <cstring>

namespace dem2d {
namespace {

const char* kRun =
    "usage: dem2d run SCENE.toml --out DIR [--set TABLE.KEY=VALUE ...] [--quiet] [--resume | --overwrite]\n"
    "  Runs the scene (docs/scene_reference.md) and writes its outputs into DIR: summary.json,\n"
    "  timeseries.csv, state_final.csv and the optional files the scene asks for (docs/scene_reference.md,\n"
    "  \"Output files\"; read them with python/dem2d, docs/python.md).\n"
    "  --out DIR, --out=DIR  the output folder (created if missing; one that holds another run's outputs is\n"
    "                        refused, exit code 2)\n"
    "  --set TABLE.KEY=VALUE override one key of the scene (repeatable; VALUE is TOML: 0.05, \"sphere\",\n"
    "                        [0.1, 0.0]; an array element is wall[1].velocity_m_s); checked like the file,\n"
    "                        recorded in DIR/run.json and DIR/scene.toml (the scene as read)\n"
    "  --quiet               no progress on stderr\n"
    "  --resume              continue from DIR/checkpoint.bin, bit-identical to an uninterrupted run\n"
    "  --overwrite           remove another run's outputs from DIR first (docs/scene_reference.md, \"Output folder\")\n"
    "  exit codes: 0 ok, 1 failure, 2 bad input, 3 numerical blow-up, 4 not at rest ([stop]),\n"
    "              128 + signal when stopped by SIGINT/SIGTERM (a checkpoint is written)\n";
const char* kCheck =
    "usage: dem2d check SCENE.toml [--set TABLE.KEY=VALUE ...] [--print-scene]\n"
    "  Checks a scene file and prints the discs, walls, derived time step and steps; nothing is written.\n"
    "  --print-scene prints the scene as read instead (every default explicit: what a run writes as scene.toml).\n"
    "  exit codes: 0 ok, 2 bad input (the message names the file, line, key and reason)\n";
const char* kBench =
    "usage: dem2d bench [--n N,...] [--steps S] [--repeats R] [--scenes discs,clusters-C5A] [--cluster-grains G]\n"
    "                   [--state FILE] [--json FILE] [--write-state DIR]\n"
    "  Throughput benchmark: particle-steps per second of settled packings of N discs (default\n"
    "  700,2700,10800) and of the paper's C5A dense constant-stress damage case (G grains, default 500),\n"
    "  the kernel alone and with the energy audit (best of R rounds from the same states, default 1;\n"
    "  a round times every scene once), and the cluster-to-disc ratio at the nearest N, of the bests\n"
    "  and round by round;\n"
    "  --state times a given disc-state file, --write-state writes the settled packings and the\n"
    "  cluster scene's prepared sample, --json writes the results.\n";
const char* kClusters =
    "usage: dem2d clusters [--json]\n"
    "  The cluster catalogue (Table 2 sizes, geometry, Lees angularity) and, for every type and disc,\n"
    "  what remains when it breaks off, in both declustering modes (compare with the paper's Table 1).\n";

}  // namespace

const char* usage_all() {
  static const std::string all = std::string("dem2d: 2D DEM with breakable clusters (docs/design.md)\n") + kRun + kCheck +
                                 kBench + kClusters +
                                 "usage: dem2d --help | dem2d COMMAND --help\n"
                                 "exit codes: 0 ok, 1 failure, 2 bad input, 3 numerical blow-up\n";
  return all.c_str();
}

const char* usage_of(const std::string& command) {
  if (command == "run") return kRun;
  if (command == "check") return kCheck;
  if (command == "bench") return kBench;
  if (command == "clusters") return kClusters;
  return nullptr;
}

std::vector<std::string> split_equals(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    const std::size_t eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos && eq > 2) {
      out.push_back(a.substr(0, eq));
      out.push_back(a.substr(eq + 1));
    } else {
      out.push_back(a);
    }
  }
  return out;
}

bool asks_for_help(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
}

}  // namespace dem2d
