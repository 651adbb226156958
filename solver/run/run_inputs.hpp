#pragma once
// The inputs a run read (Scene::input_files) and their hashes: a checkpoint is resumed, and a
// folder's run continued, only with the very same inputs.
#include <cstdint>
#include <string>
#include <vector>

namespace dem2d {

struct InputHash {
  std::string path;
  std::uint64_t bytes = 0;
  std::uint32_t crc32 = 0;  // of the whole file (run/crc32.hpp)
  // the same content (a path spelled otherwise, e.g. from another working folder, is the same input)
  bool same_content(const InputHash& o) const { return bytes == o.bytes && crc32 == o.crc32; }
};

// Reads and hashes each file; throws std::runtime_error when one cannot be read.
std::vector<InputHash> hash_inputs(const std::vector<std::string>& paths);

// The command-line overrides (dem2d run --set) as one more input, named "command line: --set ...":
// a checkpoint is resumed only with the same overrides. Not a file: the folder checks skip it.
InputHash hash_overrides(const std::vector<std::string>& sets);

// "" when `now` equals `then`, otherwise what changed, e.g. "scenes/a.csv changed (216 -> 196 bytes...)".
std::string inputs_changed(const std::vector<InputHash>& then, const std::vector<InputHash>& now);

// A short identity of the whole list (CRC-32 over the sizes and checksums, in order), as 8 hex digits.
std::string inputs_key(const std::vector<InputHash>& inputs);

}  // namespace dem2d
