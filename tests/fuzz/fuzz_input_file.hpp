#pragma once
// The fuzz targets' shared plumbing: the readers take a path, so every input is written to one
// temporary file (made once, removed at exit).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fuzz {

inline const std::string*& temp_path_slot() {
  static const std::string* path = nullptr;  // never destroyed, so the atexit clean-up can read it
  return path;
}

inline void remove_temp() {
  if (temp_path_slot()) ::unlink(temp_path_slot()->c_str());
}

// Writes the input to the temporary file `dem2d_fuzz_<name>_XXXXXX<suffix>` and returns its path.
inline const std::string& write_input(const char* name, const char* suffix, const std::uint8_t* data, std::size_t size) {
  const std::string*& path = temp_path_slot();
  if (!path) {
    const char* dir = std::getenv("TMPDIR");
    std::string tmpl = std::string(dir && *dir ? dir : "/tmp") + "/dem2d_fuzz_" + name + "_XXXXXX" + suffix;
    const int fd = ::mkstemps(tmpl.data(), static_cast<int>(std::string(suffix).size()));
    if (fd < 0) std::abort();
    ::close(fd);
    path = new std::string(tmpl);
    std::atexit(remove_temp);
  }
  std::FILE* f = std::fopen(path->c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return *path;
}

}  // namespace fuzz
