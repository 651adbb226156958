#pragma once
// checkpoint.bin: the run loop's progress, the inputs it read and the simulation's state
// (Simulation::checkpoint), under a checksum. Layout (native byte order, resumed on the same build):
//   8 bytes magic "DEM2RUN3" | u64 payload length | u32 CRC-32 of the payload | payload
// payload: inputs (count, then path, bytes, CRC-32 each) | step | time-series bytes, rows and CRC-32
// up to this step | next state time | files written | simulation state.
// The history itself is in timeseries.csv (streamed); the checkpoint's size does not grow with the run.
#include <cstdint>
#include <string>
#include <vector>

#include "run/run_inputs.hpp"

namespace dem2d {

struct RunProgress {
  std::int64_t step = 0;
  std::uint64_t series_bytes = 0;  // of timeseries.csv up to and including this step's row
  std::uint32_t series_crc = 0;    // CRC-32 of those bytes
  std::uint64_t next_state = 0;    // index of the next requested state time
  std::vector<std::string> written;  // output files written so far (for summary.json)
};

struct Checkpoint {
  std::vector<InputHash> inputs;
  RunProgress progress;
  std::string simulation;  // Simulation::checkpoint()
};

std::string encode_checkpoint(const Checkpoint& c);

// Throws InputError (exit code 2) naming `path` for a file that is not a complete, intact checkpoint
// of this format: a checkpoint whose checksum fails is never resumed.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path);

}  // namespace dem2d
