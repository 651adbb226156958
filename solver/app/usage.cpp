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
    "  --overwrite           remove another run's outputs from DIR first (docs/scene_reference.md, \"Output folder\")\n";
const char* kCheck =
    "usage: dem2d check [SCENE.toml [--set TABLE.KEY=VALUE ...] [--print-scene]]\n"
    "  Checks the installation: the reference data (the paper's tables) is found ($DEM2D_DATA, else\n"
    "  ../share/dem2d/reference_data beside the binary) and readable; prints where. Given a scene, also\n"
    "  checks it and prints the discs, walls, derived time step and steps. Nothing is written.\n"
    "  --print-scene prints the scene as read instead (every default explicit: what a run writes as scene.toml).\n";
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
const char* kVersion =
    "usage: dem2d --version\n"
    "  The version, the git commit it was built from (and whether the tree had changes), the build type\n"
    "  and the compiler.\n";

// The one list of exit codes (docs/scene_reference.md "Exit codes"; run/run_end.hpp decides 3, 4 and 128 + N).
const char* kExitCodes =
    "exit codes (every command):\n"
    "  0        ok\n"
    "  1        failure (an unexpected error, a failed write, reference data not found)\n"
    "  2        bad input: the scene, a file it names, the command line or the output folder refused\n"
    "  3        numerical blow-up (run: the last good state is written)\n"
    "  4        not at rest (run: duration reached without meeting [stop])\n"
    "  128 + N  stopped by signal N (run: SIGINT 130, SIGTERM 143; a checkpoint to --resume from)\n";

std::string with_exit_codes(const char* usage) { return std::string(usage) + kExitCodes; }

const char* kCg =
    "usage: dem2d cg RUN_FOLDER --width W --cells NX,NY [--kernel gauss|lucy] [--stride K] [--y LO,HI]\n"
    "                [--density RHO] [--thickness T] [--out DIR]\n"
    "  Coarse-grained fields (density, velocity, solid fraction, contact and kinetic stress, wall force\n"
    "  density; docs/micromechanics.md) of a run's written states (state_<suffix>.csv with their\n"
    "  contacts_<suffix>.csv), as DIR/cg_<suffix>.csv and DIR/cg_<suffix>.vti and the ParaView series\n"
    "  DIR/cg.pvd (DIR defaults to RUN_FOLDER/cg).\n"
    "  --width W        the kernel's standard deviation per axis, m (gauss: cut at 3 W; lucy: cutoff 3.24 W)\n"
    "  --cells NX,NY    grid cells: x over the periodic width (or the discs' extent), y over the disc\n"
    "                   centres' extent widened by the cutoff (or LO,HI of --y, m)\n"
    "  --stride K       every K-th written state in time order (default 1: all)\n"
    "  --density, --thickness  the discs' material (default: the run's scene.toml or its scene file)\n";

}  // namespace

const char* usage_all() {
  static const std::string all = std::string("dem2d: 2D DEM with breakable clusters (docs/design.md)\n") + kRun + kCheck + kBench +
                                 kClusters + kCg + kVersion + "usage: dem2d --help | dem2d COMMAND --help\n" + kExitCodes;
  return all.c_str();
}

const char* usage_of(const std::string& command) {
  static const std::string run = with_exit_codes(kRun), check = with_exit_codes(kCheck), bench = with_exit_codes(kBench),
                           clusters = with_exit_codes(kClusters), cg = with_exit_codes(kCg);
  if (command == "run") return run.c_str();
  if (command == "check") return check.c_str();
  if (command == "bench") return bench.c_str();
  if (command == "clusters") return clusters.c_str();
  if (command == "cg") return cg.c_str();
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
