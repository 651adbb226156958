// libFuzzer target: the scene reader. The input is written to a temporary file and loaded with
// dem2d::load_scene; a refusal (dem2d::InputError) is the expected outcome for bad input. Any other
// exception escaping, a crash or a sanitizer report is a finding. Built by tests/fuzz/run_fuzz.sh.
#include "fuzz_input_file.hpp"
#include "io/input_error.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::write_input("scene", ".toml", data, size);
  try {
    const dem2d::Scene s = dem2d::load_scene(path);
    (void)s;
  } catch (const dem2d::InputError&) {
    // refused: fine; anything else propagates and libFuzzer reports it as a crash
  }
  return 0;
}
