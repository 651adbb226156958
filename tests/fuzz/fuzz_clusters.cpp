// libFuzzer target: the clusters-file reader ([discs_file] clusters_path). The input is written to
// a temporary file and read with dem2d::read_clusters_file for a fixed disc state of five discs (two
// clusters: discs 0-2 in cluster 0, 3-4 in cluster 1); a refusal (dem2d::InputError) is the expected
// outcome for bad input. Any other exception escaping, a crash or a sanitizer report is a finding.
#include "fuzz_input_file.hpp"
#include "scene/clusters_file_reader.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::write_input("clusters", ".toml", data, size);
  dem2d::Scene s;
  for (int k = 0; k < 5; ++k) {
    dem2d::DiscSpec d;
    d.x = 1e-3 * k;
    d.radius = 5e-4;
    d.cluster = k < 3 ? 0 : 1;
    s.discs.push_back(d);
  }
  try {
    dem2d::read_clusters_file(path, 0, 5, s);
  } catch (const dem2d::InputError&) {
    // refused: fine; anything else propagates and libFuzzer reports it as a crash
  }
  return 0;
}
