// libFuzzer target: the scene reader. The input is written to a temporary file and loaded with
// dem2d::load_scene; a refusal (dem2d::InputError) is the expected outcome for bad input. Any other
// exception escaping, a crash or a sanitizer report is a finding. Built by tests/fuzz/run_fuzz.sh.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "scene/input_error.hpp"
#include "scene/scene.hpp"

namespace {
const std::string& temp_path();
void remove_temp() { ::unlink(temp_path().c_str()); }
const std::string& temp_path() {
  // never destroyed, so the atexit clean-up can still read it
  static const std::string* const path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string tmpl = std::string(dir && *dir ? dir : "/tmp") + "/dem2d_fuzz_scene_XXXXXX.toml";
    const int fd = ::mkstemps(tmpl.data(), 5);
    if (fd < 0) std::abort();
    ::close(fd);
    return new std::string(tmpl);
  }();
  static const bool registered = (std::atexit(remove_temp), true);
  (void)registered;
  return *path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = temp_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    const dem2d::Scene s = dem2d::load_scene(path);
    (void)s;
  } catch (const dem2d::InputError&) {
    // refused: fine
  }
  // anything else propagates: libFuzzer reports an uncaught exception as a crash
  return 0;
}
