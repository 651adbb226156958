// libFuzzer target: the disc-state CSV reader. The input is written to a temporary file and loaded
// with dem2d::read_disc_state; a refusal (dem2d::InputError) is the expected outcome for bad input.
// Any other exception escaping, a crash or a sanitizer report is a finding. Built by run_fuzz.sh.
#include "fuzz_input_file.hpp"
#include "io/disc_state_csv.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::write_input("state", ".csv", data, size);
  try {
    const dem2d::DiscStateFile s = dem2d::read_disc_state(path);
    (void)s;
  } catch (const dem2d::InputError&) {
    // refused: fine; anything else propagates and libFuzzer reports it as a crash
  }
  return 0;
}
