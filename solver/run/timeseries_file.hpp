#pragma once
// timeseries.csv written as the rows are made: appended, flushed to disk at every checkpoint, and on
// resume cut back to the checkpoint's last row (whose length and CRC-32 the checkpoint records).
#include <cstdint>
#include <cstdio>
#include <string>

namespace dem2d {

class TimeSeriesFile {
 public:
  TimeSeriesFile() = default;
  TimeSeriesFile(const TimeSeriesFile&) = delete;
  TimeSeriesFile& operator=(const TimeSeriesFile&) = delete;
  ~TimeSeriesFile();

  // A new file holding `head` (the preamble, the header and the first row).
  void create(const std::string& path, const std::string& head);
  // The existing file cut to its first `bytes` bytes, which must have CRC-32 `crc`; throws InputError
  // (exit code 2) when the file is shorter or differs.
  void reopen(const std::string& path, std::uint64_t bytes, std::uint32_t crc);
  void append(const std::string& text);
  // Everything appended so far on disk (fflush + fsync); throws std::runtime_error on a failed write.
  void flush();
  // Cut back to `bytes` (a blow-up's series ends at the last good row), then flush and close.
  void close_at(std::uint64_t bytes);
  std::uint64_t bytes() const { return bytes_; }
  std::uint32_t crc() const { return crc_; }

 private:
  void fail(const char* what);
  std::string path_;
  std::FILE* f_ = nullptr;
  std::uint64_t bytes_ = 0;
  std::uint32_t crc_ = 0;
};

}  // namespace dem2d
