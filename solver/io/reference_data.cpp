#include "io/reference_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

// CMakeLists.txt derives it from the install directories; this is their default layout (bin/, share/)
#ifndef DEM2D_DATA_FROM_BIN
#define DEM2D_DATA_FROM_BIN "../share/dem2d/reference_data"
#endif

namespace dem2d {

namespace fs = std::filesystem;

namespace {

fs::path candidate() {
  if (const char* env = std::getenv("DEM2D_DATA"); env && *env) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the dem2d binary's folder (/proc/self/exe: " + ec.message() + "); set DEM2D_DATA to the reference data folder");
  return exe.parent_path() / DEM2D_DATA_FROM_BIN;
}

std::string hint() {
  return " (an install puts it in PREFIX/share/dem2d/reference_data beside PREFIX/bin/dem2d; or set DEM2D_DATA to the folder holding "
         "the files of the source tree's reference_data/)";
}

}  // namespace

std::string reference_data_origin() {
  const char* env = std::getenv("DEM2D_DATA");
  return (env && *env ? "$DEM2D_DATA = " : "beside the binary: ") + candidate().string();
}

std::string reference_data_dir() {
  const fs::path dir = candidate();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("the reference data folder was not found: " + reference_data_origin() + " is not a folder" + hint());
  return fs::canonical(dir).string();
}

std::string reference_data_file(const std::string& name) {
  const fs::path file = fs::path(reference_data_dir()) / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw std::runtime_error("the reference data file " + name + " was not found in " + reference_data_origin() + hint());
  return fs::canonical(file).string();
}

}  // namespace dem2d
